# The pipeline's end-to-end CTest check. Orchestration runs one way: pipeline/Makefile configures
# and builds with CMake, then runs the presets; CMake never runs the presets (the check below
# runs the tiny preset's rules with this build's tools, which Make does not rebuild).
if(GN_BUILD_TESTS)
  # The tiny preset through the whole chain (seconds), in this build's directory; it runs in
  # the sanitizer build too (tools under ASan/UBSan; gnuplot, sqlite3 and python3 as installed).
  add_test(NAME pipeline_tiny
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test-tiny.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tiny-results)
  # COST: the two longest checks start first under ctest -j, beside the short cases, instead of
  # last and alone (a fresh build has no timing history to order by; the Slurm check alone
  # took its 190 s at the end of CI's Release suite, and this one its 400 s at the end of the
  # sanitizer suite). The timeout allows for it sharing the cores with the other cases there.
  set_tests_properties(pipeline_tiny PROPERTIES TIMEOUT 1800 COST 1000)
  # The tiny preset through a private single-node Slurm (root only; skipped elsewhere, exit 77).
  # Not in the sanitizer build: it tests the scheduling and the merge, not the tools' memory.
  # Alone: ctest -L slurm.
  if(NOT GN_SANITIZE)
    add_test(NAME pipeline_slurm
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test-slurm.sh ${PROJECT_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/slurm-test)
    set_tests_properties(pipeline_slurm PROPERTIES TIMEOUT 900 LABELS slurm SKIP_RETURN_CODE 77
      COST 2000)
    # A second build of a copy of the sources, changed in a comment, the physics and the
    # polygon census, runs the tiny preset against this build's results (rebuild-test.sh). Not in
    # the sanitizer build: it tests what the pipeline redoes. Alone: ctest -L rebuild.
    add_test(NAME pipeline_rebuild
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rebuild-test.sh ${PROJECT_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/rebuild-test)
    set_tests_properties(pipeline_rebuild PROPERTIES TIMEOUT 1500 LABELS rebuild
      SKIP_RETURN_CODE 77 COST 1500)
  endif()
endif()
