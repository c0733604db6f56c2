// Face walk over angle-sorted half-edges, outer-face and winding detection, Euler check.
#include "gn/network/planar_faces.hpp"

#include <cmath>
#include <cstdint>

#include "gn/core/error.hpp"
#include "gn/network/bridges.hpp"
#include "gn/network/components.hpp"

namespace gn::network {

namespace {

struct ComponentTally {
  int vertices = 0;
  int edges = 0;
  int walks = 0;
  int outer = 0;
  int winding = 0;
};

}  // namespace

void PlanarFaces::run() {
  polygons_.clear();
  node_offsets_.assign(1, 0);
  nodes_.clear();
  n_walks_ = n_outer_ = n_winding_ = 0;

  Bridges bridges(graph_);
  bridges.run();
  n_bridges_ = bridges.n_bridges();
  // The bridge-free graph, in a per-thread buffer reused from call to call (a sweep over f*
  // runs this once per threshold).
  thread_local Graph reduced;
  graph_.filter_into(bridges.cycle_edges(), reduced);
  const Graph& g = reduced;
  Components comp(g);
  comp.run();

  std::vector<ComponentTally> tally(static_cast<std::size_t>(comp.n_components()));
  for (int v = 0; v < g.n_nodes(); ++v) {
    if (g.degree(v) > 0) ++tally[comp.label(v)].vertices;
  }
  for (const Edge& e : g.edges()) ++tally[comp.label(e.u)].edges;
  reduced_edges_ = g.n_edges();
  reduced_vertices_ = 0;
  reduced_components_ = 0;
  for (const ComponentTally& t : tally) {
    reduced_vertices_ += t.vertices;
    if (t.edges > 0) ++reduced_components_;
  }

  const auto off = g.offsets();
  const std::optional<Vec2>& box = g.periodic_box();
  std::vector<std::uint8_t> visited(g.neighbours().size(), 0);
  for (int v0 = 0; v0 < g.n_nodes(); ++v0) {
    for (int h0 = off[v0]; h0 < off[v0 + 1]; ++h0) {
      if (visited[h0] != 0) continue;
      // Walk the face to the left of h0, tracking the unwrapped position for area and winding.
      const std::size_t first_node = nodes_.size();
      double px = 0.0;
      double py = 0.0;
      double area2 = 0.0;
      double fn_sum = 0.0;
      int tail = v0;
      int h = h0;
      do {
        visited[h] = 1;
        nodes_.push_back(tail);
        const Vec2 d = g.half_edge_vector(h);
        area2 += px * d.y() - py * d.x();
        px += d.x();
        py += d.y();
        fn_sum += g.edge(g.edge_of(h)).fn;
        const int head = g.neighbour(h);
        const int t = g.twin(h);
        h = t == off[head] ? off[head + 1] - 1 : t - 1;
        tail = head;
      } while (h != h0);
      const int size = static_cast<int>(nodes_.size() - first_node);
      ComponentTally& ct = tally[comp.label(v0)];
      ++ct.walks;
      ++n_walks_;
      const bool winds = box && (std::abs(px) > 0.5 * box->x() || std::abs(py) > 0.5 * box->y());
      if (winds) {
        ++ct.winding;
        ++n_winding_;
      } else if (!(area2 > 0.0)) {
        ++ct.outer;
        ++n_outer_;
      } else {
        polygons_.push_back({size, 0.5 * area2, fn_sum / size});
        node_offsets_.push_back(static_cast<int>(nodes_.size()));
        continue;
      }
      nodes_.resize(first_node);  // not a polygon: forget its nodes
    }
  }

  for (std::size_t c = 0; c < tally.size(); ++c) {
    const ComponentTally& t = tally[c];
    if (t.edges == 0) continue;
    const int chi = t.vertices - t.edges + t.walks;
    const bool island = chi == 2 && t.outer == 1 && t.winding == 0;
    const bool band = box && chi == 2 && t.outer == 0 && t.winding == 2;
    const bool wraps = box && chi == 0 && t.outer == 0 && t.winding == 0;
    if (!(island || band || wraps)) {
      int grain = -1;
      for (int v = 0; v < g.n_nodes() && grain < 0; ++v) {
        if (comp.label(v) == static_cast<int>(c)) grain = g.grain(v);
      }
      runtime_error(
          "planar faces: Euler's relation fails for the component of grain {} (V = {}, E = {}, "
          "face walks = {}, outer = {}, winding = {}; V - E + F = {}, expected 2{}); the contact "
          "edges cross, e.g. from large overlaps",
          grain, t.vertices, t.edges, t.walks, t.outer, t.winding, chi,
          box ? " or 0 on the torus" : " with one outer face");
    }
  }
}

std::span<const int> PlanarFaces::polygon_nodes(std::size_t k) const {
  GN_ASSERT(k < polygons_.size());
  return std::span<const int>(nodes_).subspan(
      static_cast<std::size_t>(node_offsets_[k]),
      static_cast<std::size_t>(node_offsets_[k + 1] - node_offsets_[k]));
}

}  // namespace gn::network
