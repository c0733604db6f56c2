// Cell-list neighbour search (counting sort of centres into cells) and the brute-force reference.
#include "gn/dem/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace gn::dem {
namespace {

bool within(const Particles& p, std::uint32_t i, std::uint32_t j, double skin) {
  const double dx = p.x[i] - p.x[j];
  const double dy = p.y[i] - p.y[j];
  const double reach = p.r[i] + p.r[j] + skin;
  return dx * dx + dy * dy < reach * reach;
}

}  // namespace

std::vector<IndexPair> cell_list_pairs(const Particles& p, double skin) {
  const auto n = static_cast<std::uint32_t>(p.size());
  std::vector<IndexPair> pairs;
  if (n < 2) return pairs;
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
  const auto cell_x = [&](std::uint32_t k) {
    return std::min(nx - 1, static_cast<int>((p.x[k] - x0) / wx));
  };
  const auto cell_y = [&](std::uint32_t k) {
    return std::min(ny - 1, static_cast<int>((p.y[k] - y0) / wy));
  };

  std::vector<std::uint32_t> start(static_cast<std::size_t>(nx) * ny + 1, 0);
  std::vector<std::uint32_t> cell_of(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    cell_of[k] = static_cast<std::uint32_t>(cell_y(k) * nx + cell_x(k));
    ++start[cell_of[k] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::uint32_t> members(n);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t k = 0; k < n; ++k) members[fill[cell_of[k]]++] = k;
  }

  pairs.reserve(4 * static_cast<std::size_t>(n));
  std::vector<std::uint32_t> partners;
  for (std::uint32_t i = 0; i < n; ++i) {
    partners.clear();
    const int cx = cell_x(i), cy = cell_y(i);
    for (int gy = std::max(0, cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy) {
      for (int gx = std::max(0, cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx) {
        const auto c = static_cast<std::size_t>(gy * nx + gx);
        for (std::uint32_t m = start[c]; m < start[c + 1]; ++m) {
          const std::uint32_t j = members[m];
          if (j > i && within(p, i, j, skin)) partners.push_back(j);
        }
      }
    }
    std::sort(partners.begin(), partners.end());
    for (const auto j : partners) pairs.emplace_back(i, j);
  }
  return pairs;
}

std::vector<IndexPair> brute_force_pairs(const Particles& p, double skin) {
  std::vector<IndexPair> pairs;
  const auto n = static_cast<std::uint32_t>(p.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (within(p, i, j, skin)) pairs.emplace_back(i, j);
  return pairs;
}

}  // namespace gn::dem
