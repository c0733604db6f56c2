// A tapping run: deposit, taps, one snapshot per equilibrium, resumable from the database.
#pragma once

#include "tapsim_config.hpp"

namespace gn::tapsim {

/// Runs (or resumes, or reports as finished) the run described by `config`. Prints the run id
/// on stdout and progress on stderr. Returns the process exit code.
int run(Config config);

}  // namespace gn::tapsim
