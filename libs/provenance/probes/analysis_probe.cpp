// The analysis probe: netan analyze's per-snapshot analysis (gn::network::SnapshotAnalysis:
// contact network, polygons, force networks over the default f* grid, P(f_n), Sigma, polygon
// forces, hexatic order) on a fixed packing, whose full report makes the analysis identity. The
// packing is made here, not by gn::dem, so that a change of the physics leaves this identity
// alone: a jittered triangular lattice of 150 sites with vacancies and broken bonds (faces of 3
// to 8 and more sides), forces drawn from a seeded generator, floor and wall contacts with their
// contact points; analysed over the whole packing and over slabs (the regions of netan), and as
// a periodic packing (the minimum image). The jitter leaves psi6 just below 1 and the vacancies
// give grains fewer than six neighbours, so both sides of the crystal rule occur.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/network/packing.hpp"
#include "gn/network/region.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "probe_output.hpp"

namespace {

using gn::provenance::probe::append;
namespace net = gn::network;

net::Packing lattice_packing() {
  constexpr int kColumns = 15, kRows = 10;
  gn::Rng rng(2024);
  net::Packing p;
  for (int row = 0; row < kRows; ++row)
    for (int col = 0; col < kColumns; ++col) {
      if (rng.uniform() < 0.08) continue;  // a vacancy
      p.x.push_back(0.5 + col + 0.5 * (row % 2) + rng.uniform(-0.01, 0.01));
      p.y.push_back(0.5 + row * std::sqrt(3.0) / 2.0 + rng.uniform(-0.01, 0.01));
      p.r.push_back(0.5 + rng.uniform(0.0, 0.01));
    }
  const int n = p.size();
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      if (std::hypot(dx, dy) >= p.r[i] + p.r[j] || rng.uniform() < 0.15) continue;
      p.contacts.push_back({i, j, -std::log(1.0 - rng.uniform()), rng.uniform(-0.3, 0.3), {}});
    }
    if (p.y[i] - p.r[i] < 0.01)  // the floor (wall code -1), with its contact point
      p.contacts.push_back({i, -1, rng.uniform(0.5, 2.0), 0.0, gn::Vec2(p.x[i], 0.0)});
  }
  return p;
}

void append_report(std::string& bytes, const net::SnapshotReport& r) {
  const auto paths = [&](const net::PathStats& s) {
    append(bytes, s.sum_dist);
    append(bytes, s.n_pairs);
    append(bytes, s.diameter);
  };
  const auto polygons = [&](const net::PolygonCounts& c) {
    for (const auto& [sides, stat] : c.by_size) {
      append(bytes, sides);
      append(bytes, stat.count);
      append(bytes, stat.mean_fn);
    }
  };
  const net::NetworkMetrics& c = r.contact;
  for (const int v : {c.n_nodes, c.n_edges, c.n_components, c.giant_size}) append(bytes, v);
  append(bytes, c.mean_degree);
  paths(c.paths);
  polygons(r.polygons);
  append(bytes, r.mean_fn);
  for (const net::ForceNetworkRow& f : r.force_networks) {
    append(bytes, f.fstar);
    append(bytes, f.threshold);
    for (const int v : {f.n_edges, f.n_nodes, f.giant_size, f.n_clusters}) append(bytes, v);
    paths(f.paths);
    polygons(f.polygons);
  }
  append(bytes, r.fn_histogram.bin_width);
  append(bytes, r.fn_histogram.mean_fn);
  append(bytes, r.fn_histogram.n);
  for (const int k : r.fn_histogram.counts) append(bytes, k);
  for (const double s : {r.sigma(0, 0), r.sigma(0, 1), r.sigma(1, 0), r.sigma(1, 1)})
    append(bytes, s);
  append(bytes, r.sigma_wall_skipped);
  for (const net::RegionOrder& o : {r.order, r.order_whole}) {
    append(bytes, o.n_grains);
    append(bytes, o.n_crystalline);
    for (const std::optional<double>& v : {o.mean_psi6, o.crystalline_fraction}) {
      append(bytes, v.has_value());
      append(bytes, v.value_or(0.0));
    }
  }
}

void analyse(std::string& bytes, const net::Packing& packing, const net::AnalysisConfig& config) {
  net::SnapshotAnalysis analysis(packing, config);
  analysis.run();
  append_report(bytes, analysis.report());
}

}  // namespace

int main(int argc, char** argv) {
  const net::Packing walled = lattice_packing();
  std::string bytes;
  analyse(bytes, walled, net::AnalysisConfig{});
  net::AnalysisConfig slab;
  slab.contact_region = net::Region::slab(1.0, 6.0);
  slab.force_region = net::Region::slab(2.0, 5.0);
  slab.order_region = net::Region::slab(1.5, 6.5);
  analyse(bytes, walled, slab);
  net::Packing periodic = walled;
  std::erase_if(periodic.contacts, [](const net::PackingContact& c) { return c.j < 0; });
  periodic.periodic_box = gn::Vec2(15.0, 10.0 * std::sqrt(3.0) / 2.0);
  analyse(bytes, periodic, net::AnalysisConfig{});
  return gn::provenance::probe::finish(
      argc, argv, gn::provenance::kAnalysisPrefix, "analysis_identity",
      "netan's per-snapshot analysis of fixed packings (libs/provenance/probes/analysis_probe.cpp)",
      bytes);
}
