gn_add_executable(compress INSTALL
  SOURCES main.cpp compress_config.cpp compress_run.cpp
  DEPS gn::app gn::dem gn::store gn::core)
