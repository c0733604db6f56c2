// The DEM world of compress: disks in a periodic square box without gravity, whose side can
// be changed affinely between steps. Same contact law and integrator as World.
#pragma once

#include <cstdint>
#include <vector>

#include "gn/dem/contact_law.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/world.hpp"

namespace gn::dem {

/// Parameters of the periodic world. Units as World (d, m, sqrt(d/g)); there is no gravity.
struct PeriodicConfig {
  ContactParams contact;  ///< contact law (the paper's values by default; mu is an option)
  double dt = 1.0e-4;     ///< time step
  double skin = 0.1;      ///< Verlet-list skin [d]
  /// Background viscous damping: every grain feels -drag m v and -drag I omega. 0 during
  /// compression; Compressor::relax() switches it on to bring rattlers to rest.
  double drag = 0.0;
};

/// Stress of the contact network, sigma_ab = (1/A) sum_c l_a F_b over grain-grain contacts,
/// l = r_i - r_j (minimum image) and F the force on i. Repulsive contacts give a positive
/// trace. The kinetic part is not included (the packings stored are at rest).
struct Stress {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;
  [[nodiscard]] double trace() const { return xx + yy; }
  /// Pressure P = Tr(sigma) / 2 (two dimensions).
  [[nodiscard]] double pressure() const { return 0.5 * trace(); }
};

/// Velocity-Verlet (KDK) integration of disks in the periodic square [0, L)^2 with the
/// contact law of ContactLaw, minimum-image pairs, forces summed by (i, j) so results do not
/// depend on neighbour-list rebuilds (bit-exact resume, as World).
class PeriodicWorld {
 public:
  /// Takes the particles as they are (centres are wrapped into [0, side)). If
  /// `forces_valid` is false the initial forces are computed; if true the stored ones are used.
  PeriodicWorld(const PeriodicConfig& config, Particles particles, double side,
                bool forces_valid = false);

  /// Advances one step at the current box side.
  void step();
  /// Changes the box side to `side` and maps every centre affinely, x -> x side/L (velocities
  /// unchanged: they are peculiar velocities). The forces are recomputed for the new state.
  void set_side(double side);
  /// Changes the background drag (relaxation on, compression off).
  void set_drag(double drag);

  [[nodiscard]] double side() const { return side_; }
  [[nodiscard]] const Particles& particles() const;
  [[nodiscard]] const PeriodicConfig& config() const;
  [[nodiscard]] std::uint64_t steps() const;
  void set_steps(std::uint64_t steps);

  /// Packing fraction sum pi r^2 / side^2 (exact: no boundary effects).
  [[nodiscard]] double phi() const;
  /// Live grain-grain contacts sorted by (i, j) (j >= 0 always). The contact point is in the
  /// middle of the overlap along the minimum-image line of centres, wrapped into [0, side).
  [[nodiscard]] std::vector<ContactRecord> contacts() const;
  [[nodiscard]] std::vector<int> contact_counts() const;
  /// Restores tangential springs of stored contacts (after constructing from a snapshot).
  void restore_springs(const std::vector<ContactRecord>& stored);
  [[nodiscard]] Stress stress() const;
  [[nodiscard]] double kinetic_energy() const;
  /// Largest grain speed, max over grains of |v| and R |omega|.
  [[nodiscard]] double max_speed() const;
  /// Total linear momentum (tests: conserved without drag).
  [[nodiscard]] Vec2 momentum() const;

 private:
  double side_ = 0.0;
  // implementation's choice
};

}  // namespace gn::dem
