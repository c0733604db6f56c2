// Small builders shared by the gn::dem tests: one-grain and two-grain scenes in the paper units.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gn/dem/particles.hpp"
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

}  // namespace gn::dem::test
