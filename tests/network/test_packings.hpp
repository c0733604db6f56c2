// Test fixtures: lattice patches and tori, random packings, graphs from points and edges.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/core/vec.hpp"
#include "gn/network/graph.hpp"
#include "gn/network/packing.hpp"

namespace gn::network::test {

inline const double kRowHeight = std::sqrt(3.0) / 2.0;

/// Grains of radius r at `points`; a contact (with force fn = 1 + (k % 7), k the pair counter)
/// for every pair closer than `cutoff` (minimum image in `box`). O(N^2): fine for tests.
inline Packing packing_of(const std::vector<Vec2>& points, double r, double cutoff,
                          std::optional<Vec2> box = std::nullopt) {
  Packing p;
  p.periodic_box = box;
  for (const Vec2& q : points) {
    p.x.push_back(q.x());
    p.y.push_back(q.y());
    p.r.push_back(r);
  }
  int k = 0;
  for (int i = 0; i < p.size(); ++i) {
    for (int j = i + 1; j < p.size(); ++j) {
      if (centre_separation(p, i, j).norm() < cutoff) {
        p.contacts.push_back({i, j, 1.0 + (k % 7), 0.1 * (k % 3), std::nullopt});
        ++k;
      }
    }
  }
  return p;
}

/// a x b square grid, spacing 1.
inline std::vector<Vec2> square_grid(int a, int b) {
  std::vector<Vec2> pts;
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < a; ++i) pts.emplace_back(i, j);
  }
  return pts;
}

/// a x b parallelogram patch of the triangular lattice: site (i, j) at (i + j/2, j sqrt(3)/2),
/// so its neighbours are (i+-1, j), (i, j+-1), (i-1, j+1), (i+1, j-1). With wrap, x is taken
/// modulo a (for a torus of a x b sites in the box a x b sqrt(3)/2; b must be even).
inline std::vector<Vec2> triangular_grid(int a, int b, bool wrap = false) {
  std::vector<Vec2> pts;
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < a; ++i) {
      double x = i + 0.5 * j;
      if (wrap) x = std::fmod(x, static_cast<double>(a));
      pts.emplace_back(x, j * kRowHeight);
    }
  }
  return pts;
}

/// The honeycomb: the triangular patch without the sites with (i - j) % 3 == 0 (the hexagon
/// centres). Every remaining site has its three honeycomb neighbours among the remaining sites.
inline std::vector<Vec2> honeycomb_grid(int a, int b, bool wrap = false) {
  std::vector<Vec2> all = triangular_grid(a, b, wrap);
  std::vector<Vec2> pts;
  for (int j = 0; j < b; ++j) {
    for (int i = 0; i < a; ++i) {
      if (((i - j) % 3 + 3) % 3 != 0) pts.push_back(all[static_cast<std::size_t>(j * a + i)]);
    }
  }
  return pts;
}

/// Random sequential addition of disks of radius 0.5 in [0, w] x [0, h] (no overlaps), with
/// `attempts` trials. Contacts for centre distances < cutoff: with cutoff < sqrt(2) no two such
/// edges can cross (a convex quadrilateral with sides >= 1 has a diagonal >= sqrt(2)), so the
/// drawing is planar.
inline Packing random_planar_packing(std::uint64_t seed, double w, double h, int attempts,
                                     double cutoff = 1.3) {
  Rng rng(seed);
  std::vector<Vec2> pts;
  for (int t = 0; t < attempts; ++t) {
    const Vec2 q(rng.uniform(0.0, w), rng.uniform(0.0, h));
    bool free = true;
    for (const Vec2& o : pts) {
      if ((o - q).squaredNorm() < 1.0) {
        free = false;
        break;
      }
    }
    if (free) pts.push_back(q);
  }
  Packing p = packing_of(pts, 0.5, cutoff);
  for (PackingContact& c : p.contacts) c.fn = rng.uniform(0.0, 2.0);
  return p;
}

/// A graph drawn with the given vertex positions and edge list; edge k gets F_n = fn[k] if given.
inline Graph graph_of(const std::vector<Vec2>& points,
                      const std::vector<std::pair<int, int>>& edges,
                      const std::vector<double>& fn = {}) {
  std::vector<Edge> list;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto [u, v] = edges[k];
    const Vec2 d = points[static_cast<std::size_t>(v)] - points[static_cast<std::size_t>(u)];
    list.push_back({u, v, d.x(), d.y(), fn.empty() ? 1.0 : fn[k], 0.0});
  }
  return Graph(static_cast<int>(points.size()), std::move(list));
}

/// Regular n-gon of radius rad centred at c, vertices counter-clockwise from angle phase.
inline std::vector<Vec2> ngon(int n, double rad, Vec2 c = Vec2::Zero(), double phase = 0.0) {
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2.0 * std::numbers::pi * k / n;
    pts.push_back(c + rad * Vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

/// Edges of the cycle over vertices first .. first+n-1.
inline std::vector<std::pair<int, int>> cycle_edges(int first, int n) {
  std::vector<std::pair<int, int>> e;
  for (int k = 0; k < n; ++k) e.emplace_back(first + k, first + (k + 1) % n);
  return e;
}

/// Square 0-3 and square 4-7 joined by the bridge 2-4 (edge 8), with the chain 7-8-9 dangling
/// (edges 9, 10): 3 bridges, 2 squares.
inline Graph two_squares_bridge_and_chain() {
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {3, 1},
                                 {4, 1}, {4, 2}, {3, 2}, {3, 3}, {3, 4}};
  std::vector<std::pair<int, int>> e = cycle_edges(0, 4);
  for (const auto& [u, v] : cycle_edges(0, 4)) e.emplace_back(u + 4, v + 4);
  e.insert(e.end(), {{2, 4}, {7, 8}, {8, 9}});
  return graph_of(pts, e);
}

/// Two triangles sharing vertex 0 (a bow tie): 0 is a cut vertex, no edge is a bridge.
inline Graph bow_tie() {
  return graph_of({{0, 0}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}},
                  {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {3, 4}, {4, 0}});
}

/// Two grains of radius 0.5 at (x0, 5) and (x1, 5) with one contact, in an optional box.
inline Packing two_grains(double x0, double x1, std::optional<Vec2> box = std::nullopt) {
  Packing p;
  p.x = {x0, x1};
  p.y = {5.0, 5.0};
  p.r = {0.5, 0.5};
  p.contacts = {{0, 1, 1.0, 0.0, std::nullopt}};
  p.periodic_box = box;
  return p;
}

/// Random simple graph with n nodes, each pair joined with probability prob; positions random
/// (the geometry is irrelevant to distances and bridges).
inline Graph random_graph(std::uint64_t seed, int n, double prob) {
  Rng rng(seed);
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) pts.emplace_back(rng.uniform(), rng.uniform());
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (rng.uniform() < prob) edges.emplace_back(i, j);
    }
  }
  return graph_of(pts, edges);
}

}  // namespace gn::network::test
