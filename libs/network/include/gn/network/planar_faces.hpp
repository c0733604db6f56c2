// Polygons of the contact network: bounded faces of its straight-line embedding.
#pragma once

#include <span>
#include <vector>

#include "gn/network/graph.hpp"

namespace gn::network {

/// One bounded face.
struct Polygon {
  int size = 0;          ///< edges of the boundary walk (= nodes visited, with repeats)
  double area = 0.0;     ///< signed area, > 0 (the walk is counter-clockwise)
  double mean_fn = 0.0;  ///< mean F_n over the edges of the boundary walk
};

/// Faces of the embedding given by the node positions (plane) or minimum-image edge vectors
/// (torus).
///
/// Method: remove the bridges; walk every half-edge once, continuing from half-edge u->v with
/// the half-edge of v that comes just before v->u in counter-clockwise order. Bounded faces are
/// then traversed counter-clockwise (positive signed area) and the outer face of each connected
/// component clockwise (negative area): the outer face is recognised by that sign, never by its
/// size. A face's size is the length of its walk, so a triangle hanging inside a hexagon from one
/// vertex makes the surrounding face a 9-gon. A walk whose summed edge vectors are not zero (by
/// more than half a box side) winds around the periodic box and is not a polygon.
///
/// Euler check, per connected component of the bridge-free graph with at least one edge
/// (V_c vertices, E_c edges, W_c walks, chi_c = V_c - E_c + W_c):
///   plane:  chi_c = 2 and exactly one walk has area <= 0 (so the component has
///           E_c - V_c + 1 polygons; summed, polygons = E - V' + C' with V', C' the
///           non-isolated vertices and the components with an edge);
///   torus:  as in the plane for a component that does not wrap; or chi_c = 2 with no
///           outer walk and exactly two winding walks (a band around the box); or chi_c = 0
///           with no outer and no winding walk (a component that wraps both ways; then every
///           face is a polygon, E_c - V_c of them).
/// Anything else (typically crossing edges from large overlaps) throws gn::RuntimeError naming
/// a grain of the component; nothing is silently counted.
class PlanarFaces {
 public:
  explicit PlanarFaces(const Graph& graph) : graph_(graph) {}
  explicit PlanarFaces(const Graph&&) = delete;  // keeps a reference: no temporaries
  void run();

  const std::vector<Polygon>& polygons() const { return polygons_; }
  /// Nodes of polygon k in walk order (node ids of the input graph).
  std::span<const int> polygon_nodes(std::size_t k) const;

  int n_bridges() const { return n_bridges_; }
  /// Of the bridge-free graph: edges, non-isolated vertices, components with an edge.
  int reduced_edges() const { return reduced_edges_; }
  int reduced_vertices() const { return reduced_vertices_; }
  int reduced_components() const { return reduced_components_; }
  /// Face walks in all, outer faces dropped, winding walks dropped.
  int n_walks() const { return n_walks_; }
  int n_outer() const { return n_outer_; }
  int n_winding() const { return n_winding_; }

 private:
  const Graph& graph_;
  std::vector<Polygon> polygons_;
  std::vector<int> node_offsets_{0};
  std::vector<int> nodes_;
  int n_bridges_ = 0;
  int reduced_edges_ = 0;
  int reduced_vertices_ = 0;
  int reduced_components_ = 0;
  int n_walks_ = 0;
  int n_outer_ = 0;
  int n_winding_ = 0;
};

}  // namespace gn::network
