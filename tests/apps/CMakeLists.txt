# End-to-end tests of the tools as a user runs them (subprocesses, real databases), and the
# units of gn::app.
gn_add_test(app_test SOURCES ordered_parallel_test.cpp LIBS gn::app)
gn_add_test(apps_test SOURCES tapsim_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(apps_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_RELAX_CHECK="$<TARGET_FILE:tapsim-relax-check>")
add_dependencies(apps_test tapsim tapsim-relax-check)
# One process: its ~40 cases share one tapped fixture bed, which a process per case would make
# ~40 times (0.6 s each in Release, ~6 s under the sanitizers).
gn_add_test(netan_cli_test ONE_PROCESS SOURCES netan_cli_test.cpp LIBS gn::store gn::network)
target_compile_definitions(netan_cli_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(netan_cli_test tapsim netan)
gn_add_test(compress_cli_test SOURCES compress_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(compress_cli_test PRIVATE GN_COMPRESS="$<TARGET_FILE:compress>"
  GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(compress_cli_test compress netan)
# The hardening classes: bad numbers and strict parsing; when a database is written,
# read-only archives and concurrent writers. About a thousand cases sharing fixture databases: a
# process per file, not per case (that would rebuild the fixtures each time, ~0.4 s of CPU per
# case); two processes, which share no fixture, so that CTest runs them side by side.
set(bad_numbers_cli_test_SOURCES bad_numbers_cli_test.cpp)
set(database_cli_test_SOURCES database_rule_cli_test.cpp concurrency_cli_test.cpp)
foreach(name bad_numbers_cli_test database_cli_test)
  gn_add_test(${name} ONE_PROCESS SOURCES ${${name}_SOURCES} LIBS gn::store fmt::fmt)
  target_compile_definitions(${name} PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
    GN_COMPRESS="$<TARGET_FILE:compress>" GN_NETAN="$<TARGET_FILE:netan>")
  add_dependencies(${name} tapsim compress netan)
endforeach()
gn_add_test(netan_import_test SOURCES netan_import_test.cpp LIBS gn::store gn::network)
target_compile_definitions(netan_import_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_COMPRESS="$<TARGET_FILE:compress>" GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(netan_import_test tapsim compress netan)
gn_add_test(netan_merge_cli_test SOURCES netan_merge_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(netan_merge_cli_test PRIVATE GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(netan_merge_cli_test netan)
gn_add_test(shell_test SOURCES shell_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(shell_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(shell_test tapsim netan)
# The identities of the code (docs/ARCHITECTURE.md, "Provenance"): what the tools refuse, reuse
# and make anew when a row was made by another model or analysis.
gn_add_test(provenance_cli_test SOURCES provenance_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(provenance_cli_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_COMPRESS="$<TARGET_FILE:compress>" GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(provenance_cli_test tapsim compress netan)
