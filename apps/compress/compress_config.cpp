// Validation and run_params round trip of compress's configuration.
#include "compress_config.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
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
      usage_error("--phi: '{}' is not a number (expected a comma-separated list such as "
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
  if (n < 2) usage_error("--n must be at least 2, got {}", n);
  if (!(ratio >= 1.0) || !std::isfinite(ratio))
    usage_error("--ratio must be >= 1 (large/small diameter), got {}", ratio);
  if (mode != "relaxed" && mode != "continuous")
    usage_error("--mode must be 'relaxed' or 'continuous', got '{}'", mode);
  if (!(phi_start > 0.0 && phi_start <= 0.5))
    usage_error("--phi-start must be in (0, 0.5] (a dilute random start), got {}", phi_start);
  if (!(phi_max > phi_start && phi_max < 1.0))
    usage_error("--phi-max must be in (phi-start, 1), got {}", phi_max);
  const auto t = targets();
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!(t[k] > phi_start && t[k] <= phi_max))
      usage_error("--phi {} is outside (phi-start, phi-max] = ({}, {}]", t[k], phi_start,
                  phi_max);
    if (k > 0 && t[k] == t[k - 1]) usage_error("--phi lists {} twice", t[k]);
  }
  phi = fmt::format("{}", fmt::join(t, ","));

  app::validate_contact(world.contact, world.dt, world.skin);
  const auto& q = compression;
  if (!(q.rate > 0.0 && q.rate * world.dt < 1e-3))
    usage_error("--rate must be positive and well below 1/dt (< 1e-3/dt), got {}", q.rate);
  if (!(q.relax.drag > 0.0)) usage_error("--drag must be positive, got {}", q.relax.drag);
  if (q.relax.check_every == 0) usage_error("--check-every must be positive");
  if (!(q.relax.v_tol > 0.0)) usage_error("--v-tol must be positive, got {}", q.relax.v_tol);
  if (!(q.relax.max_relax > 0.0))
    usage_error("--max-relax must be positive, got {}", q.relax.max_relax);
  if (!(q.p_tol > 0.0)) usage_error("--p-tol must be positive, got {}", q.p_tol);
  if (!(q.probe_from > 0.0 && q.probe_from < 1.0))
    usage_error("--probe-from must be in (0, 1), got {}", q.probe_from);
  if (!(q.probe_step > 0.0)) usage_error("--probe-step must be positive, got {}", q.probe_step);
  if (!(q.phi_j_tol > 0.0)) usage_error("--phi-j-tol must be positive, got {}", q.phi_j_tol);
  if (progress_every < 0.0) usage_error("--progress-every must be >= 0, got {}", progress_every);

  // The minimum image needs a box wider than twice the longest pair reach at the densest phi.
  const double area = 0.125 * std::numbers::pi * static_cast<double>(n) * (1.0 + ratio * ratio);
  const double side = std::sqrt(area / phi_max);
  const double reach = ratio + world.skin;
  if (!(side > 2.0 * reach))
    usage_error("--n {} is too few grains: at phi-max {} the box side {:.3g} is not wider than "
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
