// Seeded random initial state: disks placed without overlap in a dilute column.
#pragma once

#include <cstdint>

#include "gn/dem/particles.hpp"

namespace gn::dem {

struct DepositParams {
  int n = 512;          ///< number of grains
  double radius = 0.5;  ///< grain radius [d] (the mean radius if polydisperse)
  /// Radii uniform in [radius (1 - p), radius (1 + p)], mass proportional to area; 0: all
  /// grains of `radius` (the paper's monosized disks, drawn without touching the generator).
  double polydispersity = 0.0;
  double width = 13.39;         ///< box width [d]
  double area_fraction = 0.35;  ///< of the dilute column the grains are dropped from
  std::uint64_t seed = 1;
};

/// Random sequential placement of n disks at rest in x in [r, width - r], y >= r, with no
/// overlaps, filling a column of the given area fraction (of the mean disk area). Let it fall with
/// relax() to get the random deposit.
Particles random_column(const DepositParams& params);

}  // namespace gn::dem
