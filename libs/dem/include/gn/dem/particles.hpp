// Particle state as flat arrays, one per property (hot data for the force and integration loops).
#pragma once

#include <cstddef>
#include <vector>

namespace gn::dem {

/// State of N disks. Index k is the stable particle id: nothing is ever reordered.
/// Units: lengths in grain diameters d, masses in m, time in sqrt(d/g).
struct Particles {
  std::vector<double> x, y;          ///< centre position
  std::vector<double> vx, vy;        ///< velocity
  std::vector<double> theta, omega;  ///< rotation angle (counter-clockwise) and angular velocity
  std::vector<double> fx, fy;        ///< total force of the last force evaluation
  std::vector<double> torque;        ///< total torque of the last force evaluation
  std::vector<double> r;             ///< radius
  std::vector<double> inv_mass;      ///< 1/m, m = density * pi r^2
  std::vector<double> inv_inertia;   ///< 1/I, I = m r^2 / 2 (solid disk)

  [[nodiscard]] std::size_t size() const { return x.size(); }

  /// Appends a disk at rest. `density` is the mass per unit area (default 4/pi: a disk of
  /// diameter 1 has mass 1).
  void add(double px, double py, double radius, double density);
  /// Resizes every array to n, zero-filled (used when loading a stored state).
  void resize(std::size_t n);
  /// Recomputes inv_mass and inv_inertia from r and the density.
  void set_masses(double density);
};

/// Kinetic energy of the disks, translational plus rotational [m g d], summed by index.
[[nodiscard]] double kinetic_energy(const Particles& p);

/// Mass per unit area for which a grain of diameter 1 has mass 1.
inline constexpr double kUnitDensity = 4.0 / 3.14159265358979323846;

}  // namespace gn::dem
