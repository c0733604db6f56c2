# gn::core: vectors, errors, RNG, version, the statistics of a mean. Depends on nothing else in the project.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
gn_add_library(core
  SOURCES
    ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
    src/rng.cpp
    src/error.cpp
    src/sha256.cpp
    src/mean_estimate.cpp
  PUBLIC_DEPS Eigen3::Eigen fmt::fmt)
