// compress's driver: find or create the run, restore the last snapshot, compress, store.
#pragma once

#include "compress_config.hpp"

namespace gn::compress {

/// Runs (or resumes) the compression described by `config`; returns the exit code.
int run(Config config);

}  // namespace gn::compress
