// Conversion between the DEM state and stored snapshot rows (lossless: doubles are stored
// as SQLite REALs, IEEE binary64).
#pragma once

#include <vector>

#include "gn/dem/world.hpp"
#include "gn/store/snapshot_store.hpp"

namespace gn::app {

std::vector<store::ParticleRow> particle_rows(const dem::Particles& p);
std::vector<store::ContactRow> contact_rows(const std::vector<dem::ContactRecord>& contacts);

/// Particles from stored rows; masses from r and `density`. Rows must be ids 0..n-1.
dem::Particles particles_from_rows(const std::vector<store::ParticleRow>& rows, double density);
std::vector<dem::ContactRecord> contacts_from_rows(const std::vector<store::ContactRow>& rows);

}  // namespace gn::app
