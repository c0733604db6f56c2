# gn::store: the SQLite results database (schema from schemas/, runs, snapshots).
# The schema files are compiled into the library so the tools need no data files at run time.
set(GN_SCHEMA_FILES ${PROJECT_SOURCE_DIR}/schemas/001_initial.sql
  ${PROJECT_SOURCE_DIR}/schemas/002_network.sql ${PROJECT_SOURCE_DIR}/schemas/003_compress.sql
  ${PROJECT_SOURCE_DIR}/schemas/004_states.sql ${PROJECT_SOURCE_DIR}/schemas/005_sigma_sign.sql
  ${PROJECT_SOURCE_DIR}/schemas/006_import.sql ${PROJECT_SOURCE_DIR}/schemas/007_roles.sql
  ${PROJECT_SOURCE_DIR}/schemas/008_provenance.sql ${PROJECT_SOURCE_DIR}/schemas/009_statistics.sql
  ${PROJECT_SOURCE_DIR}/schemas/010_order.sql ${PROJECT_SOURCE_DIR}/schemas/views.sql)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GN_SCHEMA_FILES})
file(READ ${PROJECT_SOURCE_DIR}/schemas/001_initial.sql GN_SCHEMA_001)
file(READ ${PROJECT_SOURCE_DIR}/schemas/002_network.sql GN_SCHEMA_002)
file(READ ${PROJECT_SOURCE_DIR}/schemas/003_compress.sql GN_SCHEMA_003)
file(READ ${PROJECT_SOURCE_DIR}/schemas/004_states.sql GN_SCHEMA_004)
file(READ ${PROJECT_SOURCE_DIR}/schemas/005_sigma_sign.sql GN_SCHEMA_005)
file(READ ${PROJECT_SOURCE_DIR}/schemas/006_import.sql GN_SCHEMA_006)
file(READ ${PROJECT_SOURCE_DIR}/schemas/007_roles.sql GN_SCHEMA_007)
file(READ ${PROJECT_SOURCE_DIR}/schemas/008_provenance.sql GN_SCHEMA_008)
file(READ ${PROJECT_SOURCE_DIR}/schemas/009_statistics.sql GN_SCHEMA_009)
file(READ ${PROJECT_SOURCE_DIR}/schemas/010_order.sql GN_SCHEMA_010)
file(READ ${PROJECT_SOURCE_DIR}/schemas/views.sql GN_SCHEMA_VIEWS)
configure_file(src/schema_sql.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp @ONLY)

gn_add_library(store
  SOURCES
    src/database.cpp
    src/jamming_store.cpp
    src/metric_store.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp
    src/run_store.cpp
    src/shard_merge.cpp
    src/snapshot_store.cpp
    src/state_statistics.cpp
  PUBLIC_DEPS gn::core SQLite::SQLite3)
target_include_directories(gn_store PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
