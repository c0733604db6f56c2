// The full analysis of one packing: contact network, polygons, force networks, P(f_n), Sigma,
// hexatic order.
#pragma once

#include <vector>

#include "gn/core/vec.hpp"
#include "gn/network/force_histogram.hpp"
#include "gn/network/force_networks.hpp"
#include "gn/network/hexatic_order.hpp"
#include "gn/network/packing.hpp"
#include "gn/network/polygon_census.hpp"
#include "gn/network/region.hpp"
#include "gn/network/shortest_paths.hpp"

namespace gn::network {

/// What to analyse. Regions follow the paper: the topology of §3 over `contact_region`, the
/// force metrics of §4-5 over `force_region` (the caller passes the paper's force slab, 10 d high
/// centred 10 d above the floor, for tapped beds; both default to the whole packing). The
/// hexatic order is measured over `order_region` (netan passes the phi slab) and over the whole
/// packing.
struct AnalysisConfig {
  Region contact_region = Region::whole();
  Region force_region = Region::whole();
  Region order_region = Region::whole();
  std::vector<double> fstars = default_fstar_grid();  ///< f* grid
  double histogram_bin_width = 0.1;                   ///< in units of <F_n>
};

/// Topology of the contact network of a region (nodes: all grains in it, rattlers included).
struct NetworkMetrics {
  int n_nodes = 0;
  int n_edges = 0;
  double mean_degree = 0.0;  ///< 2E/N
  int n_components = 0;      ///< isolated grains count as components
  int giant_size = 0;        ///< nodes of the largest component
  PathStats paths;
};

struct SnapshotReport {
  NetworkMetrics contact;  ///< over contact_region
  PolygonCounts polygons;  ///< polygons of the contact network of contact_region
  double mean_fn = 0.0;    ///< <F_n> over the grain-grain contacts of force_region
  std::vector<ForceNetworkRow> force_networks;  ///< one per f*, over force_region
  Histogram fn_histogram;                       ///< P(f_n) over force_region
  Mat2 sigma = Mat2::Zero();   ///< force moment tensor over the grains of force_region
  int sigma_wall_skipped = 0;  ///< wall contacts without a contact point, left out of sigma
  RegionOrder order;           ///< hexatic order over order_region
  RegionOrder order_whole;     ///< hexatic order over every grain
};

/// Runs everything for one packing (what `netan analyze` does per snapshot and what the
/// benchmark times). Throws gn::UsageError on an invalid or non-canonical packing and
/// gn::RuntimeError when Euler's relation fails (the caller adds the snapshot id).
class SnapshotAnalysis {
 public:
  SnapshotAnalysis(const Packing& packing, AnalysisConfig config)
      : packing_(packing), config_(std::move(config)) {}
  SnapshotAnalysis(const Packing&&, AnalysisConfig) = delete;  // no temporaries
  void run();
  const SnapshotReport& report() const { return report_; }

 private:
  const Packing& packing_;
  AnalysisConfig config_;
  SnapshotReport report_;
};

/// Topology metrics of one graph (helper of SnapshotAnalysis, public for reuse and tests); pass
/// `known_paths` when the distance statistics of this exact graph are already computed.
NetworkMetrics measure_network(const Graph& graph, const PathStats* known_paths = nullptr);

}  // namespace gn::network
