# gn::dem: soft-disk DEM (contact law, neighbour search, walls, integrator, equilibrium,
# tap protocol, packing fraction; periodic box and compression protocol). Knows nothing of
# SQLite or graphs.
gn_add_library(dem
  SOURCES
    src/particles.cpp
    src/cell_list.cpp
    src/pair_list.cpp
    src/world.cpp
    src/periodic_world.cpp
    src/random_periodic.cpp
    src/drag_relaxation.cpp
    src/affine_compression.cpp
    src/load_bearing.cpp
    src/jamming_search.cpp
    src/contact_summary.cpp
    src/equilibrium.cpp
    src/tap_protocol.cpp
    src/packing_fraction.cpp
    src/deposit.cpp
  PUBLIC_DEPS gn::core)
