// netan summary: per state, n, mean and both 95% confidence intervals of the paper's quantities;
// netan statistics: recomputes them.
//
// The states, their transients, their quantities and their statistics are the views of
// schemas/views.sql and the table state_statistics (gn::store computes it), the one definition
// the pipeline's SQL, its report and users' queries read too; this command only selects an analysis
// and prints the view's rows.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/json.hpp"
#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/store/database.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/state_statistics.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

/// A quantity of a whole packing, from the schema's `quantities` view (schemas/views.sql).
struct Quantity {
  std::string column;  ///< stem of state_summary's <stem>_mean, <stem>_ci, ... and of the CSV's
  std::string label;   ///< in the table
};

std::vector<Quantity> read_quantities(store::Database& db) {
  store::Statement st(
      db, "SELECT quantity, label FROM quantities WHERE x_kind IS NULL ORDER BY position");
  std::vector<Quantity> out;
  while (st.step()) out.push_back({st.column_text(0), st.column_text(1)});
  return out;
}

/// One quantity of a state (state_statistics; every optional empty where it is undefined, all of
/// them when the state has no value of the quantity, as the order in an analysis made before
/// schema version 10).
struct Stat {
  std::optional<double> mean;
  std::optional<double> ci;        ///< correlation-aware: 1.96 sqrt(2 tau) s / sqrt(n)
  std::optional<double> ci_paper;  ///< the paper's: 1.96 s / sqrt(n)
  std::optional<double> tau, n_eff;
  bool reliable = false;
};

/// The per-quantity columns of state_summary that the summary prints, in the CSV's order.
constexpr std::array<const char*, 6> kStatColumns = {"mean", "ci",    "ci_paper",
                                                     "tau",  "n_eff", "reliable"};

/// One row of state_summary (schemas/views.sql has the meaning of each column).
struct StateRow {
  std::string kind;  ///< "tapped", "imported" or "compressed"
  double gamma = 0.0;
  std::int64_t state_run = 0, state_seq = 0, discard = 0, n = 0, runs = 0, first_seq = 0,
               last_seq = 0, n_capped = 0;
  std::string sweep, role;  ///< of the state's run (netan label); empty if unlabelled
  std::string model;        ///< identity of the model that made its runs (runs.model_identity)
  std::vector<Stat> stats;  ///< one per quantity
};

/// The columns of StateRow in its order, which is also the CSV's.
constexpr const char* kStateColumns =
    "state_kind, gamma, state_run, state_seq, discard, n, runs, first_seq, last_seq, n_capped, "
    "sweep, role, (SELECT model_identity FROM runs r WHERE r.run_id = state_run)";

/// Which states to print: those of a sweep, of a role, or every state.
struct StateFilter {
  std::optional<std::string> sweep, role;
};

std::vector<StateRow> read_states(store::Database& db, std::int64_t analysis_id,
                                  const std::vector<Quantity>& quantities,
                                  const StateFilter& filter) {
  std::string columns = kStateColumns;
  for (const Quantity& q : quantities)
    for (const char* c : kStatColumns) columns += fmt::format(", {}_{}", q.column, c);
  store::Statement st(db,
                      fmt::format("SELECT {} FROM state_summary WHERE analysis_id = ?"
                                  " AND (?2 IS NULL OR sweep = ?2) AND (?3 IS NULL OR role = ?3)"
                                  " ORDER BY state_kind DESC, gamma, state_run, state_seq",
                                  columns));
  st.bind(1, analysis_id);
  if (filter.sweep) st.bind(2, *filter.sweep);
  if (filter.role) st.bind(3, *filter.role);
  std::vector<StateRow> rows;
  while (st.step()) {
    StateRow r;
    r.kind = st.column_text(0);
    r.gamma = st.column_double(1);
    int col = 2;
    for (std::int64_t* v : {&r.state_run, &r.state_seq, &r.discard, &r.n, &r.runs, &r.first_seq,
                            &r.last_seq, &r.n_capped})
      *v = st.column_int(col++);
    for (std::string* v : {&r.sweep, &r.role, &r.model}) {
      if (!st.column_is_null(col)) *v = st.column_text(col);
      ++col;
    }
    r.stats.resize(quantities.size());
    for (Stat& s : r.stats) {
      for (std::optional<double>* v : {&s.mean, &s.ci, &s.ci_paper, &s.tau, &s.n_eff})
        *v = st.column_optional_double(col++);
      s.reliable = st.column_int(col++) != 0;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

/// One field of a state's row: a column of --csv and a key of --json.
struct Cell {
  std::string name;
  std::variant<double, std::string> value;  ///< NaN: undefined (empty in CSV, null in JSON)
};

/// A state's row: the analysis and its identity, the columns of kStateColumns (the last: the
/// state's model identity), then kStatColumns of each quantity; its names (also of an empty row)
/// are the CSV header.
std::vector<Cell> state_cells(const store::AnalysisRecord& analysis,
                              const std::vector<Quantity>& quantities, const StateRow& s) {
  const auto number = [](std::int64_t v) { return static_cast<double>(v); };
  std::vector<Cell> row = {{"analysis_id", number(analysis.analysis_id)},
                           {"analysis_identity", analysis.analysis_identity},
                           {"state_kind", s.kind},
                           {"gamma", s.gamma},
                           {"state_run", number(s.state_run)},
                           {"state_seq", number(s.state_seq)},
                           {"discard", number(s.discard)},
                           {"n", number(s.n)},
                           {"runs", number(s.runs)},
                           {"first_seq", number(s.first_seq)},
                           {"last_seq", number(s.last_seq)},
                           {"n_capped", number(s.n_capped)},
                           {"sweep", s.sweep},
                           {"role", s.role},
                           {"model_identity", s.model}};
  const double undefined = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t q = 0; q < quantities.size(); ++q) {
    const Stat st = q < s.stats.size() ? s.stats[q] : Stat{};
    const std::string& c = quantities[q].column;
    row.push_back({fmt::format("{}_mean", c), st.mean.value_or(undefined)});
    row.push_back({fmt::format("{}_ci", c), st.ci.value_or(undefined)});
    row.push_back({fmt::format("{}_ci_paper", c), st.ci_paper.value_or(undefined)});
    row.push_back({fmt::format("{}_tau", c), st.tau.value_or(undefined)});
    row.push_back({fmt::format("{}_n_eff", c), st.n_eff.value_or(undefined)});
    row.push_back({fmt::format("{}_reliable", c), st.mean ? (st.reliable ? 1.0 : 0.0) : undefined});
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
void print_csv(app::Output& out, const store::AnalysisRecord& analysis,
               const std::vector<Quantity>& quantities, const std::vector<StateRow>& states) {
  std::vector<std::string> header;
  for (const Cell& c : state_cells(analysis, quantities, StateRow{})) header.push_back(c.name);
  out.print("{}\n", fmt::join(header, ","));
  for (const StateRow& s : states) {
    std::vector<std::string> line;
    for (const Cell& c : state_cells(analysis, quantities, s)) line.push_back(csv_value(c));
    out.print("{}\n", fmt::join(line, ","));
  }
}

/// An array of one object per state, with the CSV's columns as keys.
void print_json(app::Output& out, const store::AnalysisRecord& analysis,
                const std::vector<Quantity>& quantities, const std::vector<StateRow>& states) {
  out.write("[");
  const char* separator = "";
  for (const StateRow& s : states) {
    std::vector<std::string> fields;
    for (const Cell& c : state_cells(analysis, quantities, s))
      fields.push_back(fmt::format("{}: {}", app::json_string(c.name), json_value(c)));
    out.print("{}\n  {{{}}}", separator, fmt::join(fields, ", "));
    separator = ",";
  }
  out.write(states.empty() ? "]\n" : "\n]\n");
}

std::string state_name(const StateRow& s) {
  if (s.kind == "tapped")
    return fmt::format("tapped, run {}, Gamma = {}, taps after the first {}", s.state_run, s.gamma,
                       s.discard);
  if (s.kind == "imported")
    return fmt::format("imported, run {}, frames after the first {}", s.state_run, s.discard);
  return fmt::format("compressed, requested phi no. {} of {} run(s) from run {}", s.state_seq,
                     s.runs, s.state_run);
}

/// A CI as the table shows it: "-" where it is undefined (n = 1, or a value the protocol sets).
std::string shown(const std::optional<double>& v) {
  return v ? fmt::format("{:.3g}", *v) : std::string("-");
}

void print_table(app::Output& out, const store::AnalysisRecord& analysis,
                 const std::vector<Quantity>& quantities, const std::vector<StateRow>& states) {
  out.print(
      "analysis {} (identity {}): {}\nmean ± 95% CI allowing for the correlation of successive "
      "taps "
      "(1.96 sqrt(2 tau) s/sqrt(n)), the paper's CI (1.96 s/sqrt(n), taps independent), the\n"
      "integrated autocorrelation time tau and n_eff = n/(2 tau); '?': unreliable (n_eff < 40)\n",
      analysis.analysis_id, analysis.analysis_identity, analysis.params);
  // The label column as wide as the longest label, in characters (UTF-8: the bytes that do not
  // continue a character), as fmt pads.
  std::size_t width = 12;
  for (const Quantity& q : quantities) {
    const auto characters =
        std::count_if(q.label.begin(), q.label.end(), [](char c) { return (c & 0xC0) != 0x80; });
    width = std::max(width, static_cast<std::size_t>(characters));
  }
  for (const StateRow& s : states) {
    const std::string label =
        s.sweep.empty() ? std::string() : fmt::format("  [sweep {}, {}]", s.sweep, s.role);
    out.print("\n{}  n = {} (seq {}..{}), model {}{}\n", state_name(s), s.n, s.first_seq,
              s.last_seq, s.model, label);
    for (std::size_t q = 0; q < quantities.size(); ++q) {
      const Stat& st = s.stats[q];
      const std::string mean = st.mean ? fmt::format("{:.6g}", *st.mean) : std::string("-");
      out.print("  {:<{}} {:>12} ± {:<10}{}  paper {:<10} tau {:<8} n_eff {}\n",
                quantities[q].label, width, mean, shown(st.ci), st.ci && !st.reliable ? "?" : " ",
                shown(st.ci_paper), shown(st.tau), shown(st.n_eff));
    }
  }
  if (states.empty()) out.print("\nno analysed snapshots after the transients\n");
}

}  // namespace

int summary_command(int argc, char** argv) {
  SummaryOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan summary --db FILE [--analysis ID] [--sweep NAME] [--role ROLE]\n"
          "                     [--csv | --json]\n"
          "Per state (a tapsim run after its transient, or the packings of one requested phi\n"
          "pooled over the compress seeds): n, mean, the 95% confidence interval allowing for\n"
          "the correlation of successive taps (ci), the paper's (ci_paper), tau_int, n_eff and\n"
          "whether the CI is reliable (n_eff >= 40), of phi, <k>, <l>, D, polygon counts (full\n"
          "contact network), the trace of Sigma and the hexatic order (mean psi6 and crystalline\n"
          "fraction, phi slab and whole bed): the state_summary view. A run's transient is its\n"
          "first 500 taps unless netan transient set another; the deposit (seq 0) is never\n"
          "counted. --sweep and --role select the states whose run netan label labelled so (a\n"
          "compressed state: its lowest run).\n"
          "On stdout: a table, or with --csv a header line and one line per state, or with\n"
          "--json a JSON array of one object per state with the CSV's columns as keys (an\n"
          "undefined CI, n < 2 or a value the protocol sets, and every column of a quantity the\n"
          "analysis did not measure, such as the order before schema 10: empty in CSV, null in\n"
          "JSON, '-' in the table).\n\n",
          vm))
    return 0;
  o.validate();

  const StateFilter filter{o.sweep, o.role};
  store::Database db(o.db, store::OpenMode::ReadOnly);
  store::MetricStore metrics(db);
  std::optional<store::AnalysisRecord> analysis;
  if (o.analysis) {
    analysis = metrics.get_analysis(*o.analysis);
    if (!analysis)
      usage_error("--analysis {}: database '{}' has no analysis {}", *o.analysis, o.db,
                  *o.analysis);
  } else {
    const auto all = metrics.analyses();
    if (all.empty()) usage_error("database '{}' has no analyses: run netan analyze", o.db);
    analysis = all.back();
  }
  const auto quantities = read_quantities(db);
  const auto states = read_states(db, analysis->analysis_id, quantities, filter);
  app::Output out("-");
  if (o.csv)
    print_csv(out, *analysis, quantities, states);
  else if (o.json)
    print_json(out, *analysis, quantities, states);
  else
    print_table(out, *analysis, quantities, states);
  out.close();
  return 0;
}

int statistics_command(int argc, char** argv) {
  StatisticsOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan statistics --db FILE\n"
          "Recomputes the statistics of every state (the table state_statistics, which\n"
          "netan analyze, label, transient and merge keep up to date themselves): after\n"
          "rows were changed with SQL. Nothing on stdout.\n\n",
          vm))
    return 0;
  o.validate();
  store::Database db(o.db, store::OpenMode::Update);
  store::Transaction tx(db);
  store::create_state_views(db);
  store::refresh_state_statistics(db);
  tx.commit();
  return 0;
}

}  // namespace gn::netan
