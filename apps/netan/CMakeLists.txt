# netan: network analysis of packings. main.cpp dispatches to one file per subcommand.
gn_add_executable(netan
  SOURCES main.cpp file_command.cpp
  DEPS gn::network gn::app Boost::program_options fmt::fmt)
