// State views and statistics: the wide views generated from `quantities`, and state_statistics
// computed from the long form state_values.
#include "gn/store/state_statistics.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "gn/core/mean_estimate.hpp"
#include "schema_sql.hpp"

namespace gn::store {
namespace {

/// The columns of state_statistics that state_part_summary shows per quantity, with their suffix.
constexpr std::pair<const char*, const char*> kWideColumns[] = {
    {"mean", "mean"},         {"var", "var"}, {"ci", "ci"},
    {"ci_paper", "ci_paper"}, {"tau", "tau"}, {"n_eff", "n_eff"},
    {"reliable", "reliable"}};

/// One series of state_values: the key of its state_statistics rows.
struct SeriesKey {
  std::int64_t analysis_id = 0;
  std::string state_kind;
  std::int64_t state_run = 0, state_seq = 0;
  std::string quantity;
  double x = 0.0;

  bool operator==(const SeriesKey& o) const {
    return std::tie(analysis_id, state_kind, state_run, state_seq, quantity, x) ==
           std::tie(o.analysis_id, o.state_kind, o.state_run, o.state_seq, o.quantity, o.x);
  }
};

void insert(Statement& ins, const SeriesKey& k, int part, const stats::MeanEstimate& e) {
  ins.bind(1, k.analysis_id)
      .bind(2, std::string_view(k.state_kind))
      .bind(3, k.state_run)
      .bind(4, k.state_seq)
      .bind(5, part)
      .bind(6, std::string_view(k.quantity))
      .bind(7, k.x)
      .bind(8, static_cast<std::int64_t>(e.n))
      .bind(9, e.mean)
      .bind(10, e.variance)
      .bind(11, e.ci_paper)
      .bind(12, e.tau)
      .bind(13, e.n_eff)
      .bind(14, e.ci)
      .bind(15, e.reliable ? 1 : 0);
  ins.run();
}

/// The whole series and its halves (the first n/2 values, then the rest), as state_parts splits.
/// A compressed state's packings come from independent runs (one per seed): tau is 1/2, not
/// estimated from an order that means nothing.
void store_series(Statement& ins, const SeriesKey& k, const std::vector<double>& values) {
  const stats::MeanEstimate whole = k.state_kind == "compressed"
                                        ? stats::estimate_mean_of_independent(values)
                                        : stats::estimate_mean(values);
  insert(ins, k, 0, whole);
  const std::size_t half = values.size() / 2;
  if (half == 0) return;
  const std::span<const double> all(values);
  insert(ins, k, 1, stats::estimate_mean(all.first(half), whole));
  insert(ins, k, 2, stats::estimate_mean(all.subspan(half), whole));
}

}  // namespace

void create_state_views(Database& db) {
  db.exec(detail::state_views());
  std::string columns;
  {
    Statement q(db, "SELECT quantity FROM quantities WHERE x_kind IS NULL ORDER BY position");
    while (q.step()) {
      const std::string name = q.column_text(0);
      for (const auto& [column, suffix] : kWideColumns)
        columns += fmt::format(",\n  max(CASE s.quantity WHEN '{0}' THEN s.{1} END) AS {0}_{2}",
                               name, column, suffix);
    }
  }
  db.exec(fmt::format(
      "CREATE VIEW state_part_summary AS\n"
      "SELECT p.*{}\n"
      "FROM state_parts p JOIN state_statistics s\n"
      "  ON s.analysis_id = p.analysis_id AND s.state_kind = p.state_kind\n"
      "  AND s.state_run = p.state_run AND s.state_seq = p.state_seq AND s.part = p.part\n"
      "  AND s.x = 0\n"
      "GROUP BY p.analysis_id, p.state_kind, p.state_run, p.state_seq, p.part",
      columns));
  db.exec(
      "CREATE VIEW state_summary AS\n"
      "SELECT p.*, l.sweep, l.role, l.stage\n"
      "FROM state_part_summary p LEFT JOIN sweep_runs l ON l.run_id = p.state_run\n"
      "WHERE p.part = 0");
}

void refresh_state_statistics(Database& db) {
  db.exec("DELETE FROM state_statistics");
  Statement ins(db,
                "INSERT INTO state_statistics (analysis_id, state_kind, state_run, state_seq, "
                "part, quantity, x, n, mean, var, ci_paper, tau, n_eff, ci, reliable) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Statement rows(db,
                 "SELECT analysis_id, state_kind, state_run, state_seq, quantity, x, value "
                 "FROM state_values WHERE value IS NOT NULL "
                 "ORDER BY analysis_id, state_kind, state_run, state_seq, quantity, x, run_id, "
                 "seq");
  SeriesKey current;
  std::vector<double> values;
  while (rows.step()) {
    SeriesKey k{rows.column_int(0), rows.column_text(1), rows.column_int(2),
                rows.column_int(3), rows.column_text(4), rows.column_double(5)};
    if (!values.empty() && !(k == current)) {
      store_series(ins, current, values);
      values.clear();
    }
    current = std::move(k);
    values.push_back(rows.column_double(6));
  }
  if (!values.empty()) store_series(ins, current, values);
}

}  // namespace gn::store
