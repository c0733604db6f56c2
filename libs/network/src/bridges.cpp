// Iterative Tarjan bridge finding over the CSR adjacency.
#include "gn/network/bridges.hpp"

#include <algorithm>

namespace gn::network {

void Bridges::run() {
  const int n = graph_.n_nodes();
  const auto off = graph_.offsets();
  is_bridge_.assign(static_cast<std::size_t>(graph_.n_edges()), 0);
  n_bridges_ = 0;
  // Per-thread buffers, reused from call to call (one call per f* threshold in a sweep).
  thread_local std::vector<int> tin;
  thread_local std::vector<int> low;
  thread_local std::vector<int> next_h;  // next half-edge to explore per node
  thread_local std::vector<int> parent_edge;
  thread_local std::vector<int> stack;
  tin.assign(static_cast<std::size_t>(n), -1);
  low.assign(static_cast<std::size_t>(n), 0);
  next_h.assign(off.begin(), off.end() - 1);
  parent_edge.assign(static_cast<std::size_t>(n), -1);
  stack.clear();
  int timer = 0;
  for (int root = 0; root < n; ++root) {
    if (tin[root] >= 0) continue;
    tin[root] = low[root] = timer++;
    stack.push_back(root);
    while (!stack.empty()) {
      const int v = stack.back();
      if (next_h[v] < off[v + 1]) {
        const int h = next_h[v]++;
        const int e = graph_.edge_of(h);
        if (e == parent_edge[v]) continue;
        const int w = graph_.neighbour(h);
        if (tin[w] >= 0) {
          low[v] = std::min(low[v], tin[w]);
        } else {
          tin[w] = low[w] = timer++;
          parent_edge[w] = e;
          stack.push_back(w);
        }
      } else {
        stack.pop_back();
        if (!stack.empty()) {
          const int p = stack.back();
          low[p] = std::min(low[p], low[v]);
          if (low[v] > tin[p]) {
            is_bridge_[parent_edge[v]] = 1;
            ++n_bridges_;
          }
        }
      }
    }
  }
}

std::vector<std::uint8_t> Bridges::cycle_edges() const {
  std::vector<std::uint8_t> keep(is_bridge_.size());
  std::transform(is_bridge_.begin(), is_bridge_.end(), keep.begin(),
                 [](std::uint8_t b) { return static_cast<std::uint8_t>(b == 0 ? 1 : 0); });
  return keep;
}

}  // namespace gn::network
