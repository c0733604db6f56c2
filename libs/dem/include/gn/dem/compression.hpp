// Isotropic compression of a periodic packing through jamming (compress): a dilute random
// start, slow affine compression, relaxation with drag, the load-bearing test and the search for
// phi_J. One header for the whole protocol; each part has its own file pair.
#pragma once

#include "gn/dem/affine_compression.hpp"
#include "gn/dem/drag_relaxation.hpp"
#include "gn/dem/jamming_search.hpp"
#include "gn/dem/load_bearing.hpp"
#include "gn/dem/random_periodic.hpp"
