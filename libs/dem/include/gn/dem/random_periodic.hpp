// The dilute random start of a compression: bidisperse disks placed without overlap in a
// periodic square (compress).
#pragma once

#include <cstdint>

#include "gn/dem/particles.hpp"

namespace gn::dem {

/// Grains of the compressed packing: n/2 small and n/2 large disks (ratio = large/small
/// diameter; ratio 1 is monodisperse; an odd n has one more large disk). The small diameter is
/// the length unit d (mass 1; every grain has the density kUnitDensity, so a large one has
/// mass ratio^2).
struct BidisperseParams {
  int n = 1024;
  double ratio = 1.4;
  double phi_start = 0.45;  ///< packing fraction of the dilute random start
  std::uint64_t seed = 1;
};

/// A periodic packing: the grains and the side of the square box.
struct PeriodicState {
  Particles particles;
  double side = 0.0;
};

/// Random sequential placement of the grains at rest, without overlaps (minimum image), in the
/// periodic square whose side gives phi_start. Seeded and deterministic. Large grains are
/// placed first; the index order is random (small and large interleaved).
PeriodicState random_periodic(const BidisperseParams& params);

}  // namespace gn::dem
