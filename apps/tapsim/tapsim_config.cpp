// Validation and run_params round trip of tapsim's configuration.
#include "tapsim_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "gn/app/run_params.hpp"
#include "gn/app/validate.hpp"
#include "gn/core/error.hpp"

namespace gn::tapsim {

using app::require_memory;
using app::require_non_negative;
using app::require_positive;
using app::require_steps;
using app::require_within;

void Config::validate() const {
  if (db.empty()) usage_error("--db must name a file");
  require_within("--n", n, 1, std::numeric_limits<std::int32_t>::max(),
                 "grains are indexed by 32-bit integers");
  require_memory("--n", n, kBytesPerGrain, "grain");
  require_within("--taps", taps, 0, std::numeric_limits<std::int64_t>::max());
  require_within("--seed", seed, 0,
                 static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()),
                 "runs.seed is a 64-bit signed integer");
  require_within("--radius", radius, 1e-3, 1e3);  // lengths are in grain diameters
  if (!(polydispersity >= 0.0 && polydispersity < 0.5))
    usage_error("--polydispersity must be in [0, 0.5), got {}", polydispersity);
  const double largest = 2.0 * radius * (1.0 + polydispersity);  // diameter
  require_within("--width", world.width, 0.0, app::kMaxLength);
  if (!(world.width > largest))
    usage_error("--width {} is not wider than {} (diameter {})", world.width,
                polydispersity > 0.0 ? "the largest grain" : "a grain", largest);

  const double r_min = radius * (1.0 - polydispersity), r_max = radius * (1.0 + polydispersity);
  const auto mass = [](double r) { return dem::kUnitDensity * std::numbers::pi * r * r; };
  const app::GrainScale grains{0.5 * mass(r_min), mass(r_max), r_min, r_max};
  app::validate_contact(world.contact, world.dt, world.skin, grains);
  require_positive("--gravity", world.gravity);
  // A grain's own weight compresses its contact by m g / k_n: a soft-disk model needs it small.
  if (!(grains.m_max * world.gravity / world.contact.kn <= 0.01 * r_min))
    usage_error(
        "--gravity {}: a grain's weight compresses a contact by m g / kn = {:.3g}, more "
        "than 1% of the smallest radius {}",
        world.gravity, grains.m_max * world.gravity / world.contact.kn, r_min);

  require_non_negative("--gamma", tap.gamma);
  require_positive("--nu", tap.nu);
  const double duration = 0.5 / tap.nu;
  require_steps(fmt::format("a tap (--nu {}: 1/(2 nu) = {:.3g})", tap.nu, duration), duration,
                world.dt);
  if (!(duration >= 20.0 * world.dt))
    usage_error("--nu {}: the half-sine lasts {:.3g}, fewer than 20 steps of --dt {}", tap.nu,
                duration, world.dt);
  // The box's peak speed A 2 pi nu = Gamma g / (2 pi nu) drives the grains into the floor; the
  // overlap of that impact, v sqrt(m / k_n), must stay below a radius or grains pass through.
  const double v_peak = tap.gamma * world.gravity / (2.0 * std::numbers::pi * tap.nu);
  const double impact = v_peak * std::sqrt(grains.m_max / world.contact.kn);
  if (!(impact < r_min))
    usage_error(
        "--gamma {}: the box's peak speed {:.3g} gives impact overlaps v sqrt(m/kn) = "
        "{:.3g}, not below the smallest radius {} (raise --nu or --kn, or lower --gamma)",
        tap.gamma, v_peak, impact, r_min);

  require_within("--check-every", equilibrium.check_every, 1,
                 static_cast<std::uint64_t>(app::kMaxSteps));
  require_within("--stable-steps", equilibrium.stable_steps, 0,
                 static_cast<std::uint64_t>(app::kMaxSteps));
  require_positive("--v-tol", equilibrium.v_tol, app::kMaxRestSpeed);
  require_positive("--max-relax", equilibrium.max_relax);
  require_steps(fmt::format("--max-relax {}", equilibrium.max_relax), equilibrium.max_relax,
                world.dt);
  if (!(deposit_fraction > 0.0 && deposit_fraction < 0.6))
    usage_error("--deposit-fraction must be in (0, 0.6), got {}", deposit_fraction);
  if (init_run < 0) usage_error("--init-run must be a run id (> 0) or 0, got {}", init_run);
  if (resume) require_within("--resume", *resume, 1, std::numeric_limits<std::int64_t>::max());
  require_within("--progress-every", progress_every, 0.0, app::kMaxProgressEvery);
}

namespace {

// Parameters added after the first runs were stored: kept in run_params only when set, so
// that runs with their defaults keep the parameters (and so resume) of the older versions.
constexpr const char* kOptionalParams[] = {"polydispersity", "init-run"};

store::Params all_params(Config c) {
  return app::collect_params(c, [](Config& cfg, auto&& v) { visit_run_params(cfg, v); });
}

}  // namespace

store::Params to_params(Config c) {
  store::Params out = all_params(c);
  const store::Params defaults = all_params(Config{});
  for (const char* name : kOptionalParams)
    if (out.at(name) == defaults.at(name)) out.erase(name);
  return out;
}

void from_params(Config& c, const store::Params& params) {
  store::Params complete = params;  // an optional parameter not stored had its default
  const store::Params defaults = all_params(Config{});
  for (const char* name : kOptionalParams) complete.emplace(name, defaults.at(name));
  app::restore_params(c, complete, [](Config& cfg, auto&& v) { visit_run_params(cfg, v); });
}

}  // namespace gn::tapsim
