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
#include "gn/store/state_statistics.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

/// The runs of `o.runs` (empty and `all_if_none`: every tapsim run), each checked to exist and,
/// when it gets a transient (o.discard), to be a tapsim run; then `before` once and `record` of
/// each (with its position in the list), in one transaction. The database must exist.
template <class Before, class Record>
void record_runs(const RunRecordOptions& o, bool all_if_none, Before before, Record record) {
  const std::string& db_path = o.db;
  std::vector<std::int64_t> ids = o.runs;
  const bool transient = o.discard.has_value();
  store::Database db(db_path, store::OpenMode::Update);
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
    if (!run) usage_error("--run {}: database '{}' has no run {}", id, db_path, id);
    if (transient && run->tool != "tapsim")
      usage_error("run {} is a {} run: only tapsim runs have a transient", id, run->tool);
    record(runs, id, static_cast<std::int64_t>(i));
  }
  store::refresh_state_statistics(db);  // a transient changes what a state holds
  tx.commit();
}

}  // namespace

int label_command(int argc, char** argv) {
  LabelOptions o;
  const po::options_description opts = o.options();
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
  o.validate();
  record_runs(
      o.record, false,
      [&](store::RunStore& runs) {
        if (o.replace) runs.clear_labels(o.sweep, o.role);
      },
      [&](store::RunStore& runs, std::int64_t id, std::int64_t i) {
        runs.set_label(id, o.sweep, o.role,
                       o.stage ? std::optional<std::int64_t>(*o.stage + i) : std::nullopt);
        if (o.record.discard) runs.set_transient(id, *o.record.discard);
      });
  return 0;
}

int transient_command(int argc, char** argv) {
  TransientOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan transient --db FILE --discard K [--run ID...]\n"
                     "Records that the first K taps of each tapsim run are its transient: its\n"
                     "state (netan summary, the state_summary view) is the snapshots with\n"
                     "seq > K. A run without a record has the paper's 500. (netan label\n"
                     "--discard records it with the run's sweep and role.)\n\n",
                     vm))
    return 0;
  o.validate();
  record_runs(
      o.record, true, [](store::RunStore&) {},
      [&](store::RunStore& runs, std::int64_t id, std::int64_t) {
        runs.set_transient(id, *o.record.discard);
      });
  return 0;
}

}  // namespace gn::netan
