gn_add_test(dem_test
  SOURCES
    contact_law_test.cpp
    deposit_test.cpp
    restitution_test.cpp
    floor_test.cpp
    friction_test.cpp
    cell_list_test.cpp
    packing_fraction_test.cpp
    tap_protocol_test.cpp
    equilibrium_test.cpp
    determinism_test.cpp
    periodic_cell_list_test.cpp
    periodic_world_test.cpp
    compression_test.cpp
    jamming_test.cpp
    compression_determinism_test.cpp
    pair_forces_test.cpp
    pair_contact_test.cpp
    neighbour_lists_test.cpp
  LIBS gn::dem)
# pair_forces_test.cpp tests the private pair-force kernels of libs/dem/src.
target_include_directories(dem_test PRIVATE ${PROJECT_SOURCE_DIR}/libs/dem/src)
