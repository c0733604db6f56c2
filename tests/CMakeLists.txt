# Tests mirror libs/: tests/<lib>/<component>_test.cpp, each registered with gn_add_test.
include(GoogleTest)

# Helpers shared by the suites (temporary directories, file bytes).
set(GN_TEST_SUPPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support)

# gn_add_test(NAME [ONE_PROCESS] SOURCES ... LIBS ...): one GoogleTest executable, its cases
# discovered by CTest (each its own test), or with ONE_PROCESS one CTest test for them all.
function(gn_add_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${GN_TEST_SUPPORT_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main
    gn_determinism gn_warnings gn_sanitizers gn_test_build)
  target_compile_definitions(${name} PRIVATE
    GN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(ARG_ONE_PROCESS)
    # One CTest test running every case in one process: for a binary of many cheap cases that
    # share an expensive SetUpTestSuite, which a process per case would repeat (hundreds of times).
    # COST: such a test is one long job (minutes under the sanitizers); it starts early under
    # ctest -j, beside the short cases, instead of last and alone.
    add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
    set_tests_properties(${name} PROPERTIES TIMEOUT 1200 COST 500)
  else()
    # Cases are named <test binary>.<Suite>.<Case>, so `ctest -R dem_test` selects one suite.
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

foreach(dir core dem store network apps pipeline)
  add_subdirectory(${dir})
endforeach()

# Every C++ file as clang-format-14 writes it with the repository's .clang-format.
add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(format PROPERTIES SKIP_RETURN_CODE 77)

# The tools as cmake --install puts them on a user's PATH (tests/install-check.sh).
add_test(NAME install
  COMMAND ${PROJECT_SOURCE_DIR}/tests/install-check.sh ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install-check)
