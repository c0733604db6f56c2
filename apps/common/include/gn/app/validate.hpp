// Checks of the options every DEM tool shares: the contact law, the time step and the skin.
#pragma once

#include "gn/dem/contact_law.hpp"

namespace gn::app {

/// Throws UsageError naming the first bad value among --kn, --ks, --gamma-n, --gamma-s, --mu,
/// --dt and --skin.
void validate_contact(const dem::ContactParams& contact, double dt, double skin);

}  // namespace gn::app
