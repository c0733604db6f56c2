// CSR contact graph: construction from a packing or an edge list, angular order, filtering.
#include "gn/network/graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "gn/core/error.hpp"

namespace gn::network {

Graph::Graph(int n_nodes, std::vector<Edge> edges, std::optional<Vec2> periodic_box)
    : Graph(n_nodes, std::move(edges), periodic_box, {}) {}

Graph::Graph(int n_nodes, std::vector<Edge> edges, std::optional<Vec2> periodic_box,
             std::vector<int> grain)
    : edges_(std::move(edges)), grain_(std::move(grain)), box_(periodic_box) {
  GN_ASSERT(n_nodes >= 0);
  if (grain_.empty()) {
    grain_.resize(static_cast<std::size_t>(n_nodes));
    std::iota(grain_.begin(), grain_.end(), 0);
  }
  GN_ASSERT(static_cast<int>(grain_.size()) == n_nodes);
  offsets_.assign(static_cast<std::size_t>(n_nodes) + 1, 0);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& ed = edges_[e];
    if (ed.u < 0 || ed.u >= n_nodes || ed.v < 0 || ed.v >= n_nodes) {
      usage_error("graph: edge {} ({}, {}) has an endpoint outside 0..{}", e, ed.u, ed.v,
                  n_nodes - 1);
    }
    if (ed.u == ed.v) usage_error("graph: edge {} is a self-loop at grain {}", e, grain_[ed.u]);
    ++offsets_[ed.u + 1];
    ++offsets_[ed.v + 1];
  }
  std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());

  // Half-edges with their angle; then sort each node's range counter-clockwise.
  const std::size_t n_half = 2 * edges_.size();
  edge_of_.resize(n_half);
  std::vector<double> angle(n_half);
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& ed = edges_[e];
    const int hu = fill[ed.u]++;
    const int hv = fill[ed.v]++;
    edge_of_[hu] = static_cast<int>(e);
    edge_of_[hv] = static_cast<int>(e);
    angle[hu] = std::atan2(ed.dy, ed.dx);
    angle[hv] = std::atan2(-ed.dy, -ed.dx);
  }
  std::vector<std::pair<double, int>> buf;
  for (int v = 0; v < n_nodes; ++v) {
    buf.clear();
    for (int h = offsets_[v]; h < offsets_[v + 1]; ++h) buf.emplace_back(angle[h], edge_of_[h]);
    std::sort(buf.begin(), buf.end());
    for (int k = 0; k < static_cast<int>(buf.size()); ++k)
      edge_of_[offsets_[v] + k] = buf[k].second;
  }
  link_half_edges();

  // Duplicate edges: mark each node's neighbours with the node's stamp.
  std::vector<int> stamp(static_cast<std::size_t>(n_nodes), -1);
  for (int v = 0; v < n_nodes; ++v) {
    for (int h = offsets_[v]; h < offsets_[v + 1]; ++h) {
      const int w = neighbour_[h];
      if (stamp[w] == v) {
        usage_error("graph: duplicate contact between grains {} and {} (merge duplicates first)",
                    grain_[v], grain_[w]);
      }
      stamp[w] = v;
    }
  }
}

void Graph::link_half_edges() {
  const std::size_t n_half = edge_of_.size();
  neighbour_.resize(n_half);
  twin_.resize(n_half);
  std::vector<int>& first = scratch_;
  first.assign(edges_.size(), -1);
  for (int v = 0; v < n_nodes(); ++v) {
    for (int h = offsets_[v]; h < offsets_[v + 1]; ++h) {
      const int e = edge_of_[h];
      neighbour_[h] = edges_[e].u == v ? edges_[e].v : edges_[e].u;
      if (first[e] < 0) {
        first[e] = h;
      } else {
        twin_[h] = first[e];
        twin_[first[e]] = h;
      }
    }
  }
}

Graph Graph::from_packing(const Packing& packing, const Region& region) {
  validate(packing);
  const int n_grains = packing.size();
  std::vector<int> node_of(static_cast<std::size_t>(n_grains), -1);
  std::vector<int> grain;
  for (int g = 0; g < n_grains; ++g) {
    if (region.contains(packing.x[g], packing.y[g])) {
      node_of[g] = static_cast<int>(grain.size());
      grain.push_back(g);
    }
  }
  std::vector<Edge> edges;
  edges.reserve(packing.contacts.size());
  for (const PackingContact& c : packing.contacts) {
    if (c.j < 0 || node_of[c.i] < 0 || node_of[c.j] < 0) continue;
    if (packing.periodic_box) {
      const double reach = 2.0 * (packing.r[c.i] + packing.r[c.j]);
      if (reach > packing.periodic_box->minCoeff()) {
        usage_error(
            "graph: periodic box {} x {} is too small for the contact of grains {} and {} "
            "(minimum image ambiguous below twice the sum of radii, {})",
            packing.periodic_box->x(), packing.periodic_box->y(), c.i, c.j, reach);
      }
    }
    const Vec2 d = centre_separation(packing, c.i, c.j);
    edges.push_back({node_of[c.i], node_of[c.j], d.x(), d.y(), c.fn, c.ft});
  }
  const int n = static_cast<int>(grain.size());
  return Graph(n, std::move(edges), packing.periodic_box, std::move(grain));
}

Graph Graph::filtered(std::span<const std::uint8_t> keep) const {
  Graph g;
  filter_into(keep, g);
  return g;
}

void Graph::filter_into(std::span<const std::uint8_t> keep, Graph& g) const {
  GN_ASSERT(keep.size() == edges_.size());
  GN_ASSERT(&g != this);
  g.box_ = box_;
  g.grain_ = grain_;
  // new_id lives in g's scratch buffer (reused by link_half_edges once the ids are read), so
  // nothing is allocated once g has grown to size.
  std::vector<int>& new_id = g.scratch_;
  new_id.assign(edges_.size(), -1);
  g.edges_.clear();
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    if (keep[e] != 0) {
      new_id[e] = static_cast<int>(g.edges_.size());
      g.edges_.push_back(edges_[e]);
    }
  }
  const int n = n_nodes();
  g.offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
  g.edge_of_.clear();
  g.edge_of_.reserve(2 * g.edges_.size());
  for (int v = 0; v < n; ++v) {
    for (int h = offsets_[v]; h < offsets_[v + 1]; ++h) {
      const int e = new_id[edge_of_[h]];
      if (e >= 0) g.edge_of_.push_back(e);
    }
    g.offsets_[v + 1] = static_cast<int>(g.edge_of_.size());
  }
  g.link_half_edges();
}

double Graph::mean_degree() const { return n_nodes() == 0 ? 0.0 : 2.0 * n_edges() / n_nodes(); }

Vec2 Graph::half_edge_vector(int h) const {
  const Edge& e = edges_[edge_of_[h]];
  return neighbour_[h] == e.v ? Vec2(e.dx, e.dy) : Vec2(-e.dx, -e.dy);
}

}  // namespace gn::network
