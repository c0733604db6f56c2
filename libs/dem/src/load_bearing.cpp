// Rattler removal (repeated degree cut) over the load-bearing contacts and the winding test.
#include "gn/dem/load_bearing.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "gn/core/error.hpp"

namespace gn::dem {
namespace {

/// Shift (-1, 0 or +1) that makes b - a the minimum image on a torus of the given side, for
/// coordinates in [0, side).
int image_shift(double a, double b, double side) {
  const double d = b - a;
  if (d > 0.5 * side) return -1;
  if (d < -0.5 * side) return 1;
  return 0;
}

}  // namespace

Backbone load_bearing(const PeriodicWorld& world, int min_contacts) {
  if (min_contacts < 1) usage_error("min_contacts must be positive, got {}", min_contacts);
  const Particles& p = world.particles();
  const std::size_t n = p.size();
  const double side = world.side();

  // Contacts that carry load (F_n > 0), as an adjacency list (CSR, neighbours in (i, j) order).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;
  for (const ContactRecord& c : world.contacts())
    if (c.fn > 0.0)
      bonds.emplace_back(static_cast<std::uint32_t>(c.i), static_cast<std::uint32_t>(c.j));
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const auto& [i, j] : bonds) {
    ++offset[i + 1];
    ++offset[j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) offset[k + 1] += offset[k];
  std::vector<std::uint32_t> neighbour(offset[n]);
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (const auto& [i, j] : bonds) {
      neighbour[fill[i]++] = j;
      neighbour[fill[j]++] = i;
    }
  }

  // Rattlers: grains with fewer than min_contacts load-bearing contacts, removed repeatedly
  // (removing one can leave a neighbour short of contacts).
  std::vector<int> degree(n);
  std::vector<char> removed(n, 0);
  std::vector<std::uint32_t> queue;
  for (std::size_t k = 0; k < n; ++k) {
    degree[k] = static_cast<int>(offset[k + 1] - offset[k]);
    if (degree[k] < min_contacts) {
      removed[k] = 1;
      queue.push_back(static_cast<std::uint32_t>(k));
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t k = queue[head];
    for (std::uint32_t e = offset[k]; e < offset[k + 1]; ++e) {
      const std::uint32_t m = neighbour[e];
      if (!removed[m] && --degree[m] < min_contacts) {
        removed[m] = 1;
        queue.push_back(m);
      }
    }
  }
  Backbone out;
  out.n_rattlers = static_cast<int>(queue.size());
  const std::size_t kept = n - queue.size();
  std::size_t kept_bonds = 0;
  for (const auto& [i, j] : bonds) kept_bonds += (!removed[i] && !removed[j]) ? 1 : 0;
  out.z = kept > 0 ? 2.0 * static_cast<double>(kept_bonds) / static_cast<double>(kept) : 0.0;

  // Percolation: walk each backbone cluster breadth-first, giving every grain the periodic
  // image it is reached in (integer box offsets along minimum-image bonds). A bond that
  // reaches a visited grain in another image closes a loop that winds around the torus.
  constexpr int kUnseen = 1 << 30;
  std::vector<std::array<int, 2>> image(n, {kUnseen, kUnseen});
  std::vector<std::uint32_t> frontier;
  for (std::size_t root = 0; root < n && !out.percolates; ++root) {
    if (removed[root] || image[root][0] != kUnseen) continue;
    image[root] = {0, 0};
    frontier.assign(1, static_cast<std::uint32_t>(root));
    for (std::size_t head = 0; head < frontier.size() && !out.percolates; ++head) {
      const std::uint32_t a = frontier[head];
      for (std::uint32_t e = offset[a]; e < offset[a + 1]; ++e) {
        const std::uint32_t b = neighbour[e];
        if (removed[b]) continue;
        const std::array<int, 2> reached = {image[a][0] + image_shift(p.x[a], p.x[b], side),
                                            image[a][1] + image_shift(p.y[a], p.y[b], side)};
        if (image[b][0] == kUnseen) {
          image[b] = reached;
          frontier.push_back(b);
        } else if (image[b] != reached) {
          out.percolates = true;
          break;
        }
      }
    }
  }
  return out;
}

}  // namespace gn::dem
