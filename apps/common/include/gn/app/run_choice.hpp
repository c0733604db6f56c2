// Which stored run a simulation tool works on: the one named by --resume, the unfinished one
// with the same parameters, or a new one.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <string>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::app {

/// With --resume ID: that run of `tool`, whose stored parameters replace the run parameters of
/// `config` (then validated again). Otherwise: the run of `tool` with the parameters of
/// `config`, or 0 if there is none (a new run). Returns nullopt, having said so on stdout, when
/// the run is already finished: the tool has nothing to do. `Config` has validate(), db and
/// resume, and its namespace the to_params and from_params of the tool.
template <typename Config>
std::optional<std::int64_t> choose_run(store::RunStore& runs, const std::string& tool,
                                       Config& config) {
  if (config.resume) {
    const auto found = runs.get(*config.resume);
    if (!found || found->tool != tool)
      usage_error("database '{}' has no {} run {}", config.db, tool, *config.resume);
    if (found->status == "finished") {
      fmt::print("run {} is already finished; nothing to do\n", found->run_id);
      return std::nullopt;
    }
    from_params(config, runs.params(found->run_id));
    config.validate();
    return found->run_id;
  }
  const auto found = runs.find(tool, to_params(config));
  if (found && found->status == "finished") {
    fmt::print("run {} with these parameters is already finished in '{}'; nothing to do\n",
               found->run_id, config.db);
    return std::nullopt;
  }
  return found ? found->run_id : 0;
}

}  // namespace gn::app
