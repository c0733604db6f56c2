// Runs and their parameters.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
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
};

/// Reads and writes the runs and run_params tables.
class RunStore {
 public:
  explicit RunStore(Database& db) : db_(db) {}

  /// Inserts a new run with status 'running', owned by this process. Returns its id.
  std::int64_t create(const std::string& tool, std::int64_t seed, const std::string& code_version,
                      const Params& params);
  /// The most recent run of `tool` with exactly these parameters, if any.
  [[nodiscard]] std::optional<RunRecord> find(const std::string& tool, const Params& params);
  [[nodiscard]] std::optional<RunRecord> get(std::int64_t run_id);
  [[nodiscard]] Params params(std::int64_t run_id);
  /// Takes over a 'running' run for this process (after a crash). Throws RuntimeError if
  /// another live process on this host still owns it.
  void claim(std::int64_t run_id);
  void mark_finished(std::int64_t run_id);
  /// Records the transient of a tapsim run: its snapshots with seq <= discard are not part of its
  /// state (the `transients` table, schemas/004_states.sql); replaces an earlier value.
  void set_transient(std::int64_t run_id, std::int64_t discard);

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
