# gn::provenance: the identities of the code that makes results (docs/ARCHITECTURE.md,
# "Provenance"). Generated at build time, each file rewritten only when its content changes:
#   model_identity.cpp     by model_probe, a fixed scene run through the built gn::dem;
#   analysis_identity.cpp  by analysis_probe, netan's per-snapshot analysis through gn::network;
#   build_identity.cpp     by cmake/BuildIdentity.cmake from git, at every build.
# A probe is relinked whenever its library changes and then runs again; the identity (and so
# every tool) changes only when what the probe measures does.
set(GN_PROVENANCE_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${GN_PROVENANCE_GENERATED})

gn_add_executable(model_probe SOURCES probes/model_probe.cpp DEPS gn::dem gn::core)
gn_add_executable(analysis_probe SOURCES probes/analysis_probe.cpp DEPS gn::network gn::core)
foreach(probe model_probe analysis_probe)
  target_include_directories(${probe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endforeach()

add_custom_command(OUTPUT ${GN_PROVENANCE_GENERATED}/model_identity.cpp
  COMMAND model_probe ${GN_PROVENANCE_GENERATED}/model_identity.cpp
  DEPENDS model_probe
  COMMENT "Measuring the model identity (the probe scene of gn::dem)")
add_custom_command(OUTPUT ${GN_PROVENANCE_GENERATED}/analysis_identity.cpp
  COMMAND analysis_probe ${GN_PROVENANCE_GENERATED}/analysis_identity.cpp
  DEPENDS analysis_probe
  COMMENT "Measuring the analysis identity (the probe packings of gn::network)")
add_custom_target(gn_build_identity
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${GN_PROVENANCE_GENERATED}/build_identity.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildIdentity.cmake
  BYPRODUCTS ${GN_PROVENANCE_GENERATED}/build_identity.cpp
  COMMENT "Reading the build identity (commit and dirty mark)")

gn_add_library(provenance
  SOURCES
    src/identity.cpp
    ${GN_PROVENANCE_GENERATED}/model_identity.cpp
    ${GN_PROVENANCE_GENERATED}/analysis_identity.cpp
    ${GN_PROVENANCE_GENERATED}/build_identity.cpp
  PUBLIC_DEPS gn::core)
add_dependencies(gn_provenance gn_build_identity)
