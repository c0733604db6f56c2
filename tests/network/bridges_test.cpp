// Tests of bridge finding: hand-made graphs, a brute-force check, and a very long chain.
#include "gn/network/bridges.hpp"

#include <gtest/gtest.h>

#include "gn/network/components.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::cycle_edges;
using test::graph_of;

std::vector<std::uint8_t> bridges_of(const Graph& g) {
  Bridges b(g);
  b.run();
  return b.is_bridge();
}

TEST(Bridges, PathIsAllBridgesCycleHasNone) {
  std::vector<Vec2> pts = test::ngon(5, 1.0);
  const Graph cycle = graph_of(pts, cycle_edges(0, 5));
  Bridges bc(cycle);
  bc.run();
  EXPECT_EQ(bc.n_bridges(), 0);
  const Graph path = graph_of(pts, {{0, 1}, {1, 2}, {2, 3}, {3, 4}});
  Bridges bp(path);
  bp.run();
  EXPECT_EQ(bp.n_bridges(), 4);
}

TEST(Bridges, BridgeBetweenTwoLoopsAndDanglingChain) {
  // Squares (edges 0-7) joined by edge 8 (bridge), chain edges 9, 10 dangling (bridges).
  const std::vector<std::uint8_t> expected = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1};
  EXPECT_EQ(bridges_of(test::two_squares_bridge_and_chain()), expected);
}

TEST(Bridges, CutVertexIsNotABridge) {
  // Bow tie: no bridge although the shared vertex is a cut vertex.
  const Graph g = test::bow_tie();
  Bridges b(g);
  b.run();
  EXPECT_EQ(b.n_bridges(), 0);
}

TEST(Bridges, AgreeWithBruteForceRemoval) {
  // An edge is a bridge iff deleting it increases the number of components.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Graph g = test::random_graph(seed, 60, 2.2 / 59.0);
    Components c0(g);
    c0.run();
    const std::vector<std::uint8_t> b = bridges_of(g);
    for (int e = 0; e < g.n_edges(); ++e) {
      std::vector<std::uint8_t> keep(static_cast<std::size_t>(g.n_edges()), 1);
      keep[e] = 0;
      const Graph h = g.filtered(keep);
      Components c1(h);
      c1.run();
      EXPECT_EQ(b[e] != 0, c1.n_components() > c0.n_components()) << "seed " << seed << " e " << e;
    }
  }
}

TEST(Bridges, LongChainDoesNotOverflowTheStack) {
  // 300000-node path closed by nothing: every edge a bridge; a recursive DFS would need
  // 300000 frames.
  const int n = 300000;
  std::vector<Edge> e;
  for (int k = 0; k + 1 < n; ++k) e.push_back({k, k + 1, 1.0, 0.0, 1.0, 0.0});
  const Graph g(n, std::move(e));
  Bridges b(g);
  b.run();
  EXPECT_EQ(b.n_bridges(), n - 1);
}

}  // namespace
}  // namespace gn::network
