// netan summary: per state, n, mean and 95% confidence interval of the paper's quantities.
//
// The states, their transients and their statistics are the state_summary view of
// schemas/004_states.sql, the one definition the pipeline's SQL, its report and users' queries
// read too; this command only selects an analysis and prints the view's rows.
#include <fmt/format.h>

#include <array>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/core/error.hpp"
#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

struct Quantity {
  const char* column;  ///< stem of state_summary's <stem>_mean and <stem>_ci, and of the CSV's
  const char* label;   ///< in the table
};
constexpr std::array<Quantity, 11> kQuantities = {{{"phi", "phi"},
                                                   {"mean_degree", "<k>"},
                                                   {"mean_path", "<l>"},
                                                   {"diameter", "D"},
                                                   {"n3", "triangles"},
                                                   {"n4", "squares"},
                                                   {"n5", "pentagons"},
                                                   {"n6", "hexagons"},
                                                   {"n7", "heptagons"},
                                                   {"n8plus", "8+ polygons"},
                                                   {"sigma_trace", "Sigma trace"}}};

struct Stat {
  double mean = 0.0;
  std::optional<double> ci;  ///< 1.96 s / sqrt(n); none for n < 2
};

/// One row of state_summary (schemas/004_states.sql has the meaning of each column).
struct StateRow {
  std::string kind;  ///< "tapped" or "compressed"
  double gamma = 0.0;
  std::int64_t state_run = 0, state_seq = 0, discard = 0, n = 0, runs = 0, first_seq = 0,
               last_seq = 0, n_capped = 0;
  std::array<Stat, kQuantities.size()> stats;
};

/// The columns of StateRow in its order, which is also the CSV's.
constexpr const char* kStateColumns =
    "state_kind, gamma, state_run, state_seq, discard, n, runs, first_seq, last_seq, n_capped";

std::vector<StateRow> read_states(store::Database& db, std::int64_t analysis_id) {
  std::string columns = kStateColumns;
  for (const Quantity& q : kQuantities) columns += fmt::format(", {0}_mean, {0}_ci", q.column);
  store::Statement st(db, fmt::format("SELECT {} FROM state_summary WHERE analysis_id = ?"
                                      " ORDER BY state_kind DESC, gamma, state_run, state_seq",
                                      columns));
  st.bind(1, analysis_id);
  std::vector<StateRow> rows;
  while (st.step()) {
    StateRow r;
    r.kind = st.column_text(0);
    r.gamma = st.column_double(1);
    int col = 2;
    for (std::int64_t* v : {&r.state_run, &r.state_seq, &r.discard, &r.n, &r.runs, &r.first_seq,
                            &r.last_seq, &r.n_capped})
      *v = st.column_int(col++);
    for (Stat& s : r.stats) {
      s.mean = st.column_double(col++);
      if (!st.column_is_null(col)) s.ci = st.column_double(col);
      ++col;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

void print_csv(std::int64_t analysis_id, const std::vector<StateRow>& states) {
  std::string header = fmt::format("analysis_id,{}", kStateColumns);
  std::erase(header, ' ');
  for (const Quantity& q : kQuantities) header += fmt::format(",{0}_mean,{0}_ci", q.column);
  fmt::print("{}\n", header);
  for (const StateRow& s : states) {
    std::string line =
        fmt::format("{},{},{},{},{},{},{},{},{},{},{}", analysis_id, s.kind, s.gamma, s.state_run,
                    s.state_seq, s.discard, s.n, s.runs, s.first_seq, s.last_seq, s.n_capped);
    for (const Stat& st : s.stats)
      line += fmt::format(",{},{}", st.mean, st.ci ? fmt::format("{}", *st.ci) : std::string());
    fmt::print("{}\n", line);
  }
}

void print_table(const store::AnalysisRecord& analysis, const std::vector<StateRow>& states) {
  fmt::print(
      "analysis {}: {}\nmean ± 95% CI (1.96 s/sqrt(n) over the state's snapshots; successive "
      "taps are correlated, so the true uncertainty is larger)\n",
      analysis.analysis_id, analysis.params);
  for (const StateRow& s : states) {
    const std::string state =
        s.kind == "tapped"
            ? fmt::format("tapped, run {}, Gamma = {}, taps after the first {}", s.state_run,
                          s.gamma, s.discard)
            : fmt::format("compressed, requested phi no. {} of {} run(s) from run {}", s.state_seq,
                          s.runs, s.state_run);
    fmt::print("\n{}  n = {} (seq {}..{})\n", state, s.n, s.first_seq, s.last_seq);
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      const Stat& st = s.stats[q];
      fmt::print("  {:<12} {:>12.6g} ± {:<10}\n", kQuantities[q].label, st.mean,
                 st.ci ? fmt::format("{:.3g}", *st.ci) : std::string("-"));
    }
  }
  if (states.empty()) fmt::print("\nno analysed snapshots after the transients\n");
}

}  // namespace

int summary_command(int argc, char** argv) {
  std::string db_path = "results.db";
  std::int64_t analysis_id = 0;
  po::options_description opts("netan summary options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&db_path)->default_value(db_path), "results database")(
      "analysis", po::value(&analysis_id), "analysis id (default: the most recent)")(
      "csv", "CSV with a header instead of a table");
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan summary --db FILE [--analysis ID] [--csv]\n"
          "Per state (a tapsim run after its transient, or the packings of one requested phi\n"
          "pooled over the compress seeds): n, mean and 95% confidence interval of phi, <k>,\n"
          "<l>, D, polygon counts (full contact network) and the trace of Sigma: the\n"
          "state_summary view. A run's transient is its first 500 taps unless netan transient\n"
          "set another; the deposit (seq 0) is never counted.\n\n",
          vm))
    return 0;

  store::Database db(db_path, store::OpenMode::ReadOnly);
  store::MetricStore metrics(db);
  std::optional<store::AnalysisRecord> analysis;
  if (vm.count("analysis")) {
    analysis = metrics.get_analysis(analysis_id);
    if (!analysis) usage_error("database '{}' has no analysis {}", db_path, analysis_id);
  } else {
    const auto all = metrics.analyses();
    if (all.empty()) usage_error("database '{}' has no analyses: run netan analyze", db_path);
    analysis = all.back();
  }
  const auto states = read_states(db, analysis->analysis_id);
  if (vm.count("csv"))
    print_csv(analysis->analysis_id, states);
  else
    print_table(*analysis, states);
  return 0;
}

}  // namespace gn::netan
