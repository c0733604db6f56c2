// Small builders shared by the gn::dem tests: one-grain and two-grain scenes in the paper units,
// random periodic starts, and the state hash and bit comparison of the determinism tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <vector>

#include "gn/dem/compression.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/periodic_world.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"

namespace gn::dem::test {

/// Radius and mass of the unit grain (d = 1, m = 1 with kUnitDensity).
inline constexpr double kR = 0.5;
inline constexpr double kM = 1.0;
inline constexpr double kI = 0.5 * kM * kR * kR;  // solid disk

/// A unit grain at (x, y) with the given velocity and spin.
inline Particles one_grain(double x, double y, double vx = 0.0, double vy = 0.0,
                           double omega = 0.0) {
  Particles p;
  p.add(x, y, kR, kUnitDensity);
  p.vx[0] = vx;
  p.vy[0] = vy;
  p.omega[0] = omega;
  return p;
}

/// Paper parameters (the defaults) in a box of the given width and gravity.
inline WorldConfig paper_config(double width = 13.39, double gravity = 1.0) {
  WorldConfig c;
  c.width = width;
  c.gravity = gravity;
  return c;
}

/// Contact record between grain i and partner j (a grain index or a Wall code), if live.
inline const ContactRecord* find_contact(const std::vector<ContactRecord>& cs, std::int32_t i,
                                         std::int32_t j) {
  for (const ContactRecord& c : cs)
    if (c.i == i && c.j == j) return &c;
  return nullptr;
}

inline constexpr std::int32_t code(Wall w) { return static_cast<std::int32_t>(w); }

/// Reference solution of a head-on collision, independent of World: RK4 (step h) of
///   m_eff x'' = g m_eff - max(0, kn x + gamma_n x'),  x(0) = 0, x'(0) = v0,
/// for the overlap x, until x < 0. Returns the outgoing speed and the contact duration.
struct OscillatorRun {
  double v_out, duration;
};
inline OscillatorRun integrate_clipped_oscillator(double m_eff, const ContactParams& p, double v0,
                                                  double g, double h = 1e-7) {
  const auto acc = [&](double x, double v) {
    const double f = p.kn * x + p.gamma_n * v;
    return g - (f > 0.0 ? f : 0.0) / m_eff;
  };
  double x = 0.0, v = v0, t = 0.0;
  do {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    t += h;
  } while (x > 0.0);
  return {-v, t};
}

/// The box of a Gamma = 4 tap at step k, as dem::tap moves it: for driving a World by hand
/// along a tap, so that a run can be cut or inspected mid-tap (box moving). The short tap of
/// the literal nu (3184 steps of motion), so that a few thousand steps cover rise, fall and rest.
inline BoxState tap_box(std::uint64_t k, double dt) {
  const TapParams tp{4.0, kLiteralPaperNu};
  const double t = static_cast<double>(k) * dt, w = 2.0 * std::numbers::pi * tp.nu;
  if (t >= 0.5 / tp.nu) return BoxState{};
  const double a = tp.amplitude(1.0);
  return BoxState{a * std::sin(w * t), a * w * std::cos(w * t)};
}

/// A PeriodicWorld on the random bidisperse start (BidisperseParams defaults: phi 0.45,
/// ratio 1.4) of n grains and the given seed.
inline PeriodicWorld dilute_periodic(int n, std::uint64_t seed, const PeriodicConfig& config = {}) {
  BidisperseParams grains;
  grains.n = n;
  grains.seed = seed;
  const PeriodicState start = random_periodic(grains);
  return PeriodicWorld(config, start.particles, start.side);
}

/// FNV-1a (64 bit) over raw bytes: the state hashes of the determinism tests.
class Fnv1a {
 public:
  void add(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      h_ ^= b[k];
      h_ *= 0x100000001b3ull;
    }
  }
  void add(const std::vector<double>& v) { add(v.data(), v.size() * sizeof(double)); }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

/// Hash of a world's state: positions, velocities, angles, spins, the contacts with their
/// springs, the box side (periodic worlds only) and the step count. For a World the bytes
/// hashed are those the committed hash of determinism_test.cpp was made from.
template <typename AnyWorld>
std::uint64_t state_hash(const AnyWorld& w) {
  Fnv1a h;
  const Particles& p = w.particles();
  for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.theta, &p.omega}) h.add(*v);
  for (const ContactRecord& c : w.contacts()) {
    h.add(&c.i, sizeof c.i);
    h.add(&c.j, sizeof c.j);
    h.add(&c.xi, sizeof c.xi);
  }
  if constexpr (requires { w.side(); }) {
    const double side = w.side();
    h.add(&side, sizeof side);
  }
  const std::uint64_t steps = w.steps();
  h.add(&steps, sizeof steps);
  return h.value();
}

/// Two worlds in the same state bit for bit: every particle array (forces included), every
/// contact with its spring and force, the box side (periodic worlds), the step count.
template <typename AnyWorld>
void expect_bit_identical(const AnyWorld& a, const AnyWorld& b) {
  const Particles &p = a.particles(), &q = b.particles();
  for (const auto member :
       {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::theta,
        &Particles::omega, &Particles::fx, &Particles::fy, &Particles::torque})
    EXPECT_TRUE(same_bits(p.*member, q.*member));
  const auto ca = a.contacts(), cb = b.contacts();
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k) {
    EXPECT_EQ(ca[k].i, cb[k].i);
    EXPECT_EQ(ca[k].j, cb[k].j);
    EXPECT_EQ(std::memcmp(&ca[k].xi, &cb[k].xi, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&ca[k].fn, &cb[k].fn, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&ca[k].ft, &cb[k].ft, sizeof(double)), 0);
  }
  if constexpr (requires { a.side(); }) {
    EXPECT_EQ(a.side(), b.side());
  }
  EXPECT_EQ(a.steps(), b.steps());
}

}  // namespace gn::dem::test
