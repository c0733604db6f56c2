// netan transient: records the transient of tapsim runs (the `transients` table of
// schemas/004_states.sql), which every state summary then skips.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/core/error.hpp"
#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

/// netan transient's options.
struct TransientOptions {
  std::string db_path = "results.db";
  std::int64_t discard = -1;       ///< taps of the transient (required)
  std::vector<std::int64_t> runs;  ///< tapsim runs; empty: every tapsim run of the database

  void validate() const {
    if (discard < 0) usage_error("--discard {}: must be >= 0", discard);
  }
};

}  // namespace

int transient_command(int argc, char** argv) {
  TransientOptions o;
  po::options_description opts("netan transient options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&o.db_path)->default_value(o.db_path), "results database")(
      "discard", po::value(&o.discard)->required(),
      "the first K taps of each run are its transient (the paper: 500)")(
      "run", po::value(&o.runs)->multitoken(), "tapsim run ids (default: every tapsim run)");
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan transient --db FILE --discard K [--run ID...]\n"
                     "Records that the first K taps of each tapsim run are its transient: its\n"
                     "state (netan summary, the state_summary view) is the snapshots with\n"
                     "seq > K. A run without a record has the paper's 500.\n\n",
                     vm))
    return 0;
  o.validate();

  store::Database db(o.db_path, store::OpenMode::ReadWrite);
  store::RunStore runs(db);
  store::Transaction tx(db);
  if (o.runs.empty()) {
    store::Statement all(db, "SELECT run_id FROM runs WHERE tool = 'tapsim' ORDER BY run_id");
    while (all.step()) o.runs.push_back(all.column_int(0));
  }
  for (std::int64_t id : o.runs) {
    const auto run = runs.get(id);
    if (!run) usage_error("database '{}' has no run {}", o.db_path, id);
    if (run->tool != "tapsim")
      usage_error("run {} is a {} run: only tapsim runs have a transient", id, run->tool);
    runs.set_transient(id, o.discard);
  }
  tx.commit();
  return 0;
}

}  // namespace gn::netan
