// netan merge: merges shard databases (one per cluster task) into one results database.
//
// Metric tables merge with their analyses (by parameters) rather than being recomputed: an
// analysis is identified by its parameter key and its rows are a function of the snapshot and
// those parameters, so a shard's rows are the rows the target would compute; merging them keeps
// analyses made on the nodes and costs nothing when there are none (the pipeline's Slurm rules
// analyse the merged database once, after the merge, with `netan analyze`, which skips what is
// analysed already).
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/core/error.hpp"
#include "gn/store/database.hpp"
#include "gn/store/shard_merge.hpp"

namespace po = boost::program_options;

namespace gn::netan {

int merge_command(int argc, char** argv) {
  MergeOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan merge --into TARGET.db [--journal wal|rollback] SHARD.db...\n"
          "Merges shard databases into TARGET in one transaction. Runs are identified by uuid,\n"
          "snapshots by (run, seq), analyses by their parameters; ids are remapped to the\n"
          "target's; what the target has already is not copied again (merging twice adds\n"
          "nothing). A shard that is not ours, of another schema version or corrupt is refused\n"
          "(exit 2) before the target is opened. No shard: creates (or migrates) an empty\n"
          "TARGET.\n\n",
          vm, "shard"))
    return 0;
  o.validate();
  const std::string& into = o.into;
  const std::vector<std::string>& shards = o.shards;

  // Every shard is checked before the target is opened: a refusal leaves it byte-for-byte as is.
  namespace fs = std::filesystem;
  for (const auto& shard : shards) {
    if (!fs::exists(shard)) usage_error("shard '{}' does not exist", shard);
    if (fs::exists(into) && fs::equivalent(shard, into))
      usage_error("shard '{}' is the target itself", shard);
    store::check_shard(shard);
  }
  store::Database target(into, store::OpenMode::ReadWrite,
                         o.journal == "wal" ? store::Journal::Wal : store::Journal::Rollback);
  const auto counts = store::merge_shards(
      target, shards, [&](std::size_t k, std::size_t n, const std::string& path) {
        if (!o.quiet) fmt::print(stderr, "merge: shard {}/{} {}\n", k, n, path);
      });
  if (!o.quiet)
    fmt::print(stderr,
               "merge: {} shard(s) into '{}': {} new run(s), {} new snapshot(s), {} run(s) "
               "finished, {} new analysis(es), {} new analysed snapshot(s)\n",
               shards.size(), into, counts.runs, counts.snapshots, counts.finished, counts.analyses,
               counts.metrics);
  return 0;
}

}  // namespace gn::netan
