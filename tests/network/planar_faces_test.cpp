// Tests of the planar face walk: lattices, tori, hand-made graphs, Euler's relation, crossings.
#include "gn/network/planar_faces.hpp"

#include <gtest/gtest.h>

#include <map>

#include "gn/core/error.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::cycle_edges;
using test::graph_of;
using test::packing_of;

// Polygon sizes -> counts.
std::map<int, int> sizes_of(const PlanarFaces& f) {
  std::map<int, int> m;
  for (const Polygon& p : f.polygons()) ++m[p.size];
  return m;
}

PlanarFaces faces_of(const Graph& g) {
  PlanarFaces f(g);
  f.run();
  return f;
}

TEST(PlanarFaces, SquareGridHasUnitSquares) {
  // a x b grid: (a-1)(b-1) squares of area 1, one outer face, no bridges.
  const Graph g = Graph::from_packing(packing_of(test::square_grid(7, 4), 0.5, 1.01));
  const PlanarFaces f = faces_of(g);
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{4, 18}}));
  EXPECT_EQ(f.n_outer(), 1);
  EXPECT_EQ(f.n_bridges(), 0);
  for (const Polygon& p : f.polygons()) EXPECT_NEAR(p.area, 1.0, 1e-12);
}

TEST(PlanarFaces, TriangularPatchHasTwoTrianglesPerCell) {
  // a x b parallelogram: 2(a-1)(b-1) triangles of area sqrt(3)/4.
  const Graph g = Graph::from_packing(packing_of(test::triangular_grid(6, 5), 0.5, 1.01));
  const PlanarFaces f = faces_of(g);
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{3, 40}}));
  for (const Polygon& p : f.polygons()) EXPECT_NEAR(p.area, std::sqrt(3.0) / 4.0, 1e-12);
}

TEST(PlanarFaces, HoneycombPatchHasOneHexagonPerInteriorCentre) {
  // Hexagons are centred on the removed sites (i - j) % 3 == 0 whose six triangular neighbours
  // all lie in the patch: 1 <= i <= a-2, 1 <= j <= b-2. The patch border has dangling grains.
  const int a = 11;
  const int b = 9;
  int expected = 0;
  for (int j = 1; j <= b - 2; ++j) {
    for (int i = 1; i <= a - 2; ++i) expected += (i - j) % 3 == 0 ? 1 : 0;
  }
  const Graph g = Graph::from_packing(packing_of(test::honeycomb_grid(a, b), 0.5, 1.01));
  const PlanarFaces f = faces_of(g);
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{6, expected}}));
  EXPECT_GT(f.n_bridges(), 0);
  for (const Polygon& p : f.polygons()) EXPECT_NEAR(p.area, 1.5 * std::sqrt(3.0), 1e-12);
}

TEST(PlanarFaces, SquareTorusHasNmSquaresAndNoWindingFace) {
  // n x m periodic square lattice: V = nm, E = 2nm, V - E + F = 0 gives F = nm squares.
  const int n = 5;
  const int m = 4;
  const Graph g = Graph::from_packing(packing_of(test::square_grid(n, m), 0.5, 1.01, Vec2(n, m)));
  const PlanarFaces f = faces_of(g);
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{4, n * m}}));
  EXPECT_EQ(f.n_winding(), 0);
  EXPECT_EQ(f.n_outer(), 0);
}

TEST(PlanarFaces, TriangularAndHoneycombTori) {
  // Triangular torus a x b: E = 3ab, F = 2ab triangles. Honeycomb torus (a, b multiples of 3):
  // V = 2ab/3, E = ab, F = ab/3 hexagons.
  const int a = 6;
  const int b = 6;
  const Vec2 box(a, b * test::kRowHeight);
  const Graph tri =
      Graph::from_packing(packing_of(test::triangular_grid(a, b, true), 0.5, 1.01, box));
  ASSERT_EQ(tri.n_edges(), 3 * a * b);
  EXPECT_EQ(sizes_of(faces_of(tri)), (std::map<int, int>{{3, 2 * a * b}}));
  const Graph hex =
      Graph::from_packing(packing_of(test::honeycomb_grid(a, b, true), 0.5, 1.01, box));
  ASSERT_EQ(hex.n_edges(), a * b);
  EXPECT_EQ(sizes_of(faces_of(hex)), (std::map<int, int>{{6, a * b / 3}}));
}

TEST(PlanarFaces, BandAroundTheBoxHasTwoWindingWalks) {
  // Periodic in x only (tall box): the n x m grid is a band; n(m-1) squares and its two borders
  // wind around the box, so they are not polygons.
  const int n = 6;
  const int m = 3;
  const Graph g = Graph::from_packing(packing_of(test::square_grid(n, m), 0.5, 1.01, Vec2(n, 20)));
  const PlanarFaces f = faces_of(g);
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{4, n * (m - 1)}}));
  EXPECT_EQ(f.n_winding(), 2);
  EXPECT_EQ(f.n_outer(), 0);
}

TEST(PlanarFaces, SingleRingAroundTheBoxIsNotAPolygon) {
  // A row of 6 grains wrapping in x: a cycle whose both faces wind; no polygon, no error.
  const Graph g = Graph::from_packing(packing_of(test::square_grid(6, 1), 0.5, 1.01, Vec2(6, 20)));
  const PlanarFaces f = faces_of(g);
  EXPECT_TRUE(f.polygons().empty());
  EXPECT_EQ(f.n_winding(), 2);
}

TEST(PlanarFaces, TriangleHangingInsideHexagonMakesANineGon) {
  // Hexagon of radius 2; triangle P0-Q1-Q2 hangs from hexagon vertex P0 = (2, 0) inwards. The
  // face around the triangle has the 6 hexagon edges plus the 3 triangle edges.
  std::vector<Vec2> pts = test::ngon(6, 2.0);
  pts.emplace_back(1.0, 0.4);
  pts.emplace_back(1.0, -0.4);
  std::vector<std::pair<int, int>> e = cycle_edges(0, 6);
  e.insert(e.end(), {{0, 6}, {6, 7}, {7, 0}});
  const PlanarFaces f = faces_of(graph_of(pts, e));
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{3, 1}, {9, 1}}));
  // The 9-gon's area is the hexagon's minus the triangle's: 6 sqrt(3) - 0.8*1/2.
  for (const Polygon& p : f.polygons()) {
    if (p.size == 9) {
      EXPECT_NEAR(p.area, 6.0 * std::sqrt(3.0) - 0.4, 1e-12);
    }
  }
}

TEST(PlanarFaces, LoopInsideLoopCountsBothAndDropsTwoOuterFaces) {
  // Hexagon (radius 3) with a disjoint triangle (radius 1) inside: polygons 6 and 3, and each
  // component's outer walk is dropped by its sign although the inner triangle's outer walk is
  // smaller than the hexagon face.
  std::vector<Vec2> pts = test::ngon(6, 3.0);
  for (const Vec2& q : test::ngon(3, 1.0)) pts.push_back(q);
  std::vector<std::pair<int, int>> e = cycle_edges(0, 6);
  for (const auto& [u, v] : cycle_edges(6, 3)) e.emplace_back(u, v);
  const PlanarFaces f = faces_of(graph_of(pts, e));
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{3, 1}, {6, 1}}));
  EXPECT_EQ(f.n_outer(), 2);
}

TEST(PlanarFaces, BridgesAndDanglingChainsAreRemovedFirst) {
  // Two squares joined by a bridge, a chain dangling: two squares (a face walk with the bridges
  // would be longer), three bridges.
  const PlanarFaces f = faces_of(test::two_squares_bridge_and_chain());
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{4, 2}}));
  EXPECT_EQ(f.n_bridges(), 3);
}

TEST(PlanarFaces, CutVertexBowTieGivesTwoTriangles) {
  const PlanarFaces f = faces_of(test::bow_tie());
  EXPECT_EQ(sizes_of(f), (std::map<int, int>{{3, 2}}));
  EXPECT_EQ(f.n_outer(), 1);  // one component, one outer walk of 6 edges
}

TEST(PlanarFaces, TreeHasNoPolygons) {
  const PlanarFaces f = faces_of(graph_of({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {1, 2}, {3, 1}},
                                          {{0, 1}, {1, 2}, {1, 3}, {3, 4}, {2, 5}}));
  EXPECT_TRUE(f.polygons().empty());
  EXPECT_EQ(f.n_bridges(), 5);
  EXPECT_EQ(f.n_walks(), 0);
}

TEST(PlanarFaces, MeanForceIsOverTheBoundaryEdges) {
  // Square with forces 1, 2, 3, 6 on its edges: mean 3.
  const PlanarFaces f =
      faces_of(graph_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, cycle_edges(0, 4), {1.0, 2.0, 3.0, 6.0}));
  ASSERT_EQ(f.polygons().size(), 1U);
  EXPECT_DOUBLE_EQ(f.polygons()[0].mean_fn, 3.0);
  EXPECT_EQ(f.polygon_nodes(0).size(), 4U);
}

TEST(PlanarFaces, EulerHoldsOnRandomPlanarPackings) {
  // Bounded faces = E - V' + C' after bridge removal (V', C': non-isolated vertices and
  // components with an edge); the face walk must find exactly that many polygons.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Graph g = Graph::from_packing(test::random_planar_packing(seed, 18.0, 18.0, 4000));
    const PlanarFaces f = faces_of(g);
    ASSERT_GT(f.reduced_edges(), 100);
    EXPECT_EQ(static_cast<int>(f.polygons().size()),
              f.reduced_edges() - f.reduced_vertices() + f.reduced_components())
        << "seed " << seed;
    EXPECT_EQ(f.n_outer(), f.reduced_components());
  }
}

TEST(PlanarFaces, CrossingEdgesFromLargeOverlapsViolateEuler) {
  // Four grains of radius 0.75 on a unit square: all six pairs overlap, so the diagonals cross.
  // As a rotation system this K4 drawing has V - E + F = 4 - 6 + 2 = 0, not 2.
  const Packing p = packing_of({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.75, 1.5);
  const Graph g = Graph::from_packing(p);
  ASSERT_EQ(g.n_edges(), 6);
  PlanarFaces f(g);
  try {
    f.run();
    FAIL() << "expected a RuntimeError";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("Euler"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gn::network
