// Which stored run a simulation tool works on: the one named by --resume, the unfinished one
// with the same parameters and model identity, or a new one. A run is never continued, nor
// its result reused, by a binary of another model (docs/ARCHITECTURE.md, "Provenance").
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/provenance/identity.hpp"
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

/// What this binary's runs record: its model identity and build.
inline store::CodeIdentity this_model() {
  return {std::string(provenance::model_identity()), std::string(provenance::build_identity())};
}

/// Refuses (UsageError) a run whose model identity this binary cannot read (a row edited by
/// hand): it could be neither matched nor told apart.
inline void require_readable_model(const store::RunRecord& run, const std::string& db) {
  if (!provenance::readable_model_identity(run.model_identity))
    usage_error(
        "run {} in '{}' has the model identity {}, which is not one this binary reads "
        "('{}' and {} hex digits, '{}' or '{}'); restore it or use another --db",
        run.run_id, db, gn::quoted(run.model_identity), provenance::kModelPrefix,
        provenance::kDigits, provenance::kUnknown, provenance::kExternal);
}

/// The run a tool works on: `run_id` 0 is a new run; `finished` means there is nothing to do.
struct RunChoice {
  std::int64_t run_id = 0;
  bool finished = false;
};

/// With --resume ID: that run of `tool`, whose stored parameters replace the run parameters of
/// `config` (then validated again). Otherwise: the run of `tool` with the parameters of
/// `config` made by this binary's model, or 0 if there is none (a new run). A run already
/// finished is reported on stderr (unless config.quiet) and returned with `finished`: the tool
/// prints its id and is done.
///
/// Runs of another model identity (or 'unknown': made before identities were recorded) are
/// never taken: --resume of one is refused (UsageError), and so is a command whose parameters
/// match an unfinished one (it would be left half done, or continued with other physics: the
/// user decides). A finished one stays as it is, for comparison, and a new run is made beside
/// it (one line on stderr says so). Nothing is written before any of these refusals.
/// `Config` has validate(), db, quiet and resume, and its namespace the to_params and
/// from_params of the tool.
template <typename Config>
RunChoice choose_run(store::RunStore& runs, const std::string& tool, Config& config) {
  const std::string_view model = provenance::model_identity();
  if (config.resume) {
    const auto found = runs.get(*config.resume);
    if (!found || found->tool != tool)
      usage_error("--resume {}: database '{}' has no {} run {}", *config.resume, config.db, tool,
                  *config.resume);
    require_readable_model(*found, config.db);
    if (found->model_identity != model)
      usage_error(
          "--resume {}: run {} was made by model {}, this {} is model {}: resume it with a build "
          "of model {}, or start a new run (without --resume)",
          *config.resume, found->run_id, found->model_identity, tool, model, found->model_identity);
    if (found->status == "finished") {
      if (!config.quiet)
        fmt::print(stderr, "run {} is already finished; nothing to do\n", found->run_id);
      return {found->run_id, true};
    }
    from_params(config, runs.params(found->run_id));
    config.validate();
    return {found->run_id, false};
  }
  const std::vector<store::RunRecord> same_params = runs.find_all(tool, to_params(config));
  for (const store::RunRecord& r : same_params) require_readable_model(r, config.db);
  for (const store::RunRecord& r : same_params) {
    if (r.model_identity != model) continue;
    if (r.status == "finished") {
      if (!config.quiet)
        fmt::print(stderr,
                   "run {} with these parameters is already finished in '{}'; nothing to do\n",
                   r.run_id, config.db);
      return {r.run_id, true};
    }
    return {r.run_id, false};
  }
  for (const store::RunRecord& r : same_params) {
    if (r.status != "finished")
      usage_error(
          "run {} with these parameters in '{}' is unfinished and was made by model {}, this {} "
          "is model {}: finish it with a build of model {}, or start afresh with another --db",
          r.run_id, config.db, r.model_identity, tool, model, r.model_identity);
  }
  if (!same_params.empty())  // a warning: printed even with -q
    fmt::print(stderr,
               "{}: warning: run {} with these parameters in '{}' was made by model {}, this {} "
               "is model {}: making a new run beside it\n",
               tool, same_params.front().run_id, config.db, same_params.front().model_identity,
               tool, model);
  return {0, false};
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
