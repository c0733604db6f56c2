// Force networks: the contact network restricted to contacts above a force threshold.
#pragma once

#include <string_view>
#include <vector>

#include "gn/network/graph.hpp"
#include "gn/network/polygon_census.hpp"
#include "gn/network/shortest_paths.hpp"

namespace gn::network {

/// Parses a grid of f* values: "START:STOP:STEP" (inclusive, values START + k*STEP computed
/// from the decimal digits, so "0:3:0.1" gives exactly the doubles nearest 0, 0.1, ..., 3.0,
/// 31 values, never an accumulated 2.9999999999999996) or a list "0,0.5,1". Values must be
/// finite and >= 0; throws gn::UsageError naming the spec otherwise.
std::vector<double> parse_fstar_spec(std::string_view spec);

/// The default grid, 0 to 3 in steps of 0.1 (31 values).
std::vector<double> default_fstar_grid();

/// <F_n>: mean normal force over the edges (grain-grain contacts) of `graph`; 0 if no edge.
double mean_normal_force(const Graph& graph);

/// Metrics of the force network at one f*.
///
/// The force network keeps the edges with F_n > f* <F_n> (strict) and, as in the paper ("diluted
/// graphs with decreasing number of connections and nodes"), the grains with at least one kept
/// edge. So every cluster has >= 2 nodes: n_clusters = connected components with >= 2 nodes of
/// the kept edges, giant_size = nodes of the largest (0 when no edge is kept).
struct ForceNetworkRow {
  double fstar = 0.0;
  double threshold = 0.0;  ///< f* <F_n>
  int n_edges = 0;
  int n_nodes = 0;  ///< grains with at least one kept edge
  int giant_size = 0;
  int n_clusters = 0;
  PathStats paths;
  PolygonCounts polygons;
};

/// Runs every f* of a grid on one graph (usually the contact network of the force region).
/// <F_n> is taken over all edges of that graph.
class ForceNetworkSweep {
 public:
  ForceNetworkSweep(const Graph& graph, std::vector<double> fstars)
      : graph_(graph), fstars_(std::move(fstars)) {}
  ForceNetworkSweep(const Graph&&, std::vector<double>) = delete;  // no temporaries
  void run();

  double mean_fn() const { return mean_fn_; }
  const std::vector<ForceNetworkRow>& rows() const { return rows_; }

 private:
  const Graph& graph_;
  std::vector<double> fstars_;
  double mean_fn_ = 0.0;
  std::vector<ForceNetworkRow> rows_;
};

/// Metrics of one graph at one threshold, shared by the sweep and by callers that need a single
/// f* (e.g. a rendering).
ForceNetworkRow analyze_force_network(const Graph& graph, double fstar, double mean_fn);

}  // namespace gn::network
