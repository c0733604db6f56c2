gn_add_executable(tapsim
  SOURCES main.cpp tapsim_config.cpp tapsim_run.cpp
  DEPS gn::app gn::dem gn::store gn::core)
