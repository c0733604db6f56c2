// Merging shard databases (one per cluster task) into one results database, keyed by run uuid.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "gn/store/database.hpp"

namespace gn::store {

/// The run parameter whose value is the id of another run of the same database (tapsim
/// --init-run): the merge rewrites it, and the run's params_key, to the target's id.
inline constexpr std::string_view kInitRunParam = "init-run";

/// Every table of the schema, in the order the merge fills them (parents first; last the state
/// statistics, recomputed from the merged rows). A table of the schema that is not here cannot
/// be merged (tested).
const std::vector<std::string_view>& merged_tables();

/// What a merge added to the target.
struct MergeCounts {
  std::int64_t runs = 0;       ///< runs whose uuid was new
  std::int64_t snapshots = 0;  ///< snapshots whose (run uuid, seq) was new
  std::int64_t analyses = 0;   ///< analyses whose parameters were new
  std::int64_t metrics = 0;    ///< analysed (snapshot, analysis) pairs that were new
  std::int64_t finished = 0;   ///< runs the target had as running, finished in a shard
};

/// Checks, reading only, that `path` is a shard the merge accepts: an SQLite database of ours,
/// of this build's schema version, that passes PRAGMA quick_check. UsageError naming the file
/// otherwise.
void check_shard(const std::string& path);

/// Merges `shards` into `target` in one transaction (a failure or a kill leaves the target as
/// it was). Runs are identified by uuid, snapshots by (run uuid, seq), analyses by their
/// parameters and analysis identity, metric rows by (snapshot, analysis); every column is
/// carried, the identities of the code included. Runs of the same parameters made by different
/// models have different uuids and stay apart, as in one database; what the target has already is
/// kept and not copied again, so merging a shard twice or overlapping shards adds nothing. Ids are
/// the target's: run, snapshot and analysis ids are remapped, init-run parameters with them. A run
/// the target has as running and a shard has as finished becomes finished. A shard whose run
/// has the uuid of a target run with other parameters or another model identity (a row edited
/// by hand: a run is only ever continued by its model), or whose snapshot differs from the
/// target's of the same (uuid, seq), is refused (UsageError). Call check_shard on every shard
/// before opening the target, so that a bad shard is refused before the target is touched.
/// `on_shard(k, n, path)` is called before shard k (1-based) of n.
MergeCounts merge_shards(
    Database& target, const std::vector<std::string>& shards,
    const std::function<void(std::size_t, std::size_t, const std::string&)>& on_shard = {});

}  // namespace gn::store
