// The one layer of number checks every tool's validate() uses: finite values in physically
// meaningful ranges, step counts that stay exact, memory that fits. Each check throws
// UsageError naming the option and its value (exit 2), before any file is opened.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

#include "gn/dem/contact_law.hpp"

namespace gn::app {

/// Largest number of time steps of one phase (a tap's motion, a relaxation, a compression):
/// 2^53, so that step counts and times t = k dt stay exact doubles.
inline constexpr double kMaxSteps = 9007199254740992.0;
/// Largest length in grain diameters: the positions must still resolve the contact overlaps
/// (mg/k_n = 1e-5 d with the paper's values; a double at 1e6 resolves 2e-10).
inline constexpr double kMaxLength = 1e6;
/// dt must be at most this fraction of the contact time sqrt(m_eff / k): velocity Verlet is
/// unstable beyond 2, and 0.2 still resolves a collision (pi sqrt(m_eff/k_n)) in 15 steps.
/// The paper's dt = 1e-4 is 0.045 of it.
inline constexpr double kMaxDtOverContactTime = 0.2;

/// Largest friction coefficient: beyond it the Coulomb limit never binds in a packing (as good
/// as infinite friction).
inline constexpr double kMaxMu = 1e3;
/// Largest speed that can count as "at rest": a grain at sqrt(g d) still rises d/2.
inline constexpr double kMaxRestSpeed = 1.0;
/// Longest interval between progress lines, in seconds (11 days).
inline constexpr double kMaxProgressEvery = 1e6;

/// `value` finite and > 0 (and at most `hi`, if given).
void require_positive(std::string_view option, double value, double hi = HUGE_VAL);
/// `value` finite and >= 0.
void require_non_negative(std::string_view option, double value);
/// `value` finite and in [lo, hi].
void require_within(std::string_view option, double value, double lo, double hi);
/// An integer option in [lo, hi]; `why` (if any) says where the bound comes from.
void require_within(std::string_view option, std::int64_t value, std::int64_t lo, std::int64_t hi,
                    std::string_view why = {});
/// An unsigned option in [lo, hi].
void require_within(std::string_view option, std::uint64_t value, std::uint64_t lo,
                    std::uint64_t hi, std::string_view why = {});

/// A phase of `duration` (time units) at time step dt has at most kMaxSteps steps.
void require_steps(std::string_view what, double duration, double dt);

/// `count` items of `bytes_each` fit in this machine's physical memory (not counting swap);
/// otherwise says how much is needed, how much there is, and the largest count that fits.
void require_memory(std::string_view option, std::int64_t count, double bytes_each,
                    std::string_view item);

/// The grains a contact law acts on: the lightest pair's m_eff sets the time step, the heaviest
/// grain and the smallest radius the overlaps.
struct GrainScale {
  double m_eff_min;  ///< smallest reduced mass m_i m_j / (m_i + m_j) of a grain pair
  double m_max;      ///< heaviest grain (against a wall, m_eff = m)
  double r_min;      ///< smallest radius
  double r_max;      ///< largest radius
};

/// Contact time of the stiffest mode of the lightest pair: sqrt(m_eff / k) with k the larger of
/// k_n and 3 k_s (the tangential spring acts on m_eff / 3 for disks, I = m R^2 / 2).
[[nodiscard]] double contact_time(const dem::ContactParams& contact, double m_eff);

/// --kn, --ks positive; --gamma-n, --gamma-s >= 0 (0: elastic); --mu in [0, kMaxMu]; every one
/// finite; --dt at most kMaxDtOverContactTime of the contact time and the damping a stable
/// fraction of it (gamma dt / m_eff <= 1); --skin in (0, 2 r_max].
void validate_contact(const dem::ContactParams& contact, double dt, double skin,
                      const GrainScale& grains);

}  // namespace gn::app
