// Tests of the force moment tensor: two-grain and wall cases in closed form, rotation covariance.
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
  // n (from j to i) = (-1, 0), force on i = F n = (-F, 0), r_i = (0.5, 0): xx = -0.5 F; grain j
  // likewise (r_j = (-0.5, 0), F_j = (F, 0)): total xx = -F |d| = -F, all else 0.
  const Mat2 s = sigma_of(two_grains(2.0, 0.0));
  EXPECT_NEAR(s(0, 0), -2.0, 1e-15);
  EXPECT_NEAR(s(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(s(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(s(1, 1), 0.0, 1e-15);
}

TEST(ForceMoment, TangentialForceGivesTheOffDiagonalTerm) {
  // t = (-n_y, n_x) = (0, -1): force on i = (-F, -T). xy = r_x F_y: i gives 0.5 (-T), j gives
  // (-0.5)(T): total -T. yx = r_y F_x = 0 (r along x).
  const Mat2 s = sigma_of(two_grains(2.0, 0.3));
  EXPECT_NEAR(s(0, 0), -2.0, 1e-15);
  EXPECT_NEAR(s(0, 1), -0.3, 1e-15);
  EXPECT_NEAR(s(1, 0), 0.0, 1e-15);
}

TEST(ForceMoment, RegionCountsEachGrainInIt) {
  // Only grain 0 in the region: half of the pair's xx.
  const Mat2 s = sigma_of(two_grains(2.0, 0.0), Region::bounds(-0.5, 0.5, -1, 1));
  EXPECT_NEAR(s(0, 0), -1.0, 1e-15);
}

TEST(ForceMoment, WallContactNeedsItsPoint) {
  // Grain of radius 0.5 resting at (0, 0.5) on the floor with F_n = 1 (its weight): r = (0,-0.5),
  // n = (0, 1), F = (0, 1): yy = -0.5. Without the contact point it is skipped and counted.
  Packing p;
  p.x = {0.0};
  p.y = {0.5};
  p.r = {0.5};
  p.contacts = {{0, -1, 1.0, 0.0, Vec2(0.0, 0.0)}};
  ForceMomentTensor s(p, Region::whole());
  s.run();
  EXPECT_NEAR(s.sigma()(1, 1), -0.5, 1e-15);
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
  Packing p = testing::random_planar_packing(3, 10.0, 10.0, 600, 1.05);
  for (std::size_t k = 0; k < p.r.size(); ++k) p.r[k] = 0.52;
  for (ContactRecord& c : p.contacts) c.ft = 0.1 * c.fn;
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
  EXPECT_LT(s.trace(), 0.0);  // repulsive contacts: negative trace in this convention
}

}  // namespace
}  // namespace gn::network
