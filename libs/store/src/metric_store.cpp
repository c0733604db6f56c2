// analyses / network_metrics / polygon_counts / force_networks / force_histograms.
#include "gn/store/metric_store.hpp"

#include <fmt/format.h>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::store {
namespace {

constexpr const char* kAnalysisColumns =
    "analysis_id, params, created_at, code_version, analysis_identity, build";

AnalysisRecord read_analysis(const Statement& st) {
  return {st.column_int(0),  st.column_text(1), st.column_text(2),
          st.column_text(3), st.column_text(4), st.column_text(5)};
}

}  // namespace

std::optional<AnalysisRecord> MetricStore::find_analysis(const std::string& params,
                                                         const std::string& analysis_identity) {
  Statement st(db_, fmt::format("SELECT {} FROM analyses WHERE params = ? AND analysis_identity = "
                                "? AND analysis_identity <> 'unknown'",
                                kAnalysisColumns));
  st.bind(1, std::string_view(params)).bind(2, std::string_view(analysis_identity));
  if (!st.step()) return std::nullopt;
  return read_analysis(st);
}

std::vector<AnalysisRecord> MetricStore::find_all_analyses(const std::string& params) {
  Statement st(db_,
               fmt::format("SELECT {} FROM analyses WHERE params = ? ORDER BY analysis_id DESC",
                           kAnalysisColumns));
  st.bind(1, std::string_view(params));
  std::vector<AnalysisRecord> out;
  while (st.step()) out.push_back(read_analysis(st));
  return out;
}

std::optional<AnalysisRecord> MetricStore::get_analysis(std::int64_t analysis_id) {
  Statement st(db_, fmt::format("SELECT {} FROM analyses WHERE analysis_id = ?", kAnalysisColumns));
  st.bind(1, analysis_id);
  if (!st.step()) return std::nullopt;
  return read_analysis(st);
}

std::vector<AnalysisRecord> MetricStore::analyses() {
  Statement st(db_, fmt::format("SELECT {} FROM analyses ORDER BY analysis_id", kAnalysisColumns));
  std::vector<AnalysisRecord> out;
  while (st.step()) out.push_back(read_analysis(st));
  return out;
}

AnalysisRecord MetricStore::ensure_analysis(const std::string& params,
                                            const std::string& code_version,
                                            const CodeIdentity& code) {
  Transaction tx(db_);
  if (auto found = find_analysis(params, code.identity)) return *found;
  Statement st(db_,
               "INSERT INTO analyses (params, created_at, code_version, analysis_identity, build)"
               " VALUES (?, ?, ?, ?, ?)");
  st.bind(1, std::string_view(params)).bind(2, std::string_view(utc_now()));
  st.bind(3, std::string_view(code_version)).bind(4, std::string_view(code.identity));
  st.bind(5, std::string_view(code.build));
  st.run();
  const std::int64_t id = db_.last_insert_rowid();
  tx.commit();
  return *get_analysis(id);
}

std::vector<std::int64_t> MetricStore::pending_snapshots(std::int64_t analysis_id,
                                                         std::optional<std::int64_t> run_id) {
  Statement st(
      db_,
      "SELECT snapshot_id FROM snapshots s WHERE (?1 IS NULL OR run_id = ?1) AND NOT EXISTS"
      " (SELECT 1 FROM network_metrics m WHERE m.snapshot_id = s.snapshot_id"
      " AND m.analysis_id = ?2) ORDER BY snapshot_id");
  if (run_id) st.bind(1, *run_id);
  st.bind(2, analysis_id);
  std::vector<std::int64_t> out;
  while (st.step()) out.push_back(st.column_int(0));
  return out;
}

std::size_t MetricStore::write(const std::vector<SnapshotMetrics>& batch) {
  Transaction tx(db_);
  Statement net(db_,
                "INSERT INTO network_metrics (snapshot_id, analysis_id, n_nodes, n_edges,"
                " mean_degree, n_components, giant_size, sum_dist, n_pairs, mean_path, diameter,"
                " mean_fn, sigma_xx, sigma_xy, sigma_yx, sigma_yy, sigma_trace, psi6_slab,"
                " crystalline_slab, psi6_bed, crystalline_bed)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Statement poly(db_,
                 "INSERT INTO polygon_counts (snapshot_id, analysis_id, fstar, sides, count,"
                 " mean_fn) VALUES (?, ?, ?, ?, ?, ?)");
  Statement force(db_,
                  "INSERT INTO force_networks (snapshot_id, analysis_id, fstar, threshold, n_edges,"
                  " n_nodes, giant_size, n_clusters, sum_dist, n_pairs, mean_path, diameter)"
                  " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  Statement hist(db_,
                 "INSERT INTO force_histograms (snapshot_id, analysis_id, bin, lo, hi, count,"
                 " density) VALUES (?, ?, ?, ?, ?, ?, ?)");
  // Another process analysing with the same parameters may have stored some of the batch
  // first: each snapshot's rows are all or nothing, so a stored one is skipped (its rows are
  // the same, the analysis being deterministic), not a UNIQUE failure.
  Statement stored(db_, "SELECT 1 FROM network_metrics WHERE snapshot_id = ? AND analysis_id = ?");
  std::size_t written = 0;
  for (const SnapshotMetrics& s : batch) {
    stored.bind(1, s.snapshot_id).bind(2, s.analysis_id);
    const bool skip = stored.step();
    stored.reset();
    if (skip) continue;
    ++written;
    const NetworkMetricsRow& m = s.network;
    net.bind(1, s.snapshot_id).bind(2, s.analysis_id).bind(3, m.n_nodes).bind(4, m.n_edges);
    net.bind(5, m.mean_degree).bind(6, m.n_components).bind(7, m.giant_size);
    net.bind(8, m.sum_dist).bind(9, m.n_pairs).bind(10, m.mean_path).bind(11, m.diameter);
    net.bind(12, m.mean_fn).bind(13, m.sigma_xx).bind(14, m.sigma_xy).bind(15, m.sigma_yx);
    net.bind(16, m.sigma_yy).bind(17, m.sigma_trace).bind(18, m.psi6_slab);
    net.bind(19, m.crystalline_slab).bind(20, m.psi6_bed).bind(21, m.crystalline_bed);
    net.run();
    for (const PolygonCountRow& p : s.polygons) {
      poly.bind(1, s.snapshot_id).bind(2, s.analysis_id).bind(3, p.fstar).bind(4, p.sides);
      poly.bind(5, p.count).bind(6, p.mean_fn);
      poly.run();
    }
    for (const ForceNetworkMetricRow& f : s.force_networks) {
      force.bind(1, s.snapshot_id).bind(2, s.analysis_id).bind(3, f.fstar).bind(4, f.threshold);
      force.bind(5, f.n_edges).bind(6, f.n_nodes).bind(7, f.giant_size).bind(8, f.n_clusters);
      force.bind(9, f.sum_dist).bind(10, f.n_pairs).bind(11, f.mean_path).bind(12, f.diameter);
      force.run();
    }
    for (const HistogramRow& h : s.histogram) {
      hist.bind(1, s.snapshot_id).bind(2, s.analysis_id).bind(3, h.bin).bind(4, h.lo);
      hist.bind(5, h.hi).bind(6, h.count).bind(7, h.density);
      hist.run();
    }
  }
  tx.commit();
  return written;
}

std::optional<SnapshotMetrics> MetricStore::read(std::int64_t snapshot_id,
                                                 std::int64_t analysis_id) {
  SnapshotMetrics s;
  s.snapshot_id = snapshot_id;
  s.analysis_id = analysis_id;
  {
    Statement st(db_,
                 "SELECT n_nodes, n_edges, mean_degree, n_components, giant_size, sum_dist,"
                 " n_pairs, mean_path, diameter, mean_fn, sigma_xx, sigma_xy, sigma_yx, sigma_yy,"
                 " sigma_trace, psi6_slab, crystalline_slab, psi6_bed, crystalline_bed"
                 " FROM network_metrics WHERE snapshot_id = ? AND analysis_id = ?");
    st.bind(1, snapshot_id).bind(2, analysis_id);
    if (!st.step()) return std::nullopt;
    NetworkMetricsRow& m = s.network;
    m.n_nodes = st.column_int(0);
    m.n_edges = st.column_int(1);
    m.mean_degree = st.column_double(2);
    m.n_components = st.column_int(3);
    m.giant_size = st.column_int(4);
    m.sum_dist = st.column_int(5);
    m.n_pairs = st.column_int(6);
    m.mean_path = st.column_double(7);
    m.diameter = st.column_int(8);
    m.mean_fn = st.column_double(9);
    m.sigma_xx = st.column_double(10);
    m.sigma_xy = st.column_double(11);
    m.sigma_yx = st.column_double(12);
    m.sigma_yy = st.column_double(13);
    m.sigma_trace = st.column_double(14);
    m.psi6_slab = st.column_optional_double(15);
    m.crystalline_slab = st.column_optional_double(16);
    m.psi6_bed = st.column_optional_double(17);
    m.crystalline_bed = st.column_optional_double(18);
  }
  {
    Statement st(db_,
                 "SELECT fstar, sides, count, mean_fn FROM polygon_counts WHERE snapshot_id = ?"
                 " AND analysis_id = ? ORDER BY fstar, sides");
    st.bind(1, snapshot_id).bind(2, analysis_id);
    while (st.step()) {
      s.polygons.push_back(
          {st.column_double(0), st.column_int(1), st.column_int(2), st.column_double(3)});
    }
  }
  {
    Statement st(db_,
                 "SELECT fstar, threshold, n_edges, n_nodes, giant_size, n_clusters, sum_dist,"
                 " n_pairs, mean_path, diameter FROM force_networks WHERE snapshot_id = ?"
                 " AND analysis_id = ? ORDER BY fstar");
    st.bind(1, snapshot_id).bind(2, analysis_id);
    while (st.step()) {
      s.force_networks.push_back({st.column_double(0), st.column_double(1), st.column_int(2),
                                  st.column_int(3), st.column_int(4), st.column_int(5),
                                  st.column_int(6), st.column_int(7), st.column_double(8),
                                  st.column_int(9)});
    }
  }
  {
    Statement st(db_,
                 "SELECT bin, lo, hi, count, density FROM force_histograms WHERE snapshot_id = ?"
                 " AND analysis_id = ? ORDER BY bin");
    st.bind(1, snapshot_id).bind(2, analysis_id);
    while (st.step()) {
      s.histogram.push_back({st.column_int(0), st.column_double(1), st.column_double(2),
                             st.column_int(3), st.column_double(4)});
    }
  }
  return s;
}

}  // namespace gn::store
