// ContactLaw::evaluate against the formulas of docs/model.md, term by term.
#include "gn/dem/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gn::dem {
namespace {

// Every expected value below is a handful of floating-point operations on O(1e5) numbers, so
// the only error is rounding: a relative tolerance of 1e-12 is ~1e4 ulp, far above rounding and
// far below any formula mistake (which would be an O(1) relative change).
constexpr double kRel = 1e-12;

ContactLaw paper_law() { return ContactLaw{ContactParams{}}; }

TEST(ContactLaw, PaperParametersAreTheDefaults) {
  const ContactParams p;
  EXPECT_EQ(p.kn, 1.0e5);
  EXPECT_EQ(p.gamma_n, 300.0);
  EXPECT_NEAR(p.ks, 2.0 / 7.0 * 1.0e5, kRel * p.ks);
  EXPECT_EQ(p.gamma_s, 200.0);
  EXPECT_EQ(p.mu, 0.5);
}

TEST(ContactLaw, NormalForceIsSpringPlusDashpot) {
  const ContactLaw law = paper_law();
  double xi = 0.0;
  // Approaching (vn < 0): the dashpot adds to the spring.
  const ContactForce a = law.evaluate({1e-3, -0.2, 0.0}, 1e-4, xi);
  EXPECT_NEAR(a.fn, 1e5 * 1e-3 + 300.0 * 0.2, kRel * 160.0);
  // Separating slowly (vn > 0, spring still wins): the dashpot subtracts.
  const ContactForce b = law.evaluate({1e-3, 0.1, 0.0}, 1e-4, xi);
  EXPECT_NEAR(b.fn, 1e5 * 1e-3 - 300.0 * 0.1, kRel * 100.0);
}

TEST(ContactLaw, NormalForceIsClippedAtZeroNoAttraction) {
  const ContactLaw law = paper_law();
  double xi = 0.0;
  // kn delta - gamma_n vn = 1e5 * 1e-4 - 300 * 0.1 = -20 < 0: clipped to exactly 0.
  const ContactForce f = law.evaluate({1e-4, 0.1, 0.0}, 1e-4, xi);
  EXPECT_EQ(f.fn, 0.0);
  // With fn = 0 the Coulomb limit is 0: no tangential force either, whatever vt.
  double xi2 = 0.0;
  const ContactForce g = law.evaluate({1e-4, 0.1, 0.3}, 1e-4, xi2);
  EXPECT_EQ(g.fn, 0.0);
  EXPECT_EQ(g.ft, 0.0);
  EXPECT_EQ(xi2, 0.0);  // ks |xi| = mu fn = 0
}

TEST(ContactLaw, TangentialSpringAccumulatesVtDtWhileSticking) {
  ContactParams p;
  p.mu = 1e6;  // no sliding: isolate the spring
  const ContactLaw law{p};
  const double dt = 1e-4;
  const double vts[] = {0.3, -0.1, 0.25, 0.05};
  double xi = 0.0, expected_xi = 0.0;
  for (const double vt : vts) {
    const ContactForce f = law.evaluate({1e-3, 0.0, vt}, dt, xi);
    expected_xi += vt * dt;
    EXPECT_NEAR(xi, expected_xi, 1e-15);  // sums of four 1e-5 numbers: rounding only
    EXPECT_NEAR(f.ft, -p.ks * expected_xi - p.gamma_s * vt, kRel * 100.0);
    EXPECT_NEAR(f.fn, p.kn * 1e-3, kRel * 100.0);
  }
}

TEST(ContactLaw, StickingBelowTheCoulombLimitKeepsTheSpring) {
  const ContactLaw law = paper_law();
  const ContactParams& p = law.p;
  // fn = 1e5 * 1e-3 = 100, limit mu fn = 50. Spring xi = -1e-4 gives -ks xi = 2.857,
  // vt = 1e-3 gives -gamma_s vt = -0.2: |ft| = 2.657 < 50, so it sticks.
  double xi = -1e-4;
  const double vt = 1e-3, dt = 1e-4;
  const ContactForce f = law.evaluate({1e-3, 0.0, vt}, dt, xi);
  const double xi_expected = -1e-4 + vt * dt;
  EXPECT_NEAR(xi, xi_expected, 1e-18);
  EXPECT_NEAR(f.ft, -p.ks * xi_expected - p.gamma_s * vt, kRel * 3.0);
  EXPECT_LT(std::fabs(f.ft), p.mu * f.fn);
}

TEST(ContactLaw, CoulombLimitClipsAndResetsTheSpring) {
  const ContactLaw law = paper_law();
  const ContactParams& p = law.p;
  const double dt = 1e-4;
  // Both signs of the trial force: a spring pushed beyond the limit either way.
  for (const double sign : {1.0, -1.0}) {
    double xi = sign * 1e-2;  // -ks xi = -/+ 285.7, far beyond mu fn = 50
    const double vt = sign * 0.1;
    const ContactForce f = law.evaluate({1e-3, 0.0, vt}, dt, xi);
    const double fn = p.kn * 1e-3;
    EXPECT_NEAR(f.fn, fn, kRel * fn);
    // The trial force -ks (xi + vt dt) - gamma_s vt has the sign of -sign; |ft| = mu fn.
    EXPECT_NEAR(f.ft, -sign * p.mu * fn, kRel * fn);
    // Reset: ks |xi| = mu fn and -ks xi has the sign (and value) of ft.
    EXPECT_NEAR(p.ks * std::fabs(xi), p.mu * fn, kRel * fn);
    EXPECT_NEAR(-p.ks * xi, f.ft, kRel * fn);
  }
}

TEST(ContactLaw, DashpotAloneCanTriggerSliding) {
  const ContactLaw law = paper_law();
  const ContactParams& p = law.p;
  // Fresh contact (xi = 0) with fn = 1 and vt = 0.1: trial ft = -ks vt dt - gamma_s vt
  // = -0.2857 - 20 = -20.29, beyond mu fn = 0.5, so it slides from the first step and the
  // spring is set to ks xi = +mu fn (so that -ks xi = ft = -0.5).
  double xi = 0.0;
  const ContactForce f = law.evaluate({1e-5, 0.0, 0.1}, 1e-4, xi);
  EXPECT_NEAR(f.fn, 1.0, kRel);
  EXPECT_NEAR(f.ft, -0.5, kRel);
  EXPECT_NEAR(xi, 0.5 / p.ks, kRel * 0.5 / p.ks);
}

}  // namespace
}  // namespace gn::dem
