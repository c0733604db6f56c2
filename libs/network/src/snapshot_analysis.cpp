// Orchestrates the per-snapshot analyses over the contact, force and order regions.
#include "gn/network/snapshot_analysis.hpp"

#include "gn/network/components.hpp"
#include "gn/network/force_moment.hpp"
#include "gn/network/graph.hpp"
#include "gn/network/planar_faces.hpp"

namespace gn::network {

NetworkMetrics measure_network(const Graph& graph, const PathStats* known_paths) {
  NetworkMetrics m;
  m.n_nodes = graph.n_nodes();
  m.n_edges = graph.n_edges();
  m.mean_degree = graph.mean_degree();
  Components comp(graph);
  comp.run();
  m.n_components = comp.n_components();
  m.giant_size = comp.giant_size();
  if (known_paths != nullptr) {
    m.paths = *known_paths;
  } else {
    AllPairsShortestPaths paths(graph);
    paths.run();
    m.paths = paths.result();
  }
  return m;
}

void SnapshotAnalysis::run() {
  report_ = {};
  const Graph force = Graph::from_packing(packing_, config_.force_region);
  ForceNetworkSweep sweep(force, config_.fstars);
  sweep.run();
  report_.mean_fn = sweep.mean_fn();
  report_.force_networks = sweep.rows();
  ForceHistogram hist(force, config_.histogram_bin_width);
  hist.run();
  report_.fn_histogram = hist.result();

  // The contact network. When it is the force network of the same region with every edge kept
  // (usual at f* = 0), its distances and polygons are already known: reuse them.
  const bool same_region = config_.contact_region == config_.force_region;
  const Graph contact = same_region ? force : Graph::from_packing(packing_, config_.contact_region);
  const ForceNetworkRow* full = nullptr;
  for (const ForceNetworkRow& r : report_.force_networks) {
    if (same_region && r.n_edges == contact.n_edges()) full = &r;
  }
  if (full != nullptr) {
    report_.contact = measure_network(contact, &full->paths);
    report_.polygons = full->polygons;
  } else {
    report_.contact = measure_network(contact);
    PlanarFaces faces(contact);
    faces.run();
    PolygonCensus census(faces.polygons());
    census.run();
    report_.polygons = census.result();
  }

  ForceMomentTensor sigma(packing_, config_.force_region);
  sigma.run();
  report_.sigma = sigma.sigma();
  report_.sigma_wall_skipped = sigma.n_wall_skipped();

  HexaticOrder order(packing_);
  order.run();
  report_.order = order.over(config_.order_region);
  report_.order_whole = order.over(Region::whole());
}

}  // namespace gn::network
