# granular-networks: tapped and compressed 2D granular packings analysed as complex networks.
cmake_minimum_required(VERSION 3.25)
project(granular_networks VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GN_BUILD_BENCHMARKS "Build the Google Benchmark suite in bench/" OFF)
option(GN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(GN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
include(cmake/GnTargets.cmake)

add_subdirectory(libs/core)
add_subdirectory(libs/dem)
add_subdirectory(libs/store)
add_subdirectory(libs/network)
# The model, analysis and build identities, measured at build time (docs/ARCHITECTURE.md).
add_subdirectory(libs/provenance)

add_subdirectory(apps/common)
add_subdirectory(apps/tapsim)
add_subdirectory(apps/compress)
add_subdirectory(apps/netan)

if(GN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(GN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

add_subdirectory(pipeline)
