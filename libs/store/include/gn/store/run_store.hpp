// Runs and their parameters.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gn/store/database.hpp"

namespace gn::store {

/// Every parameter of a run by name, values as text (doubles in shortest round-trip form).
using Params = std::map<std::string, std::string>;

/// Canonical one-line form of a parameter set: "a=1;b=2" in name order.
std::string params_key(const Params& params);

struct RunRecord {
  std::int64_t run_id = 0;
  std::string tool;
  std::string uuid;
  std::int64_t seed = 0;
  std::string code_version;
  std::string created_at;
  std::optional<std::string> finished_at;
  std::string status;  ///< "running" or "finished"
  std::string params_key;
  std::string host;
  std::int64_t pid = 0;
  std::string model_identity;  ///< of the gn::dem that made it (schemas/008_provenance.sql)
  std::string build;           ///< commit and dirty mark of the binary that created it
};

/// The code a run or an analysis is made with: its identity (runs: the model, analyses: the
/// analysis; what decides whether a stored one may be continued or reused) and the build
/// (recorded only). What the tools pass is gn::provenance's.
struct CodeIdentity {
  std::string identity;
  std::string build;
};

/// The roles a run can have in its sweep: the values that sweep_runs.role takes. The schema's
/// CHECK on that column (schemas/007_roles.sql) lists the same three; tests/store/run_store_test
/// holds the two to each other, so a fourth role is added in both or the tests fail.
inline constexpr std::string_view kRoles[] = {"anneal", "measurement", "reference"};
/// Whether `role` is one of kRoles.
[[nodiscard]] bool is_role(std::string_view role);
/// Throws UsageError "WHAT 'ROLE': must be one of anneal, measurement, reference" unless `role`
/// is one of kRoles (`what` names where it came from, e.g. "--role").
void require_role(std::string_view what, std::string_view role);

/// Reads and writes the runs and run_params tables.
class RunStore {
 public:
  explicit RunStore(Database& db) : db_(db) {}

  /// Inserts a new run with status 'running', owned by this process. Returns its id. Throws
  /// RuntimeError if a run of `tool` with these parameters and this model identity exists by
  /// then (checked under the write lock: two identical commands started together must not both
  /// start it).
  std::int64_t create(const std::string& tool, std::int64_t seed, const std::string& code_version,
                      const Params& params, const CodeIdentity& code);
  /// The most recent run of `tool` with exactly these parameters made by `model_identity`, if
  /// any. 'unknown' (a run made before identities were recorded) matches nothing.
  [[nodiscard]] std::optional<RunRecord> find(const std::string& tool, const Params& params,
                                              const std::string& model_identity);
  /// Every run of `tool` with exactly these parameters, whatever made it, newest first.
  [[nodiscard]] std::vector<RunRecord> find_all(const std::string& tool, const Params& params);
  /// Every run of `tool` with the parameter `name` = `value`, oldest first.
  [[nodiscard]] std::vector<RunRecord> find_by_param(const std::string& tool,
                                                     const std::string& name,
                                                     const std::string& value);
  [[nodiscard]] std::optional<RunRecord> get(std::int64_t run_id);
  [[nodiscard]] Params params(std::int64_t run_id);
  /// Takes over a 'running' run for this process (after a crash) and returns true. Throws
  /// RuntimeError if another live process on this host still owns it. Returns false, changing
  /// nothing, if the run is finished: its owner ended it since the caller chose it. Whatever the
  /// caller read of the run before the claim may be stale (a twin may have written more before it
  /// ended); after a true claim no other process writes the run, so read it again.
  [[nodiscard]] bool claim(std::int64_t run_id);
  void mark_finished(std::int64_t run_id);
  /// Deletes a run with no snapshots and no jamming probes (one whose first write failed), so
  /// that a failed command leaves no empty 'running' run. Returns whether it was deleted.
  bool remove_if_empty(std::int64_t run_id);
  /// Records the transient of a tapsim run: its snapshots with seq <= discard are not part of its
  /// state (sweep_runs.discard, schemas/007_roles.sql); replaces an earlier value.
  void set_transient(std::int64_t run_id, std::int64_t discard);
  /// The transient of a run: its snapshots with seq <= the value are not part of its state. The
  /// recorded one, else the rule of the state_runs view (schemas/views.sql: a tapsim run's first
  /// 500 taps, none of an imported run). Throws UsageError for a run that does not exist.
  [[nodiscard]] std::int64_t transient(std::int64_t run_id);
  /// Records the sweep of a run and its role in it ('anneal' with its stage >= 1, 'measurement'
  /// or 'reference' without one; sweep_runs, schemas/007_roles.sql), replacing an earlier sweep,
  /// role and stage and keeping its transient. Throws UsageError for a role outside kRoles,
  /// an empty sweep, or a stage given (or missing) against the role.
  void set_label(std::int64_t run_id, const std::string& sweep, const std::string& role,
                 std::optional<std::int64_t> stage);
  /// Removes the sweep, role and stage of every run labelled `role` in `sweep` (their transients
  /// stay). Throws UsageError as set_label does for the role and sweep.
  void clear_labels(const std::string& sweep, const std::string& role);

 private:
  Database& db_;
};

/// Current UTC time in ISO 8601, e.g. "2026-12-14T04:09:30Z".
std::string utc_now();
/// A random RFC 4122 version-4 UUID.
std::string make_uuid();
/// This machine's host name.
std::string host_name();

}  // namespace gn::store
