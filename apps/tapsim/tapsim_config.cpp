// Validation and run_params round trip of tapsim's configuration.
#include "tapsim_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gn/app/run_params.hpp"
#include "gn/app/validate.hpp"
#include "gn/core/error.hpp"

namespace gn::tapsim {

void Config::validate() const {
  if (db.empty()) usage_error("--db must name a file");
  if (n <= 0) usage_error("--n must be positive, got {}", n);
  if (taps < 0) usage_error("--taps must be >= 0, got {}", taps);
  if (!(tap.gamma >= 0.0) || !std::isfinite(tap.gamma))
    usage_error("--gamma must be >= 0, got {}", tap.gamma);
  if (!(radius > 0.0)) usage_error("--radius must be positive, got {}", radius);
  if (!(polydispersity >= 0.0 && polydispersity < 0.5))
    usage_error("--polydispersity must be in [0, 0.5), got {}", polydispersity);
  const double largest = 2.0 * radius * (1.0 + polydispersity);  // diameter
  if (!(world.width > largest) || !std::isfinite(world.width))
    usage_error("--width {} is not wider than {} (diameter {})", world.width,
                polydispersity > 0.0 ? "the largest grain" : "a grain", largest);
  if (!(tap.nu > 0.0)) usage_error("--nu must be positive, got {}", tap.nu);
  app::validate_contact(world.contact, world.dt, world.skin);
  if (!(world.gravity > 0.0)) usage_error("--gravity must be positive, got {}", world.gravity);
  if (equilibrium.check_every == 0) usage_error("--check-every must be positive");
  if (!(equilibrium.v_tol > 0.0))
    usage_error("--v-tol must be positive, got {}", equilibrium.v_tol);
  if (!(equilibrium.max_relax > 0.0))
    usage_error("--max-relax must be positive, got {}", equilibrium.max_relax);
  if (!(deposit_fraction > 0.0 && deposit_fraction < 0.6))
    usage_error("--deposit-fraction must be in (0, 0.6), got {}", deposit_fraction);
  if (init_run < 0) usage_error("--init-run must be a run id (> 0) or 0, got {}", init_run);
  if (progress_every < 0.0) usage_error("--progress-every must be >= 0, got {}", progress_every);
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
