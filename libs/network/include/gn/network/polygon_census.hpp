// Polygon counts by size and the mean normal force per polygon size.
#pragma once

#include <array>
#include <map>
#include <span>

#include "gn/network/planar_faces.hpp"

namespace gn::network {

/// Count and mean force of the polygons of one size (or one size class).
struct PolygonSizeStat {
  int count = 0;
  /// Mean over the polygons of their mean F_n (each polygon: mean over its edges); 0 if count = 0.
  double mean_fn = 0.0;
};

/// The census: size classes 3, 4, 5, 6, 7 and 8+ (the paper's), plus every exact size.
struct PolygonCounts {
  static constexpr int kClasses = 6;
  /// Class index of a polygon size: 3 -> 0, ..., 7 -> 4, 8 and more -> 5.
  static int class_of(int size) { return (size >= 8 ? 8 : size) - 3; }

  std::array<PolygonSizeStat, kClasses> by_class{};
  std::map<int, PolygonSizeStat> by_size;  ///< exact sizes present
  int total = 0;

  /// Stat of the class holding `size` (8 means 8+).
  const PolygonSizeStat& of_class(int size) const { return by_class[class_of(size)]; }
};

/// Builds the census of a list of polygons.
class PolygonCensus {
 public:
  explicit PolygonCensus(std::span<const Polygon> polygons) : polygons_(polygons) {}
  void run();
  const PolygonCounts& result() const { return counts_; }

 private:
  std::span<const Polygon> polygons_;
  PolygonCounts counts_;
};

}  // namespace gn::network
