# Interface targets carrying the project's build policy; every gn target links them PRIVATE.

# Determinism: no fused multiply-add contraction, no fast-math; the same binary, parameters
# and seed must give bit-identical snapshots. -fno-math-errno only stops sqrt from setting
# errno (its IEEE result is the same), which lets the compiler use the sqrt instruction alone.
add_library(gn_determinism INTERFACE)
target_compile_options(gn_determinism INTERFACE -ffp-contract=off -fno-fast-math -fno-math-errno)

add_library(gn_warnings INTERFACE)
target_compile_options(gn_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(GN_WARNINGS_AS_ERRORS)
  target_compile_options(gn_warnings INTERFACE -Werror)
endif()

add_library(gn_sanitizers INTERFACE)
if(GN_SANITIZE)
  target_compile_options(gn_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(gn_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

# Test executables only: in the sanitizer build they compile at -O1, while the libraries and
# tools they exercise keep the build type's -O2. Compiling the instrumented test files is most of
# that build's time and -O1 compiles them 2.5 times faster; the libraries and tools at -O1 would
# run the suite's simulations, and the tools the CLI tests start, several times slower.
add_library(gn_test_build INTERFACE)
if(GN_SANITIZE)
  target_compile_options(gn_test_build INTERFACE -O1)
  # tests/support/sanitized.hpp: the few long tests that skip themselves there.
  target_compile_definitions(gn_test_build INTERFACE GN_SANITIZED)
endif()

# gn_add_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates gn_<NAME> with alias gn::<NAME>, public headers in libs/<NAME>/include.
function(gn_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(gn_${name} STATIC ${ARG_SOURCES})
  add_library(gn::${name} ALIAS gn_${name})
  target_include_directories(gn_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(gn_${name}
    PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE ${ARG_PRIVATE_DEPS} gn_determinism gn_warnings gn_sanitizers)
  target_link_libraries(gn_${name} INTERFACE gn_sanitizers)
endfunction()

# gn_add_executable(NAME [INSTALL] SOURCES ... DEPS ...): INSTALL puts it in the bin directory
# of cmake --install (the tools a user runs; not the probes and benchmarks).
function(gn_add_executable name)
  cmake_parse_arguments(ARG "INSTALL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} gn_determinism gn_warnings gn_sanitizers)
  if(ARG_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endfunction()
