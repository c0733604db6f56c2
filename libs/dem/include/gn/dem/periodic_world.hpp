// The DEM world of compress: disks in a periodic square box without gravity, whose side can
// be changed affinely between steps. Same contact law and integrator as World.
#pragma once

#include <cstdint>
#include <vector>

#include "gn/core/vec.hpp"
#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/world.hpp"

namespace gn::dem {

/// Parameters of the periodic world. Units as World (d, m, sqrt(d/g)); there is no gravity.
struct PeriodicConfig {
  ContactParams contact;  ///< contact law (the paper's values by default; mu is an option)
  double dt = 1.0e-4;     ///< time step
  double skin = 0.1;      ///< Verlet-list skin [d]
  /// Background viscous damping: every grain feels -drag m v and -drag I omega (evaluated,
  /// like the contact damping, with the half-step velocity). 0 during compression; relax()
  /// switches it on to bring rattlers to rest. Why: without gravity a grain that has lost
  /// its contacts (a rattler) keeps its velocity forever, and the only other dissipation is
  /// in the contacts; the drag ends free flight and damps the slow collective modes of a
  /// packing near jamming, so that relaxation reaches rest in a few 1/drag. It acts on
  /// velocities only, so the relaxed (static) forces do not depend on it.
  double drag = 0.0;
};

/// Stress of the contact network, sigma_ab = (1/A) sum_c l_a F_b over grain-grain contacts,
/// l = r_i - r_j (minimum image) and F the force on i: compression positive, the project's one
/// convention (docs/network.md), so a jammed packing has P > 0. The kinetic part is not
/// included (the packings stored are at rest).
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
  /// Takes the particles as they are (centres are wrapped into [0, side), as they are again
  /// after every step). If `forces_valid` is false the initial forces are computed for the
  /// state as it is, without advancing the springs (no time passes; World's first
  /// evaluation advances them by one step); if true the stored ones are used. The drag in
  /// force is config.drag, so a world rebuilt from config() and a copy of the state goes on
  /// with the drag it had.
  PeriodicWorld(const PeriodicConfig& config, Particles particles, double side,
                bool forces_valid = false);

  /// Advances one step at the current box side.
  void step();
  /// Advances one step during which the box side changes to `side_next`: kick, drift, the
  /// affine map of the centres to the new side (as set_side), forces, kick. One force
  /// evaluation per step (set_side then step() would need two); compression uses it.
  void step(double side_next);
  /// Changes the box side to `side` and maps every centre affinely, x -> x side/L (velocities
  /// unchanged: they are peculiar velocities). The forces are recomputed for the new state
  /// (no time passes: the springs are not advanced). The side must exceed 2 (2 R_max + skin).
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
  /// Number of neighbour-list rebuilds so far (diagnostics and benchmarks).
  [[nodiscard]] std::uint64_t rebuilds() const { return rebuilds_; }

 private:
  void check_side(double side) const;
  /// Maps centres and reference positions by side/side_ and wraps them into the new box.
  void remap(double side);
  /// How far a grain may move from its reference position, once the box has the given side,
  /// before a pair outside the list could touch (the skin less what compression used up).
  [[nodiscard]] double displacement_limit(double side) const;
  [[nodiscard]] bool moved_beyond(double limit) const;
  void rebuild_pairs();
  void add_drag();
  void evaluate_forces();  ///< forces of the current state without advancing the springs

  PeriodicConfig config_;
  ContactLaw law_;
  Particles p_;
  double side_ = 0.0;
  double side_ref_ = 0.0;  ///< side at the last rebuild
  double r_max_ = 0.0;
  double grain_area_ = 0.0;  ///< sum of pi r^2, by index
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  PairList pairs_;                    ///< sorted by (i, j)
  std::vector<double> pair_scratch_;  ///< working memory of the pair-force kernel
  std::vector<double> x_ref_,
      y_ref_;                      ///< centres at the last rebuild, mapped and wrapped with them
  std::vector<double> no_weight_;  ///< zeros: the integrator's force reset without gravity
};

}  // namespace gn::dem
