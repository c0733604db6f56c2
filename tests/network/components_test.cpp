// Tests of connected components, giant component and cluster counts.
#include "gn/network/components.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "test_packings.hpp"

namespace gn::network {
namespace {

using test::graph_of;

TEST(Components, CountsIsolatedNodesAndFindsTheGiant) {
  // Nodes 0-1-2 (path), 3-4 (edge), 5 and 6 isolated: 4 components, sizes 3, 2, 1, 1.
  std::vector<Vec2> p;
  for (int k = 0; k < 7; ++k) p.emplace_back(k, k % 2);
  const Graph g = graph_of(p, {{0, 1}, {1, 2}, {3, 4}});
  Components c(g);
  c.run();
  EXPECT_EQ(c.n_components(), 4);
  EXPECT_EQ(c.giant_size(), 3);
  EXPECT_EQ(c.n_components_of_size_at_least(2), 2);
  EXPECT_EQ(c.label(0), c.label(2));
  EXPECT_NE(c.label(2), c.label(3));
  EXPECT_EQ(c.sizes()[static_cast<std::size_t>(c.label(4))], 2);
  EXPECT_EQ(c.bfs_order().size(), 7U);
}

TEST(Components, EmptyGraphHasNoGiant) {
  const Graph g(0, {});
  Components c(g);
  c.run();
  EXPECT_EQ(c.n_components(), 0);
  EXPECT_EQ(c.giant_size(), 0);
}

/// Union-find with path halving: an implementation independent of the breadth-first labeller.
struct UnionFind {
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) {
    for (int v = 0; v < n; ++v) parent[static_cast<std::size_t>(v)] = v;
  }
  int find(int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      auto& p = parent[static_cast<std::size_t>(v)];
      p = parent[static_cast<std::size_t>(p)];
      v = p;
    }
    return v;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
  std::vector<int> parent;
};

TEST(Components, RandomGraphsMatchAnIndependentUnionFind) {
  // Near the percolation threshold (mean degree 0.6 to 1.6 at N = 200): many components of
  // many sizes. Two nodes share a label exactly when union-find puts them in one set (a
  // labeller that merged or split components fails), labels are numbered in order of their
  // smallest node, and the sizes, count and giant follow.
  for (const auto& [seed, prob] : {std::pair{7ULL, 0.003}, {8ULL, 0.006}, {9ULL, 0.008}}) {
    const int n = 200;
    const Graph g = test::random_graph(seed, n, prob);
    Components c(g);
    c.run();
    UnionFind uf(n);
    for (const Edge& e : g.edges()) uf.unite(e.u, e.v);
    std::map<int, int> label_of_root;  // root -> label, assigned in order of first node
    std::vector<int> sizes;
    for (int v = 0; v < n; ++v) {
      const auto [it, added] =
          label_of_root.emplace(uf.find(v), static_cast<int>(label_of_root.size()));
      if (added) sizes.push_back(0);
      ++sizes[static_cast<std::size_t>(it->second)];
      EXPECT_EQ(c.label(v), it->second) << "seed " << seed << " node " << v;
    }
    EXPECT_EQ(c.n_components(), static_cast<int>(sizes.size()));
    EXPECT_EQ(c.sizes(), sizes);
    EXPECT_EQ(c.giant_size(), *std::max_element(sizes.begin(), sizes.end()));
    EXPECT_EQ(c.n_components_of_size_at_least(2),
              std::count_if(sizes.begin(), sizes.end(), [](int s) { return s >= 2; }));
    EXPECT_GT(c.n_components_of_size_at_least(3), 2) << "seed " << seed;  // a non-trivial case
  }
}

}  // namespace
}  // namespace gn::network
