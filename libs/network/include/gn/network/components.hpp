// Connected components of a graph, with the giant component and cluster counts.
#pragma once

#include <vector>

#include "gn/network/graph.hpp"

namespace gn::network {

/// Connected components (breadth-first labelling). Isolated nodes are components of size 1.
class Components {
 public:
  explicit Components(const Graph& graph) : graph_(graph) {}
  explicit Components(const Graph&&) = delete;  // keeps a reference: no temporaries
  void run();

  /// Number of components, isolated nodes included.
  int n_components() const { return static_cast<int>(sizes_.size()); }
  /// Number of components with at least `min_size` nodes.
  int n_components_of_size_at_least(int min_size) const;
  /// Nodes in the largest component (0 for an empty graph).
  int giant_size() const { return giant_size_; }
  /// Component label of node v, 0 .. n_components()-1, in order of the smallest node.
  int label(int v) const { return label_[v]; }
  const std::vector<int>& labels() const { return label_; }
  /// Nodes per component, indexed by label.
  const std::vector<int>& sizes() const { return sizes_; }
  /// All nodes, component by component, each in breadth-first order from its smallest node.
  const std::vector<int>& bfs_order() const { return order_; }

 private:
  const Graph& graph_;
  std::vector<int> label_;
  std::vector<int> sizes_;
  std::vector<int> order_;
  int giant_size_ = 0;
};

}  // namespace gn::network
