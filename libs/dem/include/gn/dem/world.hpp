// The DEM world: disks in a box with a flat floor and two vertical walls, open at the top,
// under gravity. Owns the particle state, the contact histories and the time step.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/dem/cell_list.hpp"
#include "gn/dem/contact_law.hpp"
#include "gn/dem/pair_list.hpp"
#include "gn/dem/particles.hpp"

namespace gn::dem {

/// Parameters of the world (docs/model.md). Units: d, m, sqrt(d/g).
struct WorldConfig {
  ContactParams contact;  ///< contact law, grain-grain and grain-wall alike
  double dt = 1.0e-4;     ///< time step [sqrt(d/g)]
  double gravity = 1.0;   ///< acceleration of gravity along -y [g]
  double width = 13.39;   ///< inner width of the box: walls at x = 0 and x = width [d]
  /// Widest Verlet-list skin: pairs closer than R_i + R_j + skin are tracked [d]. While lists
  /// last long (a bed at rest) they are built with a narrower one, down to skin / 4.
  double skin = 0.1;
};

/// Partner codes of wall contacts (the j of a ContactRecord).
enum class Wall : std::int32_t { Floor = -1, Left = -2, Right = -3 };

/// One live contact (overlap > 0) as stored in a snapshot. j >= 0 is a grain (i < j);
/// j < 0 a wall (see Wall). Normal n points from j (or the wall) to i; fn, ft are the force
/// on i along n and t = (-n_y, n_x); xi is the tangential spring; (cx, cy) the contact point.
struct ContactRecord {
  std::int32_t i;
  std::int32_t j;
  double fn;
  double ft;
  double xi;
  double cx;
  double cy;
};

/// Kinematics of the box: vertical position of the floor (and walls) and its velocity.
struct BoxState {
  double y = 0.0;
  double v = 0.0;
};

/// Velocity-Verlet integration (kick-drift-kick) of disks with the contact law of
/// ContactLaw. A step: v += F/m dt/2; x += v dt; F = F(x, v_half, box); v += F/m dt/2
/// (the same splitting as LAMMPS' nve/sphere: damping forces see the half-step velocity).
/// Forces are summed in a fixed order (gravity, walls, then pairs by (i, j)) so results do
/// not depend on when the neighbour list was rebuilt: the same state gives bit-identical
/// trajectories, which makes resume from a stored snapshot bit-exact.
class World {
 public:
  /// Takes the particles as they are. If `forces_valid` is false the initial forces are
  /// computed from the state; if true (restored state) the stored forces are used as is.
  World(const WorldConfig& config, Particles particles, BoxState box = {},
        bool forces_valid = false);

  /// Advances one step; the box moves to `box_next` (its state at t + dt).
  void step(const BoxState& box_next);

  /// Advances by the steps that `run` makes: `run(step)` calls `step(box_next)` once per step,
  /// as it would call World::step(box_next), and looks at nothing of the world in between.
  /// The trajectory is bit for bit that of one World::step per call; between two steps of a
  /// run the closing half-kick of the first and the opening one of the next are taken in one
  /// pass over the grains instead of two (a step of the bed at rest 5% shorter). Until `run`
  /// returns, the velocities are half a kick behind: particles(), mutable_particles() and
  /// kinetic_energy() abort if called. If `run` throws between steps, the world is left as
  /// after its last step; a step that throws leaves it as World::step does.
  template <typename Run>
  void advance(Run&& run) {
    try {
      run([this](const BoxState& box_next) { open_step(box_next); });
    } catch (...) {
      close_step();
      throw;
    }
    close_step();
  }

  [[nodiscard]] const Particles& particles() const {
    GN_ASSERT(!kick_pending_);
    return p_;
  }
  /// Write access to the state between steps (tests, restoring). Anything may change: the
  /// cached weights and the neighbour and wall lists are rebuilt before the next forces.
  [[nodiscard]] Particles& mutable_particles() {
    GN_ASSERT(!kick_pending_);
    weights_valid_ = false;
    stale_lists_ = true;
    return p_;
  }
  [[nodiscard]] const WorldConfig& config() const { return config_; }
  [[nodiscard]] const BoxState& box() const { return box_; }
  [[nodiscard]] std::uint64_t steps() const { return steps_; }

  /// All live contacts, grain-grain sorted by (i, j) then wall contacts by (i, wall).
  [[nodiscard]] std::vector<ContactRecord> contacts() const;
  /// Number of live contacts of each grain (walls included).
  [[nodiscard]] std::vector<int> contact_counts() const;
  /// Calls f(i, j) for every live contact in the order of contacts() (j as there: a grain, or
  /// a Wall code), without computing forces or contact points: the equilibrium detector's
  /// per-check work.
  template <typename F>
  void for_each_contact(F&& f) const {
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      if (pairs_.touching[k])
        f(static_cast<std::int32_t>(pairs_.i[k]), static_cast<std::int32_t>(pairs_.j[k]));
    for (std::size_t k = 0; k < p_.size(); ++k)
      for (std::int32_t w = 0; w < 3; ++w)
        if (walls_[3 * k + static_cast<std::size_t>(w)].touching)
          f(static_cast<std::int32_t>(k), -1 - w);
  }
  /// Restores tangential springs of stored contacts (after constructing from a snapshot).
  void restore_springs(const std::vector<ContactRecord>& stored);
  /// Sets the step counter (restored from a snapshot).
  void set_steps(std::uint64_t steps) { steps_ = steps; }

  /// Kinetic energy, translational plus rotational [m g d].
  [[nodiscard]] double kinetic_energy() const;
  /// Number of neighbour-list rebuilds so far (diagnostics and benchmarks).
  [[nodiscard]] std::uint64_t rebuilds() const { return rebuilds_; }
  /// The skin of the lists now (diagnostics and tests): config().skin or a narrower one.
  [[nodiscard]] double skin() const { return skin_; }
  /// Number of candidate pairs in the neighbour list now (diagnostics and benchmarks).
  [[nodiscard]] std::size_t tracked_pairs() const { return pairs_.size(); }

 private:
  struct WallSpring {
    double xi = 0.0, fn = 0.0, ft = 0.0;
    bool touching = false;
  };

  /// A step without its closing half-kick (v += F/m dt/2 with the new forces), which is left
  /// pending; if one is pending from the step before, it is taken first, grain by grain.
  void open_step(const BoxState& box_next);
  /// Takes the pending half-kick, if any.
  void close_step();
  void rebuild_pairs();
  /// Whether the pair and wall lists still hold every contact that can form this step; may
  /// re-centre the reference positions on the bed's common displacement (see world.cpp).
  bool lists_hold(bool moved_far);
  void compute_forces();  ///< gravity + walls + pairs, with the current positions/velocities
  void wall_pass();       ///< wall forces of the grains near a wall
  /// Forces of wall `W` (kFloor, kLeft, kRight in world.cpp) on its candidate grains.
  template <int W>
  void wall_forces();
  const std::vector<double>& weights();  ///< m g per grain, recomputed after mutable_particles()
  void pair_forces();

  WorldConfig config_;
  ContactLaw law_;
  Particles p_;
  BoxState box_;
  std::uint64_t steps_ = 0;
  std::uint64_t rebuilds_ = 0;
  double skin_;                       ///< skin of the current lists (config().skin for the first)
  std::uint64_t lists_age_ = 0;       ///< steps since the last rebuild
  PairList pairs_;                    ///< sorted by (i, j)
  std::vector<double> pair_scratch_;  ///< working memory of the pair-force kernel
  std::vector<WallSpring> walls_;     ///< 3 per grain: floor, left, right
  std::vector<double> weight_;        ///< m g per grain
  bool weights_valid_ = false;
  bool stale_lists_ = false;   ///< state edited from outside: rebuild before the next forces
  bool kick_pending_ = false;  ///< inside advance(): the last step's closing half-kick not taken
  std::vector<double> x_ref_, y_ref_;  ///< positions at the last rebuild
  double box_ref_y_ = 0.0;             ///< box position at the last rebuild
  /// Displacement common to every grain since the last rebuild (the bed moving as a whole):
  /// the lists hold while every grain is within skin_/2 of its reference shifted by it.
  double shift_x_ = 0.0, shift_y_ = 0.0;
  /// At the last rebuild, the smallest gap (distance to the wall less the radius) of the grains
  /// that are not candidates of the floor, the left and the right wall (at least skin_).
  double floor_gap_ = 0.0, left_gap_ = 0.0, right_gap_ = 0.0;
  /// Per wall (floor, left, right), the grains that may touch it before the next rebuild.
  std::array<std::vector<std::uint32_t>, 3> wall_candidates_;
};

}  // namespace gn::dem
