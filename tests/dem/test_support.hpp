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

}  // namespace gn::dem::test
