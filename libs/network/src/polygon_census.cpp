// Polygon census: counts and mean F_n by size class and by exact size.
#include "gn/network/polygon_census.hpp"

#include "gn/core/error.hpp"

namespace gn::network {

void PolygonCensus::run() {
  counts_ = {};
  std::array<double, PolygonCounts::kClasses> class_sum{};
  std::map<int, double> size_sum;
  for (const Polygon& p : polygons_) {
    GN_ASSERT(p.size >= 3);  // a simple graph without bridges has no smaller face
    const int c = PolygonCounts::class_of(p.size);
    ++counts_.by_class[c].count;
    class_sum[c] += p.mean_fn;
    ++counts_.by_size[p.size].count;
    size_sum[p.size] += p.mean_fn;
    ++counts_.total;
  }
  for (int c = 0; c < PolygonCounts::kClasses; ++c) {
    PolygonSizeStat& s = counts_.by_class[c];
    if (s.count > 0) s.mean_fn = class_sum[c] / s.count;
  }
  for (auto& [size, s] : counts_.by_size) s.mean_fn = size_sum[size] / s.count;
}

}  // namespace gn::network
