# Benchmarks (Google Benchmark) and the LAMMPS comparison helpers. Built with
# -DGN_BUILD_BENCHMARKS=ON; the top-level CMakeLists has already found `benchmark`.
# See bench/README.md.

# The settled 512-grain bed shared by the benchmark and the LAMMPS data-file writer.
add_library(gn_bench_bed STATIC settled_bed.cpp)
target_include_directories(gn_bench_bed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gn_bench_bed PUBLIC gn::dem PRIVATE gn_determinism gn_warnings gn_sanitizers)

gn_add_executable(gn_bench
  SOURCES tap_bench.cpp compress_bench.cpp network_bench.cpp pair_kernel_bench.cpp
  DEPS gn_bench_bed gn::dem gn::network benchmark::benchmark_main)
# pair_kernel_bench.cpp times the force kernels, which are internal to gn::dem.
target_include_directories(gn_bench PRIVATE ${PROJECT_SOURCE_DIR}/libs/dem/src)

# Writes the settled bed as a LAMMPS data file (atom_style sphere) for bench/compare-lammps.
gn_add_executable(make_lammps_bed SOURCES make_lammps_bed.cpp DEPS gn_bench_bed gn::dem)

# Measures phi_J of one compression (random start, probe grid, bisection); see the file.
gn_add_executable(jamming_point SOURCES jamming_point.cpp DEPS gn::dem)

# The benchmarks' work in fixed amounts, for callgrind instruction counts (see the file).
gn_add_executable(fixed_work SOURCES fixed_work.cpp DEPS gn_bench_bed gn::dem)

# Taps of the stored annealed bed at given Gamma, per phase or as a sample (see the
# file): bench/project-paper projects `make -C pipeline paper` from its sample.
gn_add_executable(tap_sample SOURCES tap_sample.cpp DEPS gn_bench_bed gn::dem)
