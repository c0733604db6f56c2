// Tests of the force moment tensor (compression positive): two-grain, wall and stacked-column
// cases in closed form, a square lattice against the analytic pressure, rotation covariance.
#include "gn/network/force_moment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_packings.hpp"

namespace gn::network {
namespace {

Packing two_grains(double fn, double ft) {
  // Grains of radius 0.55 at (0,0) and (1,0): overlap 0.1, contact point at 0.5 from each
  // centre.
  Packing p;
  p.x = {0.0, 1.0};
  p.y = {0.0, 0.0};
  p.r = {0.55, 0.55};
  p.contacts = {{0, 1, fn, ft, std::nullopt}};
  return p;
}

Mat2 sigma_of(const Packing& p, const Region& region = Region::whole()) {
  ForceMomentTensor s(p, region);
  s.run();
  return s.sigma();
}

TEST(ForceMoment, TwoGrainsNormalForce) {
  // n (from j to i) = (-1, 0), force on i = F n = (-F, 0), r_i = (0.5, 0): -r_x F_x = 0.5 F;
  // grain j likewise (r_j = (-0.5, 0), F_j = (F, 0)): total xx = F |d| = F, all else 0.
  const Mat2 s = sigma_of(two_grains(2.0, 0.0));
  EXPECT_NEAR(s(0, 0), 2.0, 1e-15);
  EXPECT_NEAR(s(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(s(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(s(1, 1), 0.0, 1e-15);
}

TEST(ForceMoment, TangentialForceGivesTheOffDiagonalTerm) {
  // t = (-n_y, n_x) = (0, -1): force on i = (-F, -T). xy = -r_x F_y: i gives -0.5 (-T), j gives
  // -(-0.5)(T): total T. yx = -r_y F_x = 0 (r along x).
  const Mat2 s = sigma_of(two_grains(2.0, 0.3));
  EXPECT_NEAR(s(0, 0), 2.0, 1e-15);
  EXPECT_NEAR(s(0, 1), 0.3, 1e-15);
  EXPECT_NEAR(s(1, 0), 0.0, 1e-15);
}

TEST(ForceMoment, RegionCountsEachGrainInIt) {
  // Only grain 0 in the region: half of the pair's xx.
  const Mat2 s = sigma_of(two_grains(2.0, 0.0), Region::bounds(-0.5, 0.5, -1, 1));
  EXPECT_NEAR(s(0, 0), 1.0, 1e-15);
}

TEST(ForceMoment, WallContactNeedsItsPoint) {
  // Grain of radius 0.5 resting at (0, 0.5) on the floor with F_n = 1 (its weight): r = (0,-0.5),
  // n = (0, 1), F = (0, 1): yy = -r_y F_y = 0.5. Without the contact point it is skipped and
  // counted.
  Packing p;
  p.x = {0.0};
  p.y = {0.5};
  p.r = {0.5};
  p.contacts = {{0, -1, 1.0, 0.0, Vec2(0.0, 0.0)}};
  ForceMomentTensor s(p, Region::whole());
  s.run();
  EXPECT_NEAR(s.sigma()(1, 1), 0.5, 1e-15);
  EXPECT_NEAR(s.sigma()(0, 0), 0.0, 1e-15);
  EXPECT_EQ(s.n_wall_skipped(), 0);
  p.contacts[0].point.reset();
  ForceMomentTensor s2(p, Region::whole());
  s2.run();
  EXPECT_EQ(s2.n_wall_skipped(), 1);
  EXPECT_EQ(s2.sigma(), Mat2::Zero());
}

TEST(ForceMoment, RotatesAsATensor) {
  // Rotating every position by R gives R Sigma R^T (forces are given in the contact frame).
  Packing p = test::random_planar_packing(3, 10.0, 10.0, 600, 1.05);
  for (std::size_t k = 0; k < p.r.size(); ++k) p.r[k] = 0.52;
  for (PackingContact& c : p.contacts) c.ft = 0.1 * c.fn;
  const Mat2 s = sigma_of(p);
  const double a = 0.7;
  Mat2 rot;
  rot << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  Packing q = p;
  for (std::size_t k = 0; k < q.x.size(); ++k) {
    const Vec2 v = rot * Vec2(p.x[k], p.y[k]) + Vec2(3.0, -2.0);
    q.x[k] = v.x();
    q.y[k] = v.y();
  }
  const Mat2 expected = rot * s * rot.transpose();
  EXPECT_TRUE(sigma_of(q).isApprox(expected, 1e-12));
  EXPECT_GT(s.trace(), 0.0);  // repulsive contacts: compression positive
}

TEST(ForceMoment, StackedColumnOnTheFloorIsItsWeightTimesHeight) {
  // Three unit-weight grains (radius 0.5) stacked at y = 0.5, 1.5, 2.5 on the floor, at rest:
  // the floor carries 3, the lower grain contact 2, the upper 1 (F_n = the weight above). An
  // independent sum: for a static packing, -sum_g sum_c r_c (x) F_c = sum_g x_g (x) W_g -
  // sum_walls x_c (x) F_c (the pair terms x_c (x) F cancel, the contact forces of g balance its
  // weight W_g = (0, m g)), so Sigma_yy = sum_g m g y_g - 0 (the floor contact is at y = 0) = 4.5,
  // and every other component 0. By hand, grain by grain: 0.5 * 3 + 0.5 * 2 (bottom), 0.5 * 2 +
  // 0.5 * 1 (middle), 0.5 * 1 (top) = 4.5.
  Packing p;
  p.x = {0.0, 0.0, 0.0};
  p.y = {0.5, 1.5, 2.5};
  p.r = {0.5, 0.5, 0.5};
  p.contacts = {{0, -1, 3.0, 0.0, Vec2(0.0, 0.0)},
                {1, 0, 2.0, 0.0, Vec2(0.0, 1.0)},
                {2, 1, 1.0, 0.0, Vec2(0.0, 2.0)}};
  const Mat2 s = sigma_of(p);
  EXPECT_NEAR(s(1, 1), 0.5 + 1.5 + 2.5, 1e-15);
  EXPECT_NEAR(s(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(s(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(s(1, 0), 0.0, 1e-15);
}

TEST(ForceMoment, SquareLatticeGivesTheAnalyticPressure) {
  // m x m disks of diameter d on a square lattice of spacing s = d - delta in the periodic box
  // of side m s, each contact with F_n = k_n delta: Sigma over the whole box divided by its area
  // is the stress k_n delta (d - delta) / s^2 I (compression positive; the same number as
  // dem::Stress on this lattice, tests/dem/periodic_world_test.cpp). Tolerance: rounding of the
  // minimum-image branch vectors (~1e-15 relative).
  const double d = 1.0, delta = 0.01, s = d - delta, kn = 1.0e5;
  const int m = 5;
  Packing p;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      p.x.push_back((a + 0.5) * s);
      p.y.push_back((b + 0.5) * s);
      p.r.push_back(0.5 * d);
    }
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const int k = a * m + b;
      const int right = ((a + 1) % m) * m + b, up = a * m + (b + 1) % m;
      p.contacts.push_back({k, right, kn * delta, 0.0, std::nullopt});
      p.contacts.push_back({k, up, kn * delta, 0.0, std::nullopt});
    }
  p.periodic_box = Vec2(m * s, m * s);
  const Mat2 sigma = sigma_of(p) / (m * s * m * s);
  const double expected = kn * delta * (d - delta) / (s * s);
  EXPECT_NEAR(sigma(0, 0), expected, 1e-12 * expected);
  EXPECT_NEAR(sigma(1, 1), expected, 1e-12 * expected);
  EXPECT_NEAR(sigma(0, 1), 0.0, 1e-12 * expected);
  EXPECT_NEAR(sigma(1, 0), 0.0, 1e-12 * expected);
  EXPECT_NEAR(0.5 * sigma.trace(), expected, 1e-12 * expected);
}

}  // namespace
}  // namespace gn::network
