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
    src/compression.cpp
    src/equilibrium.cpp
    src/tap_protocol.cpp
    src/packing_fraction.cpp
    src/deposit.cpp
  PUBLIC_DEPS gn::core)
