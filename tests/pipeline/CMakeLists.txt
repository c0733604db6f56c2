# Python unit tests of the pipeline's analysis and results page, of the schema's state views and
# of bench/project-paper's schedule, the check that the docs name only what exists (docs_check:
# paths, make and CMake targets, tool options, SQL columns) and its own test (standard library
# only; seconds).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(name report_test results_page_test state_views_test project_paper_test docs_check
             docs_check_test)
  add_test(NAME pipeline.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py -v)
endforeach()
# The state views' statistics are computed by netan (gn::store).
set_tests_properties(pipeline.state_views_test PROPERTIES ENVIRONMENT GN_NETAN=$<TARGET_FILE:netan>)
