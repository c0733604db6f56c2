// Network analyses and their per-snapshot metric rows (schemas/002_network.sql, 010_order.sql).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"

namespace gn::store {

/// The `fstar` value of polygon_counts rows of the full contact network (not a force network).
inline constexpr double kContactNetworkFstar = -1.0;

/// One `analyses` row.
struct AnalysisRecord {
  std::int64_t analysis_id = 0;
  std::string params;  ///< canonical parameter key
  std::string created_at;
  std::string code_version;
  std::string analysis_identity;  ///< of the gn::network that made it (008_provenance.sql)
  std::string build;              ///< commit and dirty mark of the netan that created it
};

/// One `network_metrics` row (without the keys).
struct NetworkMetricsRow {
  std::int64_t n_nodes = 0, n_edges = 0;
  double mean_degree = 0.0;
  std::int64_t n_components = 0, giant_size = 0;
  std::int64_t sum_dist = 0, n_pairs = 0;
  double mean_path = 0.0;
  std::int64_t diameter = 0;
  double mean_fn = 0.0;
  double sigma_xx = 0.0, sigma_xy = 0.0, sigma_yx = 0.0, sigma_yy = 0.0, sigma_trace = 0.0;
  /// Hexatic order (schemas/010_order.sql): mean psi6 and crystalline fraction over the phi slab
  /// and over every grain; empty (NULL) where undefined, and in rows analysed before version 10.
  std::optional<double> psi6_slab, crystalline_slab, psi6_bed, crystalline_bed;
  bool operator==(const NetworkMetricsRow&) const = default;
};

/// One `polygon_counts` row; fstar = kContactNetworkFstar for the full contact network.
struct PolygonCountRow {
  double fstar = 0.0;
  std::int64_t sides = 0, count = 0;
  double mean_fn = 0.0;
  bool operator==(const PolygonCountRow&) const = default;
};

/// One `force_networks` row.
struct ForceNetworkMetricRow {
  double fstar = 0.0, threshold = 0.0;
  std::int64_t n_edges = 0, n_nodes = 0, giant_size = 0, n_clusters = 0;
  std::int64_t sum_dist = 0, n_pairs = 0;
  double mean_path = 0.0;
  std::int64_t diameter = 0;
  bool operator==(const ForceNetworkMetricRow&) const = default;
};

/// One `force_histograms` row.
struct HistogramRow {
  std::int64_t bin = 0;
  double lo = 0.0, hi = 0.0;
  std::int64_t count = 0;
  double density = 0.0;
  bool operator==(const HistogramRow&) const = default;
};

/// Everything one analysis stores for one snapshot.
struct SnapshotMetrics {
  std::int64_t snapshot_id = 0;
  std::int64_t analysis_id = 0;
  NetworkMetricsRow network;
  std::vector<PolygonCountRow> polygons;              ///< by (fstar, sides)
  std::vector<ForceNetworkMetricRow> force_networks;  ///< by fstar
  std::vector<HistogramRow> histogram;                ///< by bin
  bool operator==(const SnapshotMetrics&) const = default;
};

/// Reads and writes `analyses` and the metric tables.
class MetricStore {
 public:
  explicit MetricStore(Database& db) : db_(db) {}

  /// The analysis with exactly this canonical parameter key made by `analysis_identity`, if
  /// any. 'unknown' (an analysis made before identities were recorded) matches nothing.
  [[nodiscard]] std::optional<AnalysisRecord> find_analysis(const std::string& params,
                                                            const std::string& analysis_identity);
  /// Every analysis with this key, whatever made it, newest first.
  [[nodiscard]] std::vector<AnalysisRecord> find_all_analyses(const std::string& params);
  [[nodiscard]] std::optional<AnalysisRecord> get_analysis(std::int64_t analysis_id);
  /// Every analysis, by id.
  [[nodiscard]] std::vector<AnalysisRecord> analyses();
  /// The analysis with this key and code.identity, created (with the current time) if there is
  /// none.
  AnalysisRecord ensure_analysis(const std::string& params, const std::string& code_version,
                                 const CodeIdentity& code);

  /// Ids of the snapshots (of `run_id`, or of every run) without metrics for the analysis,
  /// ascending.
  [[nodiscard]] std::vector<std::int64_t> pending_snapshots(std::int64_t analysis_id,
                                                            std::optional<std::int64_t> run_id);

  /// Writes the metrics of several snapshots in one transaction: a crash leaves every snapshot
  /// either fully analysed or not at all. A snapshot that already has this analysis (stored by
  /// a concurrent `netan analyze` with the same parameters) is skipped. Returns the number of
  /// snapshots written.
  std::size_t write(const std::vector<SnapshotMetrics>& batch);
  /// The stored metrics of one snapshot under one analysis, if analysed.
  [[nodiscard]] std::optional<SnapshotMetrics> read(std::int64_t snapshot_id,
                                                    std::int64_t analysis_id);

 private:
  Database& db_;
};

}  // namespace gn::store
