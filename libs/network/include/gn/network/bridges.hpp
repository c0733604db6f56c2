// Bridges: edges that lie on no cycle (dangling chains, filaments, links between loops).
#pragma once

#include <cstdint>
#include <vector>

#include "gn/network/graph.hpp"

namespace gn::network {

/// Finds the bridges with Tarjan's low-link rule (edge (p, v) of the DFS tree is a bridge iff
/// no back edge from v's subtree reaches p or above), iteratively with an explicit stack so that
/// a long chain cannot overflow the call stack.
class Bridges {
 public:
  explicit Bridges(const Graph& graph) : graph_(graph) {}
  explicit Bridges(const Graph&&) = delete;  // keeps a reference: no temporaries
  void run();

  /// One byte per edge: 1 if the edge is a bridge.
  const std::vector<std::uint8_t>& is_bridge() const { return is_bridge_; }
  int n_bridges() const { return n_bridges_; }
  /// One byte per edge: 1 if the edge lies on a cycle (the complement of is_bridge()).
  std::vector<std::uint8_t> cycle_edges() const;

 private:
  const Graph& graph_;
  std::vector<std::uint8_t> is_bridge_;
  int n_bridges_ = 0;
};

}  // namespace gn::network
