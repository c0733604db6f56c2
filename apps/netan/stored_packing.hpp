// Stored snapshots as network packings, and the analysis regions resolved for one snapshot.
#pragma once

#include <string>
#include <string_view>

#include "gn/network/packing.hpp"
#include "gn/network/region.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::netan {

/// The paper's force slab of a tapped bed: 10 d high, centred 10 d above the floor. Stored
/// tapsim snapshots are at rest, so the floor is at y = 0; lengths are in grain diameters d.
inline constexpr double kForceSlabLo = 5.0;
inline constexpr double kForceSlabHi = 15.0;

/// A region as the user names it (`--contact-region`, `--force-region`), resolved per snapshot.
struct RegionSpec {
  enum class Kind { Whole, PhiSlab, ForceSlab, Slab };
  Kind kind = Kind::Whole;
  double y0 = 0.0, y1 = 0.0;  ///< Kind::Slab only

  /// Parses "whole", "phi-slab", "force-slab" or "Y0:Y1" (Y0 < Y1, finite); throws
  /// gn::UsageError naming `option` and the value otherwise.
  static RegionSpec parse(std::string_view text, std::string_view option);
  /// Canonical text ("whole", ..., "Y0:Y1" with doubles in shortest round-trip form).
  [[nodiscard]] std::string key() const;
  /// The region for one snapshot. Periodic snapshots (box_height set) always use the whole box:
  /// slabs relative to a floor mean nothing there.
  [[nodiscard]] network::Region resolve(const store::Snapshot& snapshot) const;
};

/// The phi slab of a tapped bed, from dem::slab_packing_fraction (its one definition, the slab
/// tapsim measures phi in): height H/2 centred at the centre of mass, H = top of the highest
/// grain above the floor (stored tapsim snapshots are at rest, floor at y = 0). Grains of one
/// density. Whole box for a snapshot without grains.
network::Region phi_slab(const store::Snapshot& snapshot);

/// The snapshot as a packing: grain k is particle_id k (ids must be 0..n-1); every contact with
/// its stored contact point (so Sigma includes wall contacts); walls are j < 0. Periodic box
/// (box_width, box_height) when box_height is set. Throws gn::RuntimeError naming the snapshot on
/// ids out of order.
network::Packing packing_from_snapshot(const store::Snapshot& snapshot);

}  // namespace gn::netan
