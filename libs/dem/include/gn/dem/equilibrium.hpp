// Equilibrium detector: contact-set stability plus a speed threshold, with a time cap.
#pragma once

#include <cstdint>
#include <vector>

#include "gn/dem/world.hpp"

namespace gn::dem {

/// Thresholds of the equilibrium criterion (ours; the paper gives none). All recorded per run.
struct EquilibriumParams {
  std::uint64_t check_every = 100;    ///< steps between checks
  std::uint64_t stable_steps = 2000;  ///< the contact set must be unchanged this many steps
  double v_tol = 1.0e-3;              ///< largest grain speed (|v| and R|omega|) [sqrt(g d)]
  double max_relax = 200.0;           ///< cap on the relaxation time [sqrt(d/g)]; flagged
};

/// Number of free rollers (grains whose only contact is the floor) of the world as it is now.
int count_free_rollers(const World& world);

/// Decides when a relaxing packing is in mechanical equilibrium.
///
/// The packing is in equilibrium when (a) every grain touches something (a grain without
/// contacts is in free flight under gravity, even at the top of its arc, where it is
/// momentarily at rest); (b) the set of contacts, grain-grain and grain-wall, has not
/// changed over the last `stable_steps` steps (sampled every `check_every`); and (c) no grain
/// moves faster than `v_tol` (|v| and R|omega|), except free rollers.
///
/// A free roller is a grain whose only contact is the floor. Its forces balance (weight
/// against the floor's normal force; no tangential force in pure rolling), so it is in
/// mechanical equilibrium, but ideal disks have no rolling resistance and pure rolling
/// dissipates nothing in this contact law: it may roll at constant speed indefinitely. It
/// carries no load of the packing (a rattler). Requiring it to stop would make the
/// relaxation time depend on how long it takes to rattle to rest between its neighbours
/// (tens of time units, found in a prototype). It still cannot change the packing unseen:
/// the moment it touches another grain the contact set changes and the clock restarts.
/// The number of free rollers is stored on each snapshot (n_rattlers).
class EquilibriumDetector {
 public:
  explicit EquilibriumDetector(const EquilibriumParams& params) : p_(params) {}

  /// Forgets the history: call at the start of each relaxation.
  void reset(std::uint64_t step);
  /// Checks the world at its current step (call every step; it samples every check_every).
  /// Returns true once the packing is in equilibrium.
  bool update(const World& world);
  /// Steps from `step` to the next check after it (1 to check_every). Between two checks
  /// update() returns false and looks at nothing, so those steps may run without it.
  [[nodiscard]] std::uint64_t steps_to_check(std::uint64_t step) const {
    return p_.check_every - (step - start_) % p_.check_every;
  }
  /// Number of free rollers at the last check.
  [[nodiscard]] int rattlers() const { return rattlers_; }
  [[nodiscard]] const EquilibriumParams& params() const { return p_; }

 private:
  EquilibriumParams p_;
  std::uint64_t start_ = 0;              ///< step of reset()
  std::uint64_t stable_since_ = 0;       ///< step at which the current contact set was first seen
  std::vector<std::int64_t> signature_;  ///< the contact set since stable_since_
  std::vector<std::int64_t> next_signature_;  ///< scratch: the contact set at this check
  std::vector<int> count_;                    ///< scratch: contacts per grain
  std::vector<char> roller_;                  ///< scratch: 1 for a free roller
  int rattlers_ = 0;
  bool have_signature_ = false;
};

}  // namespace gn::dem
