# Tests of gn::network: one file per component of libs/network.
gn_add_test(network_test
  SOURCES
    graph_test.cpp
    components_test.cpp
    shortest_paths_test.cpp
    bridges_test.cpp
    planar_faces_test.cpp
    polygon_census_test.cpp
    force_networks_test.cpp
    force_histogram_test.cpp
    force_moment_test.cpp
    hexatic_order_test.cpp
    csv_packing_test.cpp
    csv_fuzz_test.cpp
    packing_import_test.cpp
    json_report_test.cpp
    snapshot_analysis_test.cpp
  LIBS gn::network)
