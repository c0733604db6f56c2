// World's pair and wall lists between rebuilds: they must hold every contact, also when they
// follow a bed that moves as a whole (World::lists_hold), and they must follow it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "gn/dem/deposit.hpp"
#include "gn/dem/equilibrium.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "integrator.hpp"
#include "sanitized.hpp"
#include "test_support.hpp"

namespace gn::dem {
namespace {

/// Every overlapping grain pair and grain-wall pair, found from the positions alone (all
/// pairs), against the contacts the world's lists report: they must be the same set.
void expect_lists_hold_every_contact(const World& world) {
  const Particles& p = world.particles();
  std::set<std::pair<int, int>> expected, found;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], reach = p.r[i] + p.r[j];
      if (dx * dx + dy * dy < reach * reach)
        expected.emplace(static_cast<int>(i), static_cast<int>(j));
    }
    const int k = static_cast<int>(i);
    if (p.r[i] - (p.y[i] - world.box().y) > 0.0) expected.emplace(k, -1);
    if (p.r[i] - p.x[i] > 0.0) expected.emplace(k, -2);
    if (p.r[i] - (world.config().width - p.x[i]) > 0.0) expected.emplace(k, -3);
  }
  for (const ContactRecord& c : world.contacts()) found.emplace(c.i, c.j);
  ASSERT_EQ(found, expected) << "at step " << world.steps();
}

/// 64 grains in a 6.39 d box, settled.
World settled_bed() {
  DepositParams dep;
  dep.n = 64;
  dep.width = 6.39;
  WorldConfig config;
  config.width = dep.width;
  World world(config, random_column(dep));
  EquilibriumDetector detector(EquilibriumParams{});
  relax(world, detector);
  return world;
}

TEST(NeighbourLists, FollowABedThrownAsAWhole) {
  // The settled bed given 5 sqrt(gd) upwards, every grain alike: it flies 12.5 d up and back
  // nearly as one block (the grains at the side walls are slowed by wall friction, so some
  // relative motion remains). The plain Verlet rule (rebuild when a grain is skin/2 from where
  // it was at the last rebuild) rebuilds at least once per skin/2 that the centre of mass
  // travels; following the common displacement, the lists must last longer.
  World world = settled_bed();
  for (double& vy : world.mutable_particles().vy) vy += 5.0;
  world.step(BoxState{});  // the rebuild that mutable_particles() asks for
  const std::uint64_t rebuilds0 = world.rebuilds();
  const auto centre_y = [&world] {
    double sum = 0.0;
    for (const double y : world.particles().y) sum += y;
    return sum / static_cast<double>(world.particles().size());
  };
  double path = 0.0, y_prev = centre_y();
  for (int s = 0; s < 95000; ++s) {  // 9.5 time units: still in the air (10 to land)
    world.step(BoxState{});
    const double y = centre_y();
    path += std::abs(y - y_prev);
    y_prev = y;
    if (s % 10 == 0) expect_lists_hold_every_contact(world);
    if (HasFatalFailure()) return;
  }
  const double plain_at_least = path / (0.5 * world.config().skin);  // 380 here
  // Measured: 315 rebuilds (the real 512-grain bed in its 13.39 d box, thrown by a Gamma = 30
  // tap, gains more: 40.8 -> 21.7 rebuilds per 1000 steps, docs/studies/tap-time.md).
  EXPECT_LT(static_cast<double>(world.rebuilds() - rebuilds0), plain_at_least);
  for (int s = 0; s < 50000; ++s) {  // the landing
    world.step(BoxState{});
    if (s % 10 == 0) expect_lists_hold_every_contact(world);
    if (HasFatalFailure()) return;
  }
}

TEST(NeighbourLists, SeeGrainsFallingAsOneReachTheFloor) {
  // Three grains far apart, at rest 2.5 d above the floor, fall side by side: they move exactly
  // alike, so following their common displacement no grain ever leaves its shifted reference,
  // and it is the floor's own bound (the smallest gap of the grains that are no floor
  // candidates, against the common fall) that must rebuild the lists before they land (after
  // sqrt(5) time units) and bounce.
  Particles p;
  for (const double x : {2.0, 5.0, 8.0}) p.add(x, 3.0, 0.5, kUnitDensity);
  WorldConfig config;
  World world(config, std::move(p));
  int floor_steps = 0;
  for (int s = 0; s < 40000; ++s) {
    world.step(BoxState{});
    if (s >= 20000) expect_lists_hold_every_contact(world);
    if (HasFatalFailure()) return;
    floor_steps += world.contact_counts()[0];
  }
  EXPECT_GT(floor_steps, 0);  // it did land within the checked steps
}

TEST(NeighbourLists, HoldEveryContactThroughAHardTap) {
  // A Gamma = 30 tap of the slow pulse (nu = 0.25): the box starts up at 19 sqrt(gd) and
  // decelerates at up to 30 g, so the bed is kicked, leaves the box, spreads ~180 d high and
  // rains down. Every 10th step of the motion and of the first 4*10^5 steps after it (flight,
  // landing, most of the settling) is checked against all pairs.
  World world = settled_bed();
  expect_lists_hold_every_contact(world);
  TapParams tap;
  tap.gamma = 30.0;
  tap.nu = 0.25;
  const double a = tap.amplitude(world.config().gravity), w = 2.0 * std::numbers::pi * tap.nu;
  const double dt = world.config().dt;
  for (int k = 1; static_cast<double>(k) * dt < 0.5 / tap.nu; ++k) {
    const double t = static_cast<double>(k) * dt;
    world.step(BoxState{a * std::sin(w * t), a * w * std::cos(w * t)});
    if (k % 10 == 0) expect_lists_hold_every_contact(world);
    if (HasFatalFailure()) return;
  }
  for (int s = 0; s < 400000; ++s) {
    world.step(BoxState{});
    if (s % 10 == 0) expect_lists_hold_every_contact(world);
    if (HasFatalFailure()) return;
  }
}

TEST(NeighbourLists, WhichPairsTheyHoldChangesNoTrajectory) {
  // The Gamma = 30 tap above, twice from the settled bed: with the default skin (0.1: lists
  // rebuilt every few tens of steps while the grains rain down) and with a skin of 1000 d, so
  // wide that the lists hold every pair of the 64 grains throughout (the bed rises ~180 d). Only
  // touching pairs exert forces, in (i, j) order, so the pairs tracked beyond them must change
  // nothing: the two runs bit-identical through the motion and 3*10^5 steps of flight and
  // landing (~3 s for the all-pairs run). This is what makes the skin a cost, not physics.
  // The default run's lists change their skin on the way (widest while the grains rain down,
  // narrower where they last long), taking all three values, so this also shows that the skin
  // World picks changes nothing.
  GN_SKIP_UNDER_SANITIZERS("HoldEveryContactThroughAHardTap, the same tap with the lists rebuilt");
  World lists = settled_bed();
  WorldConfig wide = lists.config();
  wide.skin = 1000.0;
  World all_pairs(wide, lists.particles(), lists.box(), true);
  all_pairs.restore_springs(lists.contacts());
  all_pairs.set_steps(lists.steps());
  TapParams tap;
  tap.gamma = 30.0;
  tap.nu = 0.25;
  const double a = tap.amplitude(wide.gravity), w = 2.0 * std::numbers::pi * tap.nu;
  const double dt = wide.dt;
  const std::uint64_t rebuilds0 = lists.rebuilds();
  std::set<double> skins{lists.skin()};
  for (int k = 1; static_cast<double>(k) * dt < 0.5 / tap.nu; ++k) {
    const double t = static_cast<double>(k) * dt;
    const BoxState box{a * std::sin(w * t), a * w * std::cos(w * t)};
    lists.step(box);
    all_pairs.step(box);
    skins.insert(lists.skin());
  }
  for (int s = 0; s < 300000; ++s) {
    lists.step(BoxState{});
    all_pairs.step(BoxState{});
    skins.insert(lists.skin());
  }
  test::expect_bit_identical(lists, all_pairs);
  const double widest = lists.config().skin;
  EXPECT_EQ(skins, (std::set<double>{0.25 * widest, 0.5 * widest, widest}));
  // The constructor's build and the one restore_springs asks for: it held every pair after.
  EXPECT_EQ(all_pairs.rebuilds(), 2u);
  EXPECT_GT(lists.rebuilds() - rebuilds0, 1000u);  // the other one did rebuild, many times
}

// lists_hold centres the common displacement on the range of the displacements, which the AVX2
// loop takes four grains at a time: it must find the scalar loop's range (vector min and max
// differ from std::min and std::max only for NaNs and signed zeros), for any count of grains,
// wherever the extremes are (every lane, the scalar tail, the first grain).
TEST(NeighbourLists, Avx2DisplacementRangeIsTheScalarOne) {
  if (!detail::cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> position(0.0, 40.0), step(-0.07, 0.07);
  int checked = 0;
  for (std::size_t n = 1; n <= 41; ++n) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> x(n), y(n), xr(n), yr(n);
      for (std::size_t k = 0; k < n; ++k) {
        xr[k] = position(rng);
        yr[k] = position(rng);
        x[k] = xr[k] + step(rng);
        y[k] = yr[k] + step(rng);
      }
      // One grain far out on each side, at positions that cycle through lanes and tail.
      const std::size_t far = static_cast<std::size_t>(trial) % n;
      x[far] = xr[far] + 0.5;
      y[(far + 1) % n] = yr[(far + 1) % n] - 0.5;
      const detail::DisplacementRange s =
          detail::scalar_displacement_range(n, x.data(), y.data(), xr.data(), yr.data());
      const detail::DisplacementRange v =
          detail::avx2_displacement_range(n, x.data(), y.data(), xr.data(), yr.data());
      EXPECT_EQ(v.lo_x, s.lo_x) << "n " << n;
      EXPECT_EQ(v.hi_x, s.hi_x) << "n " << n;
      EXPECT_EQ(v.lo_y, s.lo_y) << "n " << n;
      EXPECT_EQ(v.hi_y, s.hi_y) << "n " << n;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 41 * 50);
}

}  // namespace
}  // namespace gn::dem
