// Tests of the full per-snapshot analysis: invariance under rigid motions, regions, errors.
#include "gn/network/snapshot_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gn/core/error.hpp"
#include "gn/network/planar_faces.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

SnapshotReport analyse(const Packing& p, AnalysisConfig cfg = {}) {
  SnapshotAnalysis a(p, std::move(cfg));
  a.run();
  return a.report();
}

// Everything but Sigma (which rotates) must be identical, to the bit.
void expect_same_topology(const SnapshotReport& a, const SnapshotReport& b) {
  EXPECT_EQ(a.contact.n_nodes, b.contact.n_nodes);
  EXPECT_EQ(a.contact.n_edges, b.contact.n_edges);
  EXPECT_EQ(a.contact.n_components, b.contact.n_components);
  EXPECT_EQ(a.contact.giant_size, b.contact.giant_size);
  EXPECT_EQ(a.contact.paths, b.contact.paths);
  EXPECT_EQ(a.mean_fn, b.mean_fn);
  EXPECT_EQ(a.fn_histogram.counts, b.fn_histogram.counts);
  for (int c = 0; c < PolygonCounts::kClasses; ++c) {
    EXPECT_EQ(a.polygons.by_class[c].count, b.polygons.by_class[c].count) << c;
    EXPECT_DOUBLE_EQ(a.polygons.by_class[c].mean_fn, b.polygons.by_class[c].mean_fn) << c;
  }
  ASSERT_EQ(a.force_networks.size(), b.force_networks.size());
  for (std::size_t k = 0; k < a.force_networks.size(); ++k) {
    const ForceNetworkRow& ra = a.force_networks[k];
    const ForceNetworkRow& rb = b.force_networks[k];
    EXPECT_EQ(ra.n_edges, rb.n_edges) << k;
    EXPECT_EQ(ra.giant_size, rb.giant_size) << k;
    EXPECT_EQ(ra.n_clusters, rb.n_clusters) << k;
    EXPECT_EQ(ra.paths, rb.paths) << k;
    EXPECT_EQ(ra.polygons.by_size.size(), rb.polygons.by_size.size()) << k;
    for (const auto& [size, stat] : ra.polygons.by_size) {
      EXPECT_EQ(stat.count, rb.polygons.by_size.at(size).count) << k << " size " << size;
    }
  }
}

TEST(SnapshotAnalysis, InvariantUnderTranslationAndRotation) {
  const Packing p = test::random_planar_packing(11, 20.0, 20.0, 10000);
  const SnapshotReport base = analyse(p);
  ASSERT_GT(base.polygons.total, 50);
  ASSERT_EQ(base.force_networks.size(), 31U);
  for (const double angle : {0.3, 1.9, 3.0}) {
    Packing q = p;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    for (std::size_t k = 0; k < q.x.size(); ++k) {
      q.x[k] = c * p.x[k] - s * p.y[k] + 101.5;
      q.y[k] = s * p.x[k] + c * p.y[k] - 37.25;
    }
    expect_same_topology(base, analyse(q));
  }
}

TEST(SnapshotAnalysis, PeriodicPackingInvariantUnderTranslationWithWrap) {
  // A triangular torus with a few contacts removed, shifted by a non-lattice vector and wrapped.
  const int a = 8;
  const int b = 6;
  const Vec2 box(a, b * test::kRowHeight);
  Packing p = test::packing_of(test::triangular_grid(a, b, true), 0.5, 1.01, box);
  for (std::size_t k = 0; k < p.contacts.size(); k += 5) p.contacts[k].fn = 0.0;
  const SnapshotReport base = analyse(p);
  Packing q = p;
  for (std::size_t k = 0; k < q.x.size(); ++k) {
    q.x[k] = std::fmod(q.x[k] + 3.3, box.x());
    q.y[k] = std::fmod(q.y[k] + 1.7, box.y());
  }
  expect_same_topology(base, analyse(q));
}

TEST(SnapshotAnalysis, RegionsSeparateContactAndForceMetrics) {
  // 4 x 6 square grid; contact region: rows y <= 2 (12 grains, 17 edges); force region: rows
  // 3..5 (12 grains, 17 edges). Sigma only counts grains of the force region.
  Packing p = test::packing_of(test::square_grid(4, 6), 0.5, 1.01);
  AnalysisConfig cfg;
  cfg.contact_region = Region::slab(-1.0, 2.0);
  cfg.force_region = Region::slab(2.5, 10.0);
  cfg.fstars = {0.0};
  const SnapshotReport r = analyse(p, cfg);
  EXPECT_EQ(r.contact.n_nodes, 12);
  EXPECT_EQ(r.contact.n_edges, 17);
  EXPECT_EQ(r.polygons.of_class(4).count, 6);
  EXPECT_EQ(r.force_networks[0].n_edges, 17);
  EXPECT_EQ(r.force_networks[0].n_nodes, 12);
}

TEST(SnapshotAnalysis, ReusedFullNetworkMatchesDirectComputation) {
  // With one region and all F_n > 0 the contact metrics are taken from the f* = 0 row; they
  // must equal a direct computation on the contact graph.
  const Packing p = test::random_planar_packing(5, 15.0, 15.0, 5000);
  const SnapshotReport r = analyse(p);
  const Graph g = Graph::from_packing(p);
  const NetworkMetrics direct = measure_network(g);
  EXPECT_EQ(r.contact.paths, direct.paths);
  EXPECT_EQ(r.contact.n_components, direct.n_components);
  PlanarFaces faces(g);
  faces.run();
  EXPECT_EQ(r.polygons.total, static_cast<int>(faces.polygons().size()));
  ASSERT_GT(r.polygons.total, 20);
}

TEST(SnapshotAnalysis, EulerViolationPropagatesAsRuntimeError) {
  const Packing p = test::packing_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.75, 1.5);
  EXPECT_THROW(analyse(p), RuntimeError);
}

}  // namespace
}  // namespace gn::network
