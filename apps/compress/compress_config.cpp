// Validation and run_params round trip of compress's configuration.
#include "compress_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>

#include "gn/app/run_params.hpp"
#include "gn/app/validate.hpp"
#include "gn/core/error.hpp"

namespace gn::compress {
namespace {

std::vector<double> parse_phi_list(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      usage_error(
          "--phi: '{}' is not a number (expected a comma-separated list such as "
          "0.82,0.85)",
          item);
    out.push_back(value);
    start = comma + 1;
  }
  return out;
}

}  // namespace

std::vector<double> Config::targets() const {
  auto t = parse_phi_list(phi);
  std::sort(t.begin(), t.end());
  return t;
}

void Config::validate() {
  if (db.empty()) usage_error("--db must name a file");
  app::require_within("--n", n, 2, std::numeric_limits<std::int32_t>::max(),
                      "grains are indexed by 32-bit integers");
  app::require_memory("--n", n, kBytesPerGrain, "grain");
  app::require_within("--seed", seed, 0,
                      static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                      "runs.seed is a 64-bit signed integer");
  app::require_within("--ratio", ratio, 1.0, kMaxRatio);
  if (mode != "relaxed" && mode != "continuous")
    usage_error("--mode must be 'relaxed' or 'continuous', got {}", gn::quoted(mode));
  if (!(phi_start > 0.0 && phi_start <= 0.5))
    usage_error("--phi-start must be in (0, 0.5] (a dilute random start), got {}", phi_start);
  if (!(phi_max > phi_start && phi_max < 1.0))
    usage_error("--phi-max must be in (phi-start, 1), got {}", phi_max);
  const auto t = targets();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!(t[k] > phi_start && t[k] <= phi_max))
      usage_error("--phi {} is outside (phi-start, phi-max] = ({}, {}]", t[k], phi_start, phi_max);
    if (k > 0 && t[k] == t[k - 1]) usage_error("--phi lists {} twice", t[k]);
  }
  phi = fmt::format("{}", fmt::join(t, ","));

  // Small grains have diameter 1 (m = 1), large ones `ratio` (m = ratio^2).
  const auto mass = [](double r) { return dem::kUnitDensity * std::numbers::pi * r * r; };
  const app::GrainScale grains{0.5 * mass(0.5), mass(0.5 * ratio), 0.5, 0.5 * ratio};
  app::validate_contact(world.contact, world.dt, world.skin, grains);
  const auto& q = compression;
  if (!(std::isfinite(q.rate) && q.rate > 0.0 && q.rate * world.dt < 1e-3))
    usage_error("--rate must be positive and well below 1/dt (< 1e-3/dt), got {}", q.rate);
  app::require_steps(fmt::format("compressing to --phi-max {} at --rate {}", phi_max, q.rate),
                     0.5 * std::log(phi_max / phi_start) / q.rate, world.dt);
  app::require_positive("--drag", q.relax.drag);
  if (!(q.relax.drag * world.dt <= 1.0))
    usage_error(
        "--drag {}: with --dt {} it removes more than the whole velocity per step "
        "(drag dt = {:.3g} > 1)",
        q.relax.drag, world.dt, q.relax.drag * world.dt);
  app::require_within("--check-every", q.relax.check_every, 1,
                      static_cast<std::uint64_t>(app::kMaxSteps));
  app::require_within("--stable-steps", q.relax.stable_steps, 0,
                      static_cast<std::uint64_t>(app::kMaxSteps));
  app::require_positive("--v-tol", q.relax.v_tol, app::kMaxRestSpeed);
  app::require_positive("--max-relax", q.relax.max_relax);
  app::require_steps(fmt::format("--max-relax {}", q.relax.max_relax), q.relax.max_relax, world.dt);
  app::require_positive("--p-tol", q.p_tol, 0.1);  // P = p_tol kn: overlaps ~ p_tol d
  if (!(q.probe_from > 0.0 && q.probe_from < 1.0))
    usage_error("--probe-from must be in (0, 1), got {}", q.probe_from);
  app::require_positive("--probe-step", q.probe_step, 1.0);
  // Every grid point is a full relaxation; the schedule is held in memory.
  if (!((phi_max - q.probe_from) / q.probe_step <= kMaxProbes))
    usage_error(
        "--probe-step {}: the grid from --probe-from {} to --phi-max {} has more than "
        "{} points (each one a relaxation)",
        q.probe_step, q.probe_from, phi_max, kMaxProbes);
  // Below 1e-8 the bracket is narrower than phi's own rounding over a few thousand grains.
  app::require_within("--phi-j-tol", q.phi_j_tol, 1e-8, 0.1);
  if (resume) app::require_within("--resume", *resume, 1, std::numeric_limits<std::int64_t>::max());
  app::require_within("--progress-every", progress_every, 0.0, app::kMaxProgressEvery);

  // The minimum image needs a box wider than twice the longest pair reach at the densest phi.
  const double area = 0.125 * std::numbers::pi * static_cast<double>(n) * (1.0 + ratio * ratio);
  const double side = std::sqrt(area / phi_max);
  const double reach = ratio + world.skin;
  if (!(side > 2.0 * reach))
    usage_error(
        "--n {} is too few grains: at phi-max {} the box side {:.3g} is not wider than "
        "twice the contact reach {:.3g}",
        n, phi_max, side, reach);
}

store::Params to_params(Config c) {
  return app::collect_params(c, [](Config& cfg, auto&& v) { visit_run_params(cfg, v); });
}

void from_params(Config& c, const store::Params& params) {
  app::restore_params(c, params, [](Config& cfg, auto&& v) { visit_run_params(cfg, v); });
}

}  // namespace gn::compress
