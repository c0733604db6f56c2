# Writes OUTPUT, the source of gn::provenance::build_identity(): the commit of SOURCE_DIR (12 hex
# digits) with "+dirty" when a tracked file differs from it, or "unknown" when SOURCE_DIR is not
# the top of a git work tree (a copy, a tarball). Run at every build (a custom target), not at
# configure time: a commit or an edit after configuring must show. The file is rewritten only
# when its content changes (file(CONFIGURE) compares first), so an unchanged state rebuilds
# nothing.
#   cmake -DSOURCE_DIR=... -DOUTPUT=... -P BuildIdentity.cmake
set(identity unknown)
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} rev-parse --show-toplevel WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE top_rc ERROR_QUIET)
  file(REAL_PATH "${SOURCE_DIR}" source_real)
  if(top_rc EQUAL 0)
    file(REAL_PATH "${top}" top_real)
  endif()
  if(top_rc EQUAL 0 AND top_real STREQUAL source_real)
    execute_process(COMMAND ${GIT} rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
      OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE commit_rc
      ERROR_QUIET)
    # --no-optional-locks: reading the state must not write the index under a concurrent git.
    execute_process(
      COMMAND ${GIT} --no-optional-locks status --porcelain --untracked-files=no
      WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes RESULT_VARIABLE status_rc
      ERROR_QUIET)
    if(commit_rc EQUAL 0 AND status_rc EQUAL 0 AND commit)
      set(identity ${commit})
      if(NOT changes STREQUAL "")
        string(APPEND identity "+dirty")
      endif()
    endif()
  endif()
endif()
file(CONFIGURE OUTPUT ${OUTPUT} CONTENT
"// Generated at build time by cmake/BuildIdentity.cmake from the git state of the sources.
#include \"gn/provenance/identity.hpp\"

std::string_view gn::provenance::build_identity() { return \"${identity}\"; }
" @ONLY)
