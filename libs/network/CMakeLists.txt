# gn::network: contact and force networks of a packing (graphs, distances, bridges, planar
# faces, force thresholds, histograms, force moment tensor, hexatic order). Knows nothing of
# SQLite or the DEM.
gn_add_library(network
  SOURCES
    src/packing.cpp
    src/graph.cpp
    src/components.cpp
    src/shortest_paths.cpp
    src/bridges.cpp
    src/planar_faces.cpp
    src/polygon_census.cpp
    src/force_networks.cpp
    src/force_histogram.cpp
    src/force_moment.cpp
    src/near_neighbours.cpp
    src/hexatic_order.cpp
    src/snapshot_analysis.cpp
    src/csv_packing.cpp
    src/import_frame.cpp
    src/lammps_dump.cpp
    src/extxyz.cpp
    src/json_report.cpp
  PUBLIC_DEPS gn::core)
