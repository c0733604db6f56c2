// Which stored run a simulation tool works on: the one named by --resume, the unfinished one
// with the same parameters, or a new one.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::app {

/// The database of a simulation tool, opened by the one rule: created only when the command
/// may start a new run; `existing_for` (e.g. "--resume 2") names why an existing one is needed,
/// and the refusal when there is none (nothing is created).
inline store::Database open_run_database(const std::string& path,
                                         const std::optional<std::string>& existing_for) {
  if (existing_for && !std::filesystem::exists(path))
    usage_error("{}: database '{}' does not exist", *existing_for, path);
  return store::Database(path, existing_for ? store::OpenMode::Update : store::OpenMode::ReadWrite);
}

/// The run a tool works on: `run_id` 0 is a new run; `finished` means there is nothing to do.
struct RunChoice {
  std::int64_t run_id = 0;
  bool finished = false;
};

/// With --resume ID: that run of `tool`, whose stored parameters replace the run parameters of
/// `config` (then validated again). Otherwise: the run of `tool` with the parameters of
/// `config`, or 0 if there is none (a new run). A run already finished is reported on stderr
/// (unless config.quiet) and returned with `finished`: the tool prints its id and is done.
/// `Config` has validate(), db, quiet and resume, and its namespace the to_params and
/// from_params of the tool.
template <typename Config>
RunChoice choose_run(store::RunStore& runs, const std::string& tool, Config& config) {
  if (config.resume) {
    const auto found = runs.get(*config.resume);
    if (!found || found->tool != tool)
      usage_error("--resume {}: database '{}' has no {} run {}", *config.resume, config.db, tool,
                  *config.resume);
    if (found->status == "finished") {
      if (!config.quiet)
        fmt::print(stderr, "run {} is already finished; nothing to do\n", found->run_id);
      return {found->run_id, true};
    }
    from_params(config, runs.params(found->run_id));
    config.validate();
    return {found->run_id, false};
  }
  const auto found = runs.find(tool, to_params(config));
  if (found && found->status == "finished") {
    if (!config.quiet)
      fmt::print(stderr,
                 "run {} with these parameters is already finished in '{}'; nothing to do\n",
                 found->run_id, config.db);
    return {found->run_id, true};
  }
  return {found ? found->run_id : 0, false};
}

/// Calls body() and returns its result. If it throws and this command `created` the run, the
/// run is deleted when nothing of it got stored (the database permitting), then the error goes
/// on: a command that fails before its first write leaves no empty 'running' run behind.
template <typename Body>
auto remove_empty_run_on_failure(store::RunStore& runs, std::int64_t run_id, bool created,
                                 Body&& body) {
  try {
    return body();
  } catch (...) {
    if (created) {
      try {
        runs.remove_if_empty(run_id);
      } catch (...) {  // e.g. a full disk: the first error is the one to report
      }
    }
    throw;
  }
}

}  // namespace gn::app
