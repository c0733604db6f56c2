// All-pairs BFS: a bit-parallel multi-source version and a one-source reference.
#include "gn/network/shortest_paths.hpp"

#include "gn/core/error.hpp"
#include "gn/network/components.hpp"

#include <algorithm>
#include <bit>
#include <vector>

namespace gn::network {

void AllPairsShortestPaths::run() {
  stats_ = {};
  if (method_ == Method::BitParallel) {
    run_bit_parallel();
  } else {
    run_bfs();
  }
}

void AllPairsShortestPaths::run_bit_parallel() {
  constexpr int kBatch = 64;
  const int n = graph_.n_nodes();
  const auto off = graph_.offsets();
  const auto nb = graph_.neighbours();
  // Sources in breadth-first order, so that a batch is a compact patch of the packing.
  Components comp(graph_);
  comp.run();
  const std::vector<int>& order = comp.bfs_order();

  std::vector<std::uint64_t> seen(static_cast<std::size_t>(n), 0);
  std::vector<std::uint64_t> frontier(static_cast<std::size_t>(n), 0);
  std::vector<std::uint64_t> next(static_cast<std::size_t>(n), 0);
  std::vector<int> active;
  std::vector<int> touched;
  active.reserve(static_cast<std::size_t>(n));
  touched.reserve(static_cast<std::size_t>(n));
  std::uint64_t ordered_sum = 0;
  std::uint64_t ordered_pairs = 0;
  int diameter = 0;

  for (int start = 0; start < n; start += kBatch) {
    std::fill(seen.begin(), seen.end(), 0);
    active.clear();
    const int batch = std::min(kBatch, n - start);
    for (int k = 0; k < batch; ++k) {
      const int s = order[start + k];
      seen[s] = frontier[s] = std::uint64_t{1} << k;
      active.push_back(s);
    }
    for (std::uint64_t level = 1; !active.empty(); ++level) {
      touched.clear();
      for (const int v : active) {
        const std::uint64_t f = frontier[v];
        for (int h = off[v]; h < off[v + 1]; ++h) {
          const int w = nb[h];
          const std::uint64_t add = f & ~seen[w];
          if (add != 0) {
            if (next[w] == 0) touched.push_back(w);
            next[w] |= add;
          }
        }
      }
      for (const int v : active) frontier[v] = 0;
      for (const int w : touched) {
        const std::uint64_t fresh = next[w];
        next[w] = 0;
        seen[w] |= fresh;
        frontier[w] = fresh;
        const auto count = static_cast<std::uint64_t>(std::popcount(fresh));
        ordered_sum += level * count;
        ordered_pairs += count;
      }
      if (!touched.empty()) diameter = std::max(diameter, static_cast<int>(level));
      active.swap(touched);
    }
  }
  // Every unordered pair was reached once from each end.
  GN_ASSERT(ordered_sum % 2 == 0 && ordered_pairs % 2 == 0);
  stats_ = {ordered_sum / 2, ordered_pairs / 2, diameter};
}

void AllPairsShortestPaths::run_bfs() {
  const int n = graph_.n_nodes();
  const auto off = graph_.offsets();
  const auto nb = graph_.neighbours();
  std::vector<int> dist(static_cast<std::size_t>(n), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(n));
  std::uint64_t ordered_sum = 0;
  std::uint64_t ordered_pairs = 0;
  int diameter = 0;
  for (int s = 0; s < n; ++s) {
    queue.clear();
    queue.push_back(s);
    dist[s] = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      for (int h = off[v]; h < off[v + 1]; ++h) {
        const int w = nb[h];
        if (dist[w] < 0) {
          dist[w] = dist[v] + 1;
          queue.push_back(w);
          ordered_sum += static_cast<std::uint64_t>(dist[w]);
          diameter = std::max(diameter, dist[w]);
        }
      }
    }
    ordered_pairs += queue.size() - 1;
    for (const int v : queue) dist[v] = -1;
  }
  GN_ASSERT(ordered_sum % 2 == 0 && ordered_pairs % 2 == 0);
  stats_ = {ordered_sum / 2, ordered_pairs / 2, diameter};
}

}  // namespace gn::network
