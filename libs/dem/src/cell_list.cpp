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

/// A run of consecutive cells [first, last] of a row: their members are one contiguous range
/// of CellBins::members.
struct CellRun {
  std::size_t first, last;
};

/// The pairs i < j within reach found by scanning, for each i, the runs of cells that
/// `neighbour_cells(cx, cy, out)` lists (each cell at most once), sorted by (i, j).
template <typename NeighbourCells, typename Separation>
std::vector<IndexPair> pairs_in_bins(const Particles& p, double skin, const CellBins& bins,
                                     const NeighbourCells& neighbour_cells,
                                     const Separation& separation) {
  const auto n = static_cast<std::uint32_t>(p.size());
  std::vector<IndexPair> pairs;
  pairs.reserve(4 * static_cast<std::size_t>(n));
  // Every candidate is written and kept only if it is a partner (j > i, within reach): no
  // branch on the two tests, which come out either way about as often as not and cost more
  // mispredicted than the tests themselves. A grain has at most n candidates (itself included:
  // each cell is scanned once), so a write never passes partner[n - 1].
  std::vector<std::uint32_t> partners(n);
  std::uint32_t* const partner = partners.data();
  CellRun runs[9];
  for (std::uint32_t i = 0; i < n; ++i) {
    std::size_t found = 0;
    const auto home = static_cast<int>(bins.cell_of[i]);
    const int count = neighbour_cells(home % bins.nx, home / bins.nx, runs);
    for (int q = 0; q < count; ++q) {
      const std::uint32_t end = bins.start[runs[q].last + 1];
      for (std::uint32_t m = bins.start[runs[q].first]; m < end; ++m) {
        const std::uint32_t j = bins.members[m];
        partner[found] = j;
        found += static_cast<std::size_t>(j > i) &
                 static_cast<std::size_t>(within(p, i, j, skin, separation));
      }
    }
    std::sort(partner, partner + found);
    for (std::size_t k = 0; k < found; ++k) pairs.emplace_back(i, partner[k]);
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
  // The 3x3 block around the home cell, clipped at the edges of the grid: one run per row.
  const auto neighbours = [nx, ny](int cx, int cy, CellRun* out) {
    int count = 0;
    const int gx0 = std::max(0, cx - 1), gx1 = std::min(nx - 1, cx + 1);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy)
      out[count++] = {static_cast<std::size_t>(gy * nx + gx0),
                      static_cast<std::size_t>(gy * nx + gx1)};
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
  const auto neighbours = [nc](int cx, int cy, CellRun* out) {
    int count = 0;
    for (int oy = -1; oy <= 1; ++oy) {
      const auto row = static_cast<std::size_t>(((cy + oy + nc) % nc) * nc);
      if (cx >= 1 && cx + 1 < nc) {  // the three cells of the row are consecutive: one run
        out[count++] = {row + static_cast<std::size_t>(cx - 1),
                        row + static_cast<std::size_t>(cx + 1)};
        continue;
      }
      for (int ox = -1; ox <= 1; ++ox) {
        const std::size_t c = row + static_cast<std::size_t>((cx + ox + nc) % nc);
        out[count++] = {c, c};
      }
    }
    return count;
  };
  return pairs_in_bins(p, skin, bins, neighbours, image);
}

std::vector<IndexPair> periodic_brute_force_pairs(const Particles& p, double side, double skin) {
  GN_ASSERT(p.size() < 2 || side > 2.0 * (2.0 * *std::max_element(p.r.begin(), p.r.end()) + skin));
  return all_pairs_within(p, skin, detail::MinimumImage(side));
}

}  // namespace gn::dem
