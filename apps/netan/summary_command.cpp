// netan summary: per state (run and Gamma), over the snapshots after the transient, n, mean and
// 95% confidence interval of the paper's quantities.
//
// The per-snapshot values come from the analysed_states view (schemas/002_network.sql); the
// statistics are computed here with a two-pass variance rather than in SQL (the state_summary
// view gives sums of squares, which lose digits, and SQLite builds need not have sqrt()).
#include <fmt/format.h>

#include <array>
#include <boost/program_options.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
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
  const char* column;  ///< of analysed_states, and the CSV column prefix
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

/// A state: a run and its Gamma (tapsim), or a run and one snapshot seq (compress).
struct StateKey {
  std::int64_t run_id;
  double gamma;
  std::int64_t state_seq;  ///< -1 for tapsim
  auto operator<=>(const StateKey&) const = default;
};

struct State {
  std::string tool;
  std::int64_t first_seq = std::numeric_limits<std::int64_t>::max(), last_seq = 0;
  std::array<std::vector<double>, kQuantities.size()> values;
};

struct Stat {
  std::size_t n = 0;
  double mean = 0.0;
  double ci = std::numeric_limits<double>::quiet_NaN();  ///< 1.96 s / sqrt(n); NaN for n < 2
};

Stat stat_of(const std::vector<double>& x) {
  Stat s;
  s.n = x.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  const double sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  s.ci = 1.96 * sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

/// The transient of a run: snapshots with seq <= this are skipped.
struct Transient {
  std::optional<std::int64_t> discard;  ///< --discard K
  double fraction = 0.5;                ///< --discard-fraction F
  std::int64_t last_skipped(std::int64_t max_seq) const {
    if (discard) return *discard;
    return static_cast<std::int64_t>(std::floor(fraction * static_cast<double>(max_seq)));
  }
};

std::map<StateKey, State> collect_states(store::Database& db, std::int64_t analysis_id,
                                         const Transient& transient) {
  std::string columns;
  for (const Quantity& q : kQuantities) columns += fmt::format(", a.{}", q.column);
  store::Statement st(db, fmt::format("SELECT a.run_id, a.tool, a.gamma, a.seq, x.max_seq{}"
                                      " FROM analysed_states a JOIN (SELECT run_id, max(seq) AS"
                                      " max_seq FROM snapshots GROUP BY run_id) x USING (run_id)"
                                      " WHERE a.analysis_id = ? ORDER BY a.snapshot_id",
                                      columns));
  st.bind(1, analysis_id);
  std::map<StateKey, State> states;
  while (st.step()) {
    const std::string tool = st.column_text(1);
    const std::int64_t seq = st.column_int(3);
    const bool compress = tool == "compress";
    // The deposit (seq 0) of a tapped run is never a steady state, whatever the transient.
    if (!compress && seq <= std::max<std::int64_t>(0, transient.last_skipped(st.column_int(4))))
      continue;
    State& s = states[{st.column_int(0), st.column_double(2), compress ? seq : -1}];
    s.tool = tool;
    s.first_seq = std::min(s.first_seq, seq);
    s.last_seq = std::max(s.last_seq, seq);
    for (std::size_t q = 0; q < kQuantities.size(); ++q)
      s.values[q].push_back(st.column_double(static_cast<int>(q) + 5));
  }
  return states;
}

std::string csv_number(double v) { return std::isnan(v) ? std::string() : fmt::format("{}", v); }

void print_csv(std::int64_t analysis_id, const std::map<StateKey, State>& states) {
  std::string header = "analysis_id,run_id,tool,gamma,state_seq,n,first_seq,last_seq";
  for (const Quantity& q : kQuantities) header += fmt::format(",{0}_mean,{0}_ci", q.column);
  fmt::print("{}\n", header);
  for (const auto& [key, s] : states) {
    std::string line =
        fmt::format("{},{},{},{},{},{},{},{}", analysis_id, key.run_id, s.tool, key.gamma,
                    key.state_seq < 0 ? "" : fmt::format("{}", key.state_seq), s.values[0].size(),
                    s.first_seq, s.last_seq);
    for (const auto& v : s.values) {
      const Stat st = stat_of(v);
      line += fmt::format(",{},{}", csv_number(st.mean), csv_number(st.ci));
    }
    fmt::print("{}\n", line);
  }
}

void print_table(const store::AnalysisRecord& analysis, const std::string& transient,
                 const std::map<StateKey, State>& states) {
  fmt::print("analysis {}: {}\nsteady state: {}; mean ± 95% CI (1.96 s/sqrt(n))\n",
             analysis.analysis_id, analysis.params, transient);
  for (const auto& [key, s] : states) {
    // A compress state is one snapshot, named by its phi; a tapsim state by its Gamma.
    const std::string state = key.state_seq < 0
                                  ? fmt::format("Gamma = {}", key.gamma)
                                  : fmt::format("phi = {:.6g}  seq {}", s.values[0].front(),
                                                key.state_seq);
    fmt::print("\nrun {} ({})  {}  n = {} (seq {}..{})\n", key.run_id, s.tool, state,
               s.values[0].size(), s.first_seq, s.last_seq);
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      const Stat st = stat_of(s.values[q]);
      fmt::print("  {:<12} {:>12.6g} ± {:<10.3g}\n", kQuantities[q].label, st.mean, st.ci);
    }
  }
  if (states.empty()) fmt::print("\nno analysed snapshots after the transient\n");
}

}  // namespace

int summary_command(int argc, char** argv) {
  std::string db_path = "results.db";
  std::int64_t analysis_id = 0;
  Transient transient;
  std::int64_t discard = 0;
  po::options_description opts("netan summary options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&db_path)->default_value(db_path), "results database")(
      "analysis", po::value(&analysis_id), "analysis id (default: the most recent)")(
      "discard", po::value(&discard), "skip the first K taps of each run (the transient)")(
      "discard-fraction", po::value(&transient.fraction)->default_value(transient.fraction),
      "skip this fraction of each run's taps (ignored with --discard)")(
      "csv", "CSV with a header instead of a table");
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan summary --db FILE [--analysis ID] [--discard K | --discard-fraction F] "
          "[--csv]\n"
          "Per state (run and Gamma) over the snapshots after the transient: n, mean and 95%\n"
          "confidence interval of phi, <k>, <l>, D, polygon counts (full contact network) and\n"
          "the trace of Sigma. The deposit (seq 0) is never counted.\n\n",
          vm))
    return 0;
  if (vm.count("discard") && !vm["discard-fraction"].defaulted())
    usage_error("--discard and --discard-fraction exclude each other");
  if (vm.count("discard")) {
    if (discard < 0) usage_error("--discard {}: must be >= 0", discard);
    transient.discard = discard;
  }
  if (!(transient.fraction >= 0.0 && transient.fraction < 1.0))
    usage_error("--discard-fraction {}: must be in [0, 1)", transient.fraction);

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
  const auto states = collect_states(db, analysis->analysis_id, transient);
  if (vm.count("csv")) {
    print_csv(analysis->analysis_id, states);
  } else {
    print_table(*analysis,
                transient.discard
                    ? fmt::format("taps after the first {}", *transient.discard)
                    : fmt::format("seq > floor({} x last seq) of each run", transient.fraction),
                states);
  }
  return 0;
}

}  // namespace gn::netan
