# Tests of gn::network: one file per component of libs/network.
gn_add_test(network_test
  SOURCES
    graph_test.cpp
    components_test.cpp
    shortest_paths_test.cpp
    bridges_test.cpp
    planar_faces_test.cpp
  LIBS gn::network)
