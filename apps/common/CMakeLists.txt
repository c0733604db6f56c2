# gn::app: what every tool shares: the command line, the main() wrapper (errors to exit codes),
# checked data output (stdout, atomic files, "-"), progress lines, and the conversion between
# DEM state and stored snapshot rows.
gn_add_library(app
  SOURCES
    src/command_line.cpp
    src/main_wrapper.cpp
    src/output.cpp
    src/progress.cpp
    src/state_rows.cpp
    src/validate.cpp
  PUBLIC_DEPS gn::core gn::dem gn::store gn::provenance Boost::program_options)
