// netan summary: per state (run and Gamma), over the snapshots after the transient, n, mean and
// 95% confidence interval of the paper's quantities.
//
// The per-snapshot values come from the analysed_states view (schemas/002_network.sql); the
// statistics are computed here with a two-pass variance rather than in SQL (the state_summary
// view gives sums of squares, which lose digits, and SQLite builds need not have sqrt()).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <boost/program_options.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/json.hpp"
#include "gn/app/output.hpp"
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

/// One field of a state's row: a column of --csv and a key of --json.
struct Cell {
  std::string name;
  std::variant<double, std::string> value;  ///< NaN: undefined (empty in CSV, null in JSON)
};

/// A state's row; its names (also of an empty state) are the CSV header.
std::vector<Cell> state_cells(std::int64_t analysis_id, const StateKey& key, const State& s) {
  std::vector<Cell> row = {
      {"analysis_id", static_cast<double>(analysis_id)},
      {"run_id", static_cast<double>(key.run_id)},
      {"tool", s.tool},
      {"gamma", key.gamma},
      {"state_seq", key.state_seq < 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : static_cast<double>(key.state_seq)},
      {"n", static_cast<double>(s.values[0].size())},
      {"first_seq", static_cast<double>(s.first_seq)},
      {"last_seq", static_cast<double>(s.last_seq)}};
  for (std::size_t q = 0; q < kQuantities.size(); ++q) {
    const Stat st = stat_of(s.values[q]);
    row.push_back({fmt::format("{}_mean", kQuantities[q].column), st.mean});
    row.push_back({fmt::format("{}_ci", kQuantities[q].column), st.ci});
  }
  return row;
}

std::string csv_value(const Cell& c) {
  if (const auto* text = std::get_if<std::string>(&c.value)) return *text;
  const double v = std::get<double>(c.value);
  return std::isnan(v) ? std::string() : fmt::format("{}", v);
}

std::string json_value(const Cell& c) {
  if (const auto* text = std::get_if<std::string>(&c.value)) return app::json_string(*text);
  return app::json_number(std::get<double>(c.value));
}

/// A header line, then one line per state.
void print_csv(app::Output& out, std::int64_t analysis_id,
               const std::map<StateKey, State>& states) {
  std::vector<std::string> header;
  for (const Cell& c : state_cells(analysis_id, {}, {})) header.push_back(c.name);
  out.print("{}\n", fmt::join(header, ","));
  for (const auto& [key, s] : states) {
    std::vector<std::string> line;
    for (const Cell& c : state_cells(analysis_id, key, s)) line.push_back(csv_value(c));
    out.print("{}\n", fmt::join(line, ","));
  }
}

/// An array of one object per state, with the CSV's columns as keys.
void print_json(app::Output& out, std::int64_t analysis_id,
                const std::map<StateKey, State>& states) {
  out.write("[");
  const char* separator = "";
  for (const auto& [key, s] : states) {
    std::vector<std::string> fields;
    for (const Cell& c : state_cells(analysis_id, key, s))
      fields.push_back(fmt::format("{}: {}", app::json_string(c.name), json_value(c)));
    out.print("{}\n  {{{}}}", separator, fmt::join(fields, ", "));
    separator = ",";
  }
  out.write(states.empty() ? "]\n" : "\n]\n");
}

void print_table(app::Output& out, const store::AnalysisRecord& analysis,
                 const std::string& transient, const std::map<StateKey, State>& states) {
  out.print("analysis {}: {}\nsteady state: {}; mean ± 95% CI (1.96 s/sqrt(n))\n",
            analysis.analysis_id, analysis.params, transient);
  for (const auto& [key, s] : states) {
    // A compress state is one snapshot, named by its phi; a tapsim state by its Gamma.
    const std::string state = key.state_seq < 0
                                  ? fmt::format("Gamma = {}", key.gamma)
                                  : fmt::format("phi = {:.6g}  seq {}", s.values[0].front(),
                                                key.state_seq);
    out.print("\nrun {} ({})  {}  n = {} (seq {}..{})\n", key.run_id, s.tool, state,
              s.values[0].size(), s.first_seq, s.last_seq);
    for (std::size_t q = 0; q < kQuantities.size(); ++q) {
      const Stat st = stat_of(s.values[q]);
      out.print("  {:<12} {:>12.6g} ± {:<10.3g}\n", kQuantities[q].label, st.mean, st.ci);
    }
  }
  if (states.empty()) out.print("\nno analysed snapshots after the transient\n");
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
      "csv", "CSV with a header instead of a table")(
      "json",
      "a JSON array of one object per state (the CSV's columns as keys) instead of a table");
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan summary --db FILE [--analysis ID] [--discard K | --discard-fraction F] "
          "[--csv | --json]\n"
          "Per state (run and Gamma) over the snapshots after the transient: n, mean and 95%\n"
          "confidence interval of phi, <k>, <l>, D, polygon counts (full contact network) and\n"
          "the trace of Sigma. The deposit (seq 0) is never counted. On stdout: a table, or with\n"
          "--csv a header line and one line per state, or with --json a JSON array of one\n"
          "object per state with the CSV's columns as keys (an undefined CI, n < 2: empty in\n"
          "CSV, null in JSON).\n\n",
          vm))
    return 0;
  if (vm.count("csv") && vm.count("json")) usage_error("--csv and --json exclude each other");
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
  app::Output out("-");
  if (vm.count("csv")) {
    print_csv(out, analysis->analysis_id, states);
  } else if (vm.count("json")) {
    print_json(out, analysis->analysis_id, states);
  } else {
    print_table(out, *analysis,
                transient.discard
                    ? fmt::format("taps after the first {}", *transient.discard)
                    : fmt::format("seq > floor({} x last seq) of each run", transient.fraction),
                states);
  }
  out.close();
  return 0;
}

}  // namespace gn::netan
