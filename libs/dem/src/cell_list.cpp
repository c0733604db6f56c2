// Cell-list neighbour search (counting sort of centres into cells), open and periodic, and the
// brute-force references.
#include "gn/dem/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "gn/core/error.hpp"
#include "separation.hpp"

namespace gn::dem {
namespace {

template <typename Separation>
bool within(const Particles& p, std::uint32_t i, std::uint32_t j, double skin,
            const Separation& separation) {
  double dx = p.x[i] - p.x[j];
  double dy = p.y[i] - p.y[j];
  separation(dx, dy);
  const double reach = p.r[i] + p.r[j] + skin;
  return dx * dx + dy * dy < reach * reach;
}

/// Centres binned into an nx by ny grid by a counting sort: the members of cell c are
/// members[start[c] .. start[c + 1]), in index order.
struct CellBins {
  int nx, ny;
  std::vector<std::uint32_t> cell_of, start, members;

  CellBins(int cells_x, int cells_y, std::vector<std::uint32_t> cell_of_particle)
      : nx(cells_x), ny(cells_y), cell_of(std::move(cell_of_particle)) {
    const auto n = static_cast<std::uint32_t>(cell_of.size());
    start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    for (std::uint32_t k = 0; k < n; ++k) ++start[cell_of[k] + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    members.resize(n);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t k = 0; k < n; ++k) members[fill[cell_of[k]]++] = k;
  }
};

/// The pairs i < j within reach found by scanning, for each i, the cells that
/// `neighbour_cells(cx, cy, out)` lists (each at most once), sorted by (i, j).
template <typename NeighbourCells, typename Separation>
std::vector<IndexPair> pairs_in_bins(const Particles& p, double skin, const CellBins& bins,
                                     const NeighbourCells& neighbour_cells,
                                     const Separation& separation) {
  const auto n = static_cast<std::uint32_t>(p.size());
  std::vector<IndexPair> pairs;
  pairs.reserve(4 * static_cast<std::size_t>(n));
  std::vector<std::uint32_t> partners;
  std::size_t cells[9];
  for (std::uint32_t i = 0; i < n; ++i) {
    partners.clear();
    const auto home = static_cast<int>(bins.cell_of[i]);
    const int count = neighbour_cells(home % bins.nx, home / bins.nx, cells);
    for (int q = 0; q < count; ++q) {
      for (std::uint32_t m = bins.start[cells[q]]; m < bins.start[cells[q] + 1]; ++m) {
        const std::uint32_t j = bins.members[m];
        if (j > i && within(p, i, j, skin, separation)) partners.push_back(j);
      }
    }
    std::sort(partners.begin(), partners.end());
    for (const auto j : partners) pairs.emplace_back(i, j);
  }
  return pairs;
}

template <typename Separation>
std::vector<IndexPair> all_pairs_within(const Particles& p, double skin,
                                        const Separation& separation) {
  std::vector<IndexPair> pairs;
  const auto n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (within(p, i, j, skin, separation)) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace

std::vector<IndexPair> cell_list_pairs(const Particles& p, double skin) {
  const auto n = static_cast<std::uint32_t>(p.size());
  if (n < 2) return {};
  const auto [xmin_it, xmax_it] = std::minmax_element(p.x.begin(), p.x.end());
  const auto [ymin_it, ymax_it] = std::minmax_element(p.y.begin(), p.y.end());
  const double rmax = *std::max_element(p.r.begin(), p.r.end());
  const double cell = 2.0 * rmax + skin;
  const double x0 = *xmin_it, y0 = *ymin_it;
  // Cap the grid so that a few particles flung far away cannot make it huge; the search
  // stays exact because every cell is at least `cell` wide.
  const auto cells_along = [cell](double extent) {
    return static_cast<int>(std::clamp(std::floor(extent / cell), 1.0, 4096.0));
  };
  const int nx = cells_along(*xmax_it - x0);
  const int ny = cells_along(*ymax_it - y0);
  const double wx = std::max(cell, (*xmax_it - x0) / nx);
  const double wy = std::max(cell, (*ymax_it - y0) / ny);
  std::vector<std::uint32_t> cell_of(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const int cx = std::min(nx - 1, static_cast<int>((p.x[k] - x0) / wx));
    const int cy = std::min(ny - 1, static_cast<int>((p.y[k] - y0) / wy));
    cell_of[k] = static_cast<std::uint32_t>(cy * nx + cx);
  }
  const CellBins bins(nx, ny, std::move(cell_of));
  // The 3x3 block around the home cell, clipped at the edges of the grid.
  const auto neighbours = [nx, ny](int cx, int cy, std::size_t* out) {
    int count = 0;
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy)
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx)
        out[count++] = static_cast<std::size_t>(gy * nx + gx);
    return count;
  };
  return pairs_in_bins(p, skin, bins, neighbours, detail::PlainSeparation{});
}

std::vector<IndexPair> brute_force_pairs(const Particles& p, double skin) {
  return all_pairs_within(p, skin, detail::PlainSeparation{});
}

std::vector<IndexPair> periodic_cell_list_pairs(const Particles& p, double side, double skin) {
  const auto n = static_cast<std::uint32_t>(p.size());
  if (n < 2) return {};
  const double rmax = *std::max_element(p.r.begin(), p.r.end());
  GN_ASSERT(side > 2.0 * (2.0 * rmax + skin));
  const detail::MinimumImage image(side);
  // Cells at least 2 R_max + skin wide spanning the box. With 3 or fewer per side the 3x3
  // block around a cell would cover the whole box (or meet a cell twice): test every pair.
  const int nc = static_cast<int>(std::min(std::floor(side / (2.0 * rmax + skin)), 4096.0));
  if (nc <= 3) return all_pairs_within(p, skin, image);
  const double w = side / nc;
  std::vector<std::uint32_t> cell_of(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    GN_ASSERT(p.x[k] >= 0.0 && p.x[k] < side && p.y[k] >= 0.0 && p.y[k] < side);
    const int cx = std::min(nc - 1, static_cast<int>(p.x[k] / w));
    const int cy = std::min(nc - 1, static_cast<int>(p.y[k] / w));
    cell_of[k] = static_cast<std::uint32_t>(cy * nc + cx);
  }
  const CellBins bins(nc, nc, std::move(cell_of));
  // The 3x3 block around the home cell, wrapped around the edges (9 distinct cells: nc >= 4).
  const auto neighbours = [nc](int cx, int cy, std::size_t* out) {
    int count = 0;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox)
        out[count++] = static_cast<std::size_t>(((cy + oy + nc) % nc) * nc + (cx + ox + nc) % nc);
    return count;
  };
  return pairs_in_bins(p, skin, bins, neighbours, image);
}

std::vector<IndexPair> periodic_brute_force_pairs(const Particles& p, double side, double skin) {
  GN_ASSERT(p.size() < 2 || side > 2.0 * (2.0 * *std::max_element(p.r.begin(), p.r.end()) + skin));
  return all_pairs_within(p, skin, detail::MinimumImage(side));
}

}  // namespace gn::dem
