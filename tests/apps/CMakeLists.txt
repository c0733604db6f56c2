# End-to-end tests of the tools as a user runs them (subprocesses, real databases).
gn_add_test(apps_test SOURCES tapsim_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(apps_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_RELAX_CHECK="$<TARGET_FILE:tapsim-relax-check>")
add_dependencies(apps_test tapsim tapsim-relax-check)
gn_add_test(netan_cli_test SOURCES netan_cli_test.cpp LIBS gn::store gn::network)
target_compile_definitions(netan_cli_test PRIVATE GN_TAPSIM="$<TARGET_FILE:tapsim>"
  GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(netan_cli_test tapsim netan)
gn_add_test(compress_cli_test SOURCES compress_cli_test.cpp LIBS gn::store fmt::fmt)
target_compile_definitions(compress_cli_test PRIVATE GN_COMPRESS="$<TARGET_FILE:compress>"
  GN_NETAN="$<TARGET_FILE:netan>")
add_dependencies(compress_cli_test compress netan)
