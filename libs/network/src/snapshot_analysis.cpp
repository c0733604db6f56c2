// Orchestrates the per-snapshot analyses over the contact and force regions.
#include "gn/network/snapshot_analysis.hpp"

#include "gn/network/components.hpp"
#include "gn/network/force_moment.hpp"
#include "gn/network/graph.hpp"
#include "gn/network/planar_faces.hpp"

namespace gn::network {

NetworkMetrics measure_network(const Graph& graph) {
  NetworkMetrics m;
  m.n_nodes = graph.n_nodes();
  m.n_edges = graph.n_edges();
  m.mean_degree = graph.mean_degree();
  Components comp(graph);
  comp.run();
  m.n_components = comp.n_components();
  m.giant_size = comp.giant_size();
  AllPairsShortestPaths paths(graph);
  paths.run();
  m.paths = paths.result();
  return m;
}

void SnapshotAnalysis::run() {
  report_ = {};
  const Graph contact = Graph::from_packing(packing_, config_.contact_region);
  report_.contact = measure_network(contact);
  PlanarFaces faces(contact);
  faces.run();
  PolygonCensus census(faces.polygons());
  census.run();
  report_.polygons = census.result();

  const Graph force = Graph::from_packing(packing_, config_.force_region);
  ForceNetworkSweep sweep(force, config_.fstars);
  sweep.run();
  report_.mean_fn = sweep.mean_fn();
  report_.force_networks = sweep.rows();
  ForceHistogram hist(force, config_.histogram_bin_width);
  hist.run();
  report_.fn_histogram = hist.result();

  ForceMomentTensor sigma(packing_, config_.force_region);
  sigma.run();
  report_.sigma = sigma.sigma();
  report_.sigma_wall_skipped = sigma.n_wall_skipped();
}

}  // namespace gn::network
