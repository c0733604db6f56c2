// netan label and netan transient: record a run's sweep, its role in it and the transient of a
// tapsim run (the `sweep_runs` table of schemas/007_roles.sql), which the state views read.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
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

/// The runs of `ids` (empty and `all_if_none`: every tapsim run), each checked to exist and, when
/// it gets a transient, to be a tapsim run; then `before` once and `record` of each (with its
/// position in `ids`), in one transaction.
template <class Before, class Record>
void record_runs(const std::string& db_path, std::vector<std::int64_t> ids, bool all_if_none,
                 bool transient, Before before, Record record) {
  store::Database db(db_path, store::OpenMode::ReadWrite);
  store::RunStore runs(db);
  store::Transaction tx(db);
  before(runs);
  if (ids.empty() && all_if_none) {
    store::Statement all(db, "SELECT run_id FROM runs WHERE tool = 'tapsim' ORDER BY run_id");
    while (all.step()) ids.push_back(all.column_int(0));
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::int64_t id = ids[i];
    const auto run = runs.get(id);
    if (!run) usage_error("database '{}' has no run {}", db_path, id);
    if (transient && run->tool != "tapsim")
      usage_error("run {} is a {} run: only tapsim runs have a transient", id, run->tool);
    record(runs, id, static_cast<std::int64_t>(i));
  }
  tx.commit();
}

}  // namespace

int label_command(int argc, char** argv) {
  std::string db_path = "results.db";
  std::string sweep;
  std::string role;
  std::int64_t stage = 0;
  std::int64_t discard = -1;
  std::vector<std::int64_t> ids;
  po::options_description opts("netan label options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&db_path)->default_value(db_path), "results database")(
      "sweep", po::value(&sweep)->required(), "the sweep the runs belong to (e.g. the preset)")(
      "role", po::value(&role)->required(), "anneal, measurement or reference")(
      "stage", po::value(&stage),
      "anneal: the first run's stage (1: the first of the chain); the next runs follow it")(
      "discard", po::value(&discard),
      "tapsim runs only: their first K taps are the transient (unset: kept, else 500)")(
      "replace", "the runs of this sweep and role that are not listed lose their label")(
      "run", po::value(&ids)->multitoken(), "run ids (anneal: in the order of the chain)");
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan label --db FILE --sweep NAME --role ROLE [--stage K]\n"
                     "                   [--discard K] [--replace] --run ID...\n"
                     "Records that the runs belong to sweep NAME with role anneal (a stage of\n"
                     "the annealing chain, --stage its order), measurement (a tapsim run whose\n"
                     "state is measured) or reference (a compress run): the columns sweep, role,\n"
                     "stage of sweep_runs, state_runs and state_summary. Labelling a run again\n"
                     "replaces its label; --discard also records its transient; --replace makes\n"
                     "the listed runs the only ones of that sweep and role (none: clears it).\n\n",
                     vm))
    return 0;
  const bool has_discard = vm.count("discard") > 0;
  if (has_discard && discard < 0) usage_error("--discard {}: must be >= 0", discard);
  const bool replace = vm.count("replace") > 0;
  if (ids.empty() && !replace) usage_error("--run: give the runs to label");
  const bool staged = vm.count("stage") > 0;
  record_runs(
      db_path, ids, false, has_discard,
      [&](store::RunStore& runs) {
        if (replace) runs.clear_labels(sweep, role);
      },
      [&](store::RunStore& runs, std::int64_t id, std::int64_t i) {
        runs.set_label(id, sweep, role,
                       staged ? std::optional<std::int64_t>(stage + i) : std::nullopt);
        if (has_discard) runs.set_transient(id, discard);
      });
  return 0;
}

int transient_command(int argc, char** argv) {
  std::string db_path = "results.db";
  std::int64_t discard = -1;
  std::vector<std::int64_t> ids;  // empty: every tapsim run of the database
  po::options_description opts("netan transient options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&db_path)->default_value(db_path), "results database")(
      "discard", po::value(&discard)->required(),
      "the first K taps of each run are its transient (the paper: 500)")(
      "run", po::value(&ids)->multitoken(), "tapsim run ids (default: every tapsim run)");
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan transient --db FILE --discard K [--run ID...]\n"
                     "Records that the first K taps of each tapsim run are its transient: its\n"
                     "state (netan summary, the state_summary view) is the snapshots with\n"
                     "seq > K. A run without a record has the paper's 500. (netan label\n"
                     "--discard records it with the run's sweep and role.)\n\n",
                     vm))
    return 0;
  if (discard < 0) usage_error("--discard {}: must be >= 0", discard);
  record_runs(
      db_path, ids, true, true, [](store::RunStore&) {},
      [&](store::RunStore& runs, std::int64_t id, std::int64_t) {
        runs.set_transient(id, discard);
      });
  return 0;
}

}  // namespace gn::netan
