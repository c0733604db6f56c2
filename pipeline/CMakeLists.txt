# The pipeline's presets as build targets (cmake --build build --target pipeline-quick runs
# `make -C pipeline PRESET=quick report` with this build's tools) and its end-to-end CTest check.
set(GN_PIPELINE_TOOLS tapsim netan)
if(TARGET compress)
  list(APPEND GN_PIPELINE_TOOLS compress)
endif()
foreach(preset quick paper tiny)
  add_custom_target(pipeline-${preset}
    COMMAND make --no-print-directory -C ${CMAKE_CURRENT_SOURCE_DIR} -j 2 PRESET=${preset}
            BUILD=${PROJECT_BINARY_DIR} report
    USES_TERMINAL VERBATIM)
  add_dependencies(pipeline-${preset} ${GN_PIPELINE_TOOLS})
  # The same preset submitted to Slurm (pipeline/slurm.mk; SLURM_OPTS etc. from the environment
  # are not read: use make -C pipeline slurm for those).
  add_custom_target(pipeline-slurm-${preset}
    COMMAND make --no-print-directory -C ${CMAKE_CURRENT_SOURCE_DIR} PRESET=${preset}
            BUILD=${PROJECT_BINARY_DIR} SLURM_NO_BUILD=1 slurm
    USES_TERMINAL VERBATIM)
  add_dependencies(pipeline-slurm-${preset} ${GN_PIPELINE_TOOLS})
endforeach()

if(GN_BUILD_TESTS)
  # The tiny preset through the whole chain (seconds), in this build's directory; it runs in
  # the sanitizer build too (tools under ASan/UBSan; gnuplot, sqlite3 and python3 as installed).
  add_test(NAME pipeline_tiny
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test-tiny.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/tiny-results)
  set_tests_properties(pipeline_tiny PROPERTIES TIMEOUT 900)
  # The tiny preset through a private single-node Slurm (root only; skipped elsewhere, exit 77).
  # Not in the sanitizer build: it tests the scheduling and the merge, not the tools' memory.
  # Alone: ctest -L slurm.
  if(NOT GN_SANITIZE)
    add_test(NAME pipeline_slurm
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test-slurm.sh ${PROJECT_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/slurm-test)
    set_tests_properties(pipeline_slurm PROPERTIES TIMEOUT 900 LABELS slurm SKIP_RETURN_CODE 77)
  endif()
endif()
