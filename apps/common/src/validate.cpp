// Checks of numbers shared by the tools' validate().
#include "gn/app/validate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "gn/core/error.hpp"

namespace gn::app {

void require_positive(std::string_view option, double v, double hi) {
  if (!(std::isfinite(v) && v > 0.0)) usage_error("{} {}: must be a finite number > 0", option, v);
  if (!(v <= hi)) usage_error("{} {}: must be at most {}", option, v, hi);
}

void require_non_negative(std::string_view option, double v) {
  if (!(std::isfinite(v) && v >= 0.0))
    usage_error("{} {}: must be a finite number >= 0", option, v);
}

void require_within(std::string_view option, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    usage_error("{} {}: must be a finite number in [{}, {}]", option, v, lo, hi);
}

void require_within(std::string_view option, std::int64_t v, std::int64_t lo, std::int64_t hi,
                    std::string_view why) {
  if (v < lo || v > hi)
    usage_error("{} {}: must be in [{}, {}]{}{}", option, v, lo, hi, why.empty() ? "" : ": ", why);
}

void require_within(std::string_view option, std::uint64_t v, std::uint64_t lo, std::uint64_t hi,
                    std::string_view why) {
  if (v < lo || v > hi)
    usage_error("{} {}: must be in [{}, {}]{}{}", option, v, lo, hi, why.empty() ? "" : ": ", why);
}

void require_steps(std::string_view what, double duration, double dt) {
  const double steps = duration / dt;
  if (!(steps <= kMaxSteps))
    usage_error(
        "{} is {:.3g} time steps of {}: more than 2^53, the most a step count holds "
        "exactly",
        what, steps, dt);
}

void require_memory(std::string_view option, std::int64_t count, double bytes_each,
                    std::string_view item) {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return;  // unknown: let the allocation decide
  const double have = static_cast<double>(pages) * static_cast<double>(page);
  const double need = static_cast<double>(count) * bytes_each;
  if (need > have)
    usage_error(
        "{} {}: needs about {:.3g} GB ({:.0f} bytes per {}), more than this machine's "
        "{:.3g} GB of memory (at most about {:.0f})",
        option, count, need / 1e9, bytes_each, item, have / 1e9, have / bytes_each);
}

double contact_time(const dem::ContactParams& k, double m_eff) {
  return std::sqrt(m_eff / std::max(k.kn, 3.0 * k.ks));
}

void validate_contact(const dem::ContactParams& k, double dt, double skin, const GrainScale& g) {
  require_positive("--kn", k.kn);
  require_positive("--ks", k.ks);
  require_non_negative("--gamma-n", k.gamma_n);
  require_non_negative("--gamma-s", k.gamma_s);
  require_within("--mu", k.mu, 0.0, kMaxMu);
  require_positive("--dt", dt);
  const double tc = contact_time(k, g.m_eff_min);
  if (!(dt <= kMaxDtOverContactTime * tc))
    usage_error(
        "--dt {} with --kn {} --ks {}: dt must be at most {} of the contact time "
        "sqrt(m_eff / max(kn, 3 ks)) = {:.4g} (lightest pair m_eff {:.4g}), i.e. <= {:.4g}",
        dt, k.kn, k.ks, kMaxDtOverContactTime, tc, g.m_eff_min, kMaxDtOverContactTime * tc);
  // Explicit damping is stable while the velocity it removes in one step is a fraction of it.
  if (!(k.gamma_n * dt <= g.m_eff_min))
    usage_error(
        "--gamma-n {}: with --dt {} the damping removes more than the whole relative "
        "velocity per step (gamma_n dt / m_eff = {:.3g} > 1)",
        k.gamma_n, dt, k.gamma_n * dt / g.m_eff_min);
  if (!(3.0 * k.gamma_s * dt <= g.m_eff_min))
    usage_error(
        "--gamma-s {}: with --dt {} the damping removes more than the whole relative "
        "velocity per step (3 gamma_s dt / m_eff = {:.3g} > 1)",
        k.gamma_s, dt, 3.0 * k.gamma_s * dt / g.m_eff_min);
  require_within("--skin", skin, 0.0, 2.0 * g.r_max);
  if (!(skin > 0.0)) usage_error("--skin {}: must be > 0", skin);
}

}  // namespace gn::app
