// The contact network as a CSR graph whose adjacency lists are sorted by edge angle.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gn/core/vec.hpp"
#include "gn/network/packing.hpp"
#include "gn/network/region.hpp"

namespace gn::network {

/// An undirected edge with the geometry and forces the analyses need.
struct Edge {
  int u = 0;
  int v = 0;
  double dx = 0.0;  ///< vector from u to v (minimum image in a periodic box)
  double dy = 0.0;
  double fn = 0.0;  ///< normal force
  double ft = 0.0;  ///< tangential force
};

/// Simple undirected graph in CSR form (STYLE §3): the half-edges of node v are the positions
/// offsets()[v] .. offsets()[v+1]-1; at each position h, neighbour(h) is the other end,
/// edge_of(h) the edge id and twin(h) the position of the reverse half-edge. Every node's
/// half-edges are sorted counter-clockwise by the angle of their edge vector (atan2 in (-pi, pi],
/// ties by edge id), which is what the planar face walk needs; filtered() keeps that order.
///
/// Nodes are numbered 0 .. n-1; grain() maps a node back to its grain index in the Packing it
/// was built from (identity for graphs built from an edge list).
class Graph {
 public:
  Graph() = default;

  /// Builds from an explicit edge list. Throws gn::UsageError on an endpoint out of range, a
  /// self-loop or a duplicate edge.
  Graph(int n_nodes, std::vector<Edge> edges, std::optional<Vec2> periodic_box = std::nullopt);

  /// The contact network of the grains of `packing` whose centres lie in `region`: one edge per
  /// grain-grain contact between two such grains (wall contacts are never edges). Validates the
  /// packing; throws gn::UsageError on a duplicate contact (run canonicalize_contacts() first) or
  /// on a contact longer than half the periodic box (ambiguous minimum image).
  static Graph from_packing(const Packing& packing, const Region& region = Region::whole());

  /// The same nodes with only the edges e for which keep[e] != 0 (angular order preserved).
  Graph filtered(std::span<const std::uint8_t> keep) const;
  /// The same as `out = filtered(keep)`, reusing the storage `out` already holds (for callers
  /// that filter many times, e.g. one threshold after another). `out` must not be *this.
  void filter_into(std::span<const std::uint8_t> keep, Graph& out) const;

  int n_nodes() const { return static_cast<int>(offsets_.size()) - 1; }
  int n_edges() const { return static_cast<int>(edges_.size()); }
  /// <k> = 2E/N (0 for an empty graph).
  double mean_degree() const;
  int degree(int v) const { return offsets_[v + 1] - offsets_[v]; }

  std::span<const int> offsets() const { return offsets_; }
  std::span<const int> neighbours() const { return neighbour_; }
  int neighbour(int h) const { return neighbour_[h]; }
  int edge_of(int h) const { return edge_of_[h]; }
  int twin(int h) const { return twin_[h]; }
  const Edge& edge(int e) const { return edges_[e]; }
  std::span<const Edge> edges() const { return edges_; }
  /// Vector along half-edge h, from its tail to neighbour(h).
  Vec2 half_edge_vector(int h) const;

  int grain(int v) const { return grain_[v]; }
  const std::optional<Vec2>& periodic_box() const { return box_; }

 private:
  Graph(int n_nodes, std::vector<Edge> edges, std::optional<Vec2> periodic_box,
        std::vector<int> grain);
  // Fills neighbour_ and twin_ from offsets_ and edge_of_ (already in final order).
  void link_half_edges();

  std::vector<int> offsets_{0};
  std::vector<int> neighbour_;
  std::vector<int> edge_of_;
  std::vector<int> twin_;
  std::vector<Edge> edges_;
  std::vector<int> grain_;
  std::optional<Vec2> box_;
  std::vector<int> scratch_;  // per-edge ints of filter_into and link_half_edges (capacity kept)
};

}  // namespace gn::network
