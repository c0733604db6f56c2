// Tests of all-pairs shortest paths against closed forms and a Floyd-Warshall reference.
#include "gn/network/shortest_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "test_packings.hpp"

namespace gn::network {
namespace {

using Method = AllPairsShortestPaths::Method;
using test::cycle_edges;
using test::graph_of;
using test::packing_of;

PathStats paths_of(const Graph& g, Method m) {
  AllPairsShortestPaths a(g, m);
  a.run();
  return a.result();
}

// Sum of distances over unordered pairs of the path P_n: sum_{d=1}^{n-1} (n-d) d = n(n^2-1)/6.
std::uint64_t path_sum(std::uint64_t n) { return n * (n * n - 1) / 6; }
// Cycle C_n: from one vertex the distances sum to n^2/4 (n even) or (n^2-1)/4 (n odd); each
// unordered pair is counted from both ends, so the total is n/2 times that.
std::uint64_t cycle_sum(std::uint64_t n) { return n * ((n * n) / 4) / 2; }

// Floyd-Warshall on the adjacency: the brute-force reference.
PathStats floyd_warshall(const Graph& g) {
  const int n = g.n_nodes();
  constexpr int kInf = std::numeric_limits<int>::max() / 4;
  std::vector<int> d(static_cast<std::size_t>(n * n), kInf);
  const auto at = [&](int i, int j) -> int& { return d[static_cast<std::size_t>(i * n + j)]; };
  for (int i = 0; i < n; ++i) at(i, i) = 0;
  for (const Edge& e : g.edges()) at(e.u, e.v) = at(e.v, e.u) = 1;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) at(i, j) = std::min(at(i, j), at(i, k) + at(k, j));
    }
  }
  PathStats s;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (at(i, j) >= kInf) continue;
      s.sum_dist += static_cast<std::uint64_t>(at(i, j));
      ++s.n_pairs;
      s.diameter = std::max(s.diameter, at(i, j));
    }
  }
  return s;
}

class AllPairs : public ::testing::TestWithParam<Method> {};

TEST_P(AllPairs, PathGraph) {
  // P_n: sum n(n^2-1)/6, n(n-1)/2 pairs, D = n-1. n = 300 spans three 128-source batches.
  for (const int n : {2, 5, 64, 65, 128, 129, 300}) {
    std::vector<Vec2> pts;
    std::vector<std::pair<int, int>> e;
    for (int k = 0; k < n; ++k) pts.emplace_back(k, 0);
    for (int k = 0; k + 1 < n; ++k) e.emplace_back(k, k + 1);
    const PathStats s = paths_of(graph_of(pts, e), GetParam());
    const auto un = static_cast<std::uint64_t>(n);
    EXPECT_EQ(s.sum_dist, path_sum(un)) << n;
    EXPECT_EQ(s.n_pairs, un * (un - 1) / 2) << n;
    EXPECT_EQ(s.diameter, n - 1) << n;
  }
}

TEST_P(AllPairs, CycleGraph) {
  // C_n: total n * floor(n^2/4) / 2, D = floor(n/2).
  for (const int n : {3, 4, 7, 10, 101}) {
    const PathStats s = paths_of(graph_of(test::ngon(n, n), cycle_edges(0, n)), GetParam());
    const auto un = static_cast<std::uint64_t>(n);
    EXPECT_EQ(s.sum_dist, cycle_sum(un)) << n;
    EXPECT_EQ(s.diameter, n / 2) << n;
    EXPECT_DOUBLE_EQ(s.mean_path(),
                     static_cast<double>(cycle_sum(un)) / static_cast<double>(un * (un - 1) / 2));
  }
}

TEST_P(AllPairs, SquareGridGraph) {
  // a x b grid: d = |dx| + |dy|. Over ordered pairs the x part is b^2 * 2 S(a) with S the path
  // sum, the y part a^2 * 2 S(b); unordered: b^2 S(a) + a^2 S(b). D = a + b - 2.
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{2, 2}, {5, 3}, {13, 40}}) {
    const Graph g = Graph::from_packing(packing_of(test::square_grid(a, b), 0.5, 1.01));
    const PathStats s = paths_of(g, GetParam());
    const auto ua = static_cast<std::uint64_t>(a);
    const auto ub = static_cast<std::uint64_t>(b);
    EXPECT_EQ(s.sum_dist, ub * ub * path_sum(ua) + ua * ua * path_sum(ub));
    EXPECT_EQ(s.n_pairs, ua * ub * (ua * ub - 1) / 2);
    EXPECT_EQ(s.diameter, a + b - 2);
  }
}

TEST_P(AllPairs, SquareTorus) {
  // C_a x C_b: as for the grid with cycle sums, b^2 T(a) + a^2 T(b); D = a/2 + b/2.
  const int a = 6;
  const int b = 9;
  const Graph g = Graph::from_packing(packing_of(test::square_grid(a, b), 0.5, 1.01, Vec2(a, b)));
  ASSERT_EQ(g.n_edges(), 2 * a * b);
  const PathStats s = paths_of(g, GetParam());
  EXPECT_EQ(s.sum_dist, 81U * cycle_sum(6) + 36U * cycle_sum(9));
  EXPECT_EQ(s.diameter, 3 + 4);
}

TEST_P(AllPairs, TriangularPatchByDisplacementCounting) {
  // Site (i, j) has neighbours along (1,0), (0,1), (-1,1): the distance of a displacement
  // (di, dj) is |di| + |dj| if di, dj have the same sign, else max(|di|, |dj|). There are
  // (a - |di|)(b - |dj|) ordered pairs with displacement (di, dj); sum over displacements.
  const int a = 9;
  const int b = 7;
  const Graph g = Graph::from_packing(packing_of(test::triangular_grid(a, b), 0.5, 1.01));
  std::uint64_t ordered = 0;
  for (int di = -(a - 1); di < a; ++di) {
    for (int dj = -(b - 1); dj < b; ++dj) {
      const int d = (di >= 0) == (dj >= 0) ? std::abs(di) + std::abs(dj)
                                           : std::max(std::abs(di), std::abs(dj));
      ordered += static_cast<std::uint64_t>((a - std::abs(di)) * (b - std::abs(dj)) * d);
    }
  }
  const PathStats s = paths_of(g, GetParam());
  EXPECT_EQ(s.sum_dist, ordered / 2);
  EXPECT_EQ(s.diameter, a + b - 2);
}

TEST_P(AllPairs, StarAndCompleteGraph) {
  // Star with n leaves: n pairs at 1, C(n,2) pairs at 2: sum n + n(n-1) = n^2, D = 2.
  std::vector<Vec2> pts = test::ngon(10, 1.0);
  pts.emplace_back(0, 0);
  std::vector<std::pair<int, int>> e;
  for (int k = 0; k < 10; ++k) e.emplace_back(10, k);
  PathStats s = paths_of(graph_of(pts, e), GetParam());
  EXPECT_EQ(s.sum_dist, 100U);
  EXPECT_EQ(s.diameter, 2);
  // K_6: 15 pairs at distance 1.
  std::vector<std::pair<int, int>> k6;
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) k6.emplace_back(i, j);
  }
  s = paths_of(graph_of(test::ngon(6, 1.0), k6), GetParam());
  EXPECT_EQ(s.sum_dist, 15U);
  EXPECT_EQ(s.n_pairs, 15U);
  EXPECT_EQ(s.diameter, 1);
}

TEST_P(AllPairs, PooledOverComponentsAndEmpty) {
  // P_4 and P_3 apart: sums 10 + 4, pairs 6 + 3, D = 3; isolated node adds nothing.
  std::vector<Vec2> pts;
  for (int k = 0; k < 8; ++k) pts.emplace_back(k, 0);
  const PathStats s = paths_of(graph_of(pts, {{0, 1}, {1, 2}, {2, 3}, {4, 5}, {5, 6}}), GetParam());
  EXPECT_EQ(s.sum_dist, 14U);
  EXPECT_EQ(s.n_pairs, 9U);
  EXPECT_EQ(s.diameter, 3);
  const PathStats none = paths_of(Graph(3, {}), GetParam());
  EXPECT_EQ(none.n_pairs, 0U);
  EXPECT_EQ(none.mean_path(), 0.0);
}

TEST_P(AllPairs, AgreesWithFloydWarshallOnRandomGraphs) {
  // Sparse to dense, connected and not, sizes around the 64-source batch boundaries.
  int seed = 1;
  for (const int n : {1, 10, 63, 64, 65, 127, 128, 129, 300}) {
    for (const double mean_deg : {0.5, 1.5, 3.0, 8.0}) {
      const Graph g = test::random_graph(static_cast<std::uint64_t>(seed++), n,
                                         n > 1 ? mean_deg / (n - 1) : 0.0);
      EXPECT_EQ(paths_of(g, GetParam()), floyd_warshall(g)) << "n " << n << " deg " << mean_deg;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, AllPairs, ::testing::Values(Method::BitParallel, Method::Bfs),
                         [](const ::testing::TestParamInfo<Method>& param_info) {
                           return param_info.param == Method::BitParallel ? "BitParallel" : "Bfs";
                         });

}  // namespace
}  // namespace gn::network
