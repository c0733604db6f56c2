// All-pairs shortest path lengths (in edges) of an unweighted graph: <l>, D and exact sums.
#pragma once

#include <cstdint>

#include "gn/network/graph.hpp"

namespace gn::network {

/// Exact all-pairs distance statistics, pooled over components: every unordered pair {s, t}
/// of distinct nodes joined by a path counts once.
struct PathStats {
  std::uint64_t sum_dist = 0;  ///< sum of d(s, t) over connected unordered pairs
  std::uint64_t n_pairs = 0;   ///< number of connected unordered pairs
  int diameter = 0;            ///< largest d(s, t); 0 when there is no pair
  /// <l> = sum_dist / n_pairs; 0 when there is no connected pair.
  double mean_path() const {
    return n_pairs == 0 ? 0.0 : static_cast<double>(sum_dist) / static_cast<double>(n_pairs);
  }
  bool operator==(const PathStats&) const = default;
};

/// Breadth-first search from every node.
///
/// Method::BitParallel (default) runs 128 searches at once: each node holds 128 bits of
/// "seen" sources and 128 of "frontier" sources, and a level pushes the frontier bits along the
/// edges (multi-source BFS, Then et al., VLDB 2014). The sources of a batch form a compact
/// breadth-first ball, so they are close and their frontiers overlap, which is where the
/// speed comes from (~8x over one BFS per source on a 512-grain packing). Method::Bfs is the
/// textbook one-source-at-a-time version, kept as the readable reference the tests compare with.
class AllPairsShortestPaths {
 public:
  enum class Method { BitParallel, Bfs };

  explicit AllPairsShortestPaths(const Graph& graph, Method method = Method::BitParallel)
      : graph_(graph), method_(method) {}
  AllPairsShortestPaths(const Graph&&, Method = Method::BitParallel) = delete;  // no temporaries
  void run();
  const PathStats& result() const { return stats_; }

 private:
  void run_bit_parallel();
  void run_bfs();

  const Graph& graph_;
  Method method_;
  PathStats stats_;
};

}  // namespace gn::network
