// An imported packing (gn::network::ImportedFrame) as the rows of a stored snapshot.
#pragma once

#include <cstdint>

#include "gn/network/packing_import.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::netan {

/// The snapshot `seq` of import run `run_id`. Coordinates (centres and contact points) are
/// shifted so that the box starts at x = 0, y = 0, as in tapsim's walled box (floor at y = 0)
/// and compress's periodic box (then wrapped into [0, L)). phi is measured as the tool of the
/// same geometry measures it: the slab of height H/2 at the centre of mass of a walled bed, the
/// whole cell of a periodic box. gamma is the file's `gamma` (extxyz comment), else 0; steps the
/// LAMMPS timestep. Throws gn::UsageError on an empty frame or a wall id the store does not
/// know (j < -3).
store::Snapshot snapshot_from_frame(const network::ImportedFrame& frame, std::int64_t run_id,
                                    std::int64_t seq);

}  // namespace gn::netan
