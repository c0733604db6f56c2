// Cell-list search for the grains within cutoff (r_i + r_j) of each grain, open or periodic box.
#include "gn/network/near_neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "gn/core/error.hpp"

namespace gn::network {
namespace {

constexpr int kMaxCellsPerSide = 1024;

/// One axis of the cell grid: `cells` cells of width `width` from `origin`, wrapped around when
/// the box is periodic along it (the box side is then cells * width).
struct Axis {
  double origin = 0.0;
  double width = 1.0;
  int cells = 1;
  bool wraps = false;

  static int cells_for(double length, double side) {
    return static_cast<int>(std::clamp(std::floor(length / side), 1.0, double{kMaxCellsPerSide}));
  }
  /// Open: spans the centres lo .. hi with cells at least `side` wide.
  static Axis open(double lo, double hi, double side) {
    Axis a;
    a.origin = lo;
    a.cells = cells_for(hi - lo, side);
    a.width = std::max(side, (hi - lo) / a.cells);
    return a;
  }
  /// Periodic with period `length`: cells at least `side` wide (one cell if the box is narrower).
  static Axis periodic(double length, double side) {
    Axis a;
    a.cells = cells_for(length, side);
    a.width = length / a.cells;
    a.wraps = true;
    return a;
  }

  int cell_of(double v) const {
    double u = (v - origin) / width;
    if (wraps) u -= cells * std::floor(u / cells);  // into [0, cells): the box's image
    return std::clamp(static_cast<int>(u), 0, cells - 1);
  }

  /// The cells c - 1, c, c + 1 that exist (open) or wrapped (periodic), each once: with fewer
  /// than three cells a wrapped block would meet a cell twice. Returns how many.
  int block(int c, std::array<int, 3>& out) const {
    int count = 0;
    for (int v = c - 1; v <= c + 1; ++v) {
      const int w = wraps ? (v + cells) % cells : v;
      if (w < 0 || w >= cells) continue;
      if (std::find(out.begin(), out.begin() + count, w) == out.begin() + count) out[count++] = w;
    }
    return count;
  }
};

}  // namespace

NearNeighbours near_neighbours(const Packing& p, double cutoff) {
  GN_ASSERT(cutoff > 0.0);
  const int n = p.size();
  NearNeighbours out;
  if (n == 0) return out;
  const double side = cutoff * 2.0 * *std::max_element(p.r.begin(), p.r.end());
  Axis ax, ay;
  if (p.periodic_box) {
    ax = Axis::periodic(p.periodic_box->x(), side);
    ay = Axis::periodic(p.periodic_box->y(), side);
  } else {
    const auto [x_lo, x_hi] = std::minmax_element(p.x.begin(), p.x.end());
    const auto [y_lo, y_hi] = std::minmax_element(p.y.begin(), p.y.end());
    ax = Axis::open(*x_lo, *x_hi, side);
    ay = Axis::open(*y_lo, *y_hi, side);
  }

  // The grains by cell (row-major), in index order within a cell: the members of cell c are
  // members[first[c] .. first[c + 1]).
  std::vector<int> home(n), first(static_cast<std::size_t>(ax.cells) * ay.cells + 1, 0);
  for (int k = 0; k < n; ++k) {
    home[k] = ay.cell_of(p.y[k]) * ax.cells + ax.cell_of(p.x[k]);
    ++first[home[k] + 1];
  }
  std::partial_sum(first.begin(), first.end(), first.begin());
  std::vector<int> members(n), filled(first.begin(), first.end() - 1);
  for (int k = 0; k < n; ++k) members[filled[home[k]]++] = k;

  out.offsets.reserve(n + 1);
  out.neighbours.reserve(6 * static_cast<std::size_t>(n));
  std::array<int, 3> columns{}, rows{};
  for (int i = 0; i < n; ++i) {
    const std::size_t start = out.neighbours.size();
    const int n_columns = ax.block(home[i] % ax.cells, columns);
    const int n_rows = ay.block(home[i] / ax.cells, rows);
    for (int r = 0; r < n_rows; ++r) {
      for (int c = 0; c < n_columns; ++c) {
        const int cell = rows[r] * ax.cells + columns[c];
        for (int m = first[cell]; m < first[cell + 1]; ++m) {
          const int j = members[m];
          const double reach = cutoff * (p.r[i] + p.r[j]);
          if (j != i && centre_separation(p, i, j).squaredNorm() < reach * reach)
            out.neighbours.push_back(j);
        }
      }
    }
    std::sort(out.neighbours.begin() + static_cast<std::ptrdiff_t>(start), out.neighbours.end());
    out.offsets.push_back(static_cast<int>(out.neighbours.size()));
  }
  return out;
}

}  // namespace gn::network
