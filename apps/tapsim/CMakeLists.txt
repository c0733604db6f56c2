gn_add_executable(tapsim INSTALL
  SOURCES main.cpp tapsim_config.cpp tapsim_run.cpp
  DEPS gn::app gn::dem gn::store gn::core)

# The detector-strictness study (scripts/equilibrium-study.sh, docs/studies/equilibrium.md).
gn_add_executable(tapsim-relax-check INSTALL
  SOURCES relax_check.cpp tapsim_config.cpp
  DEPS gn::app gn::dem gn::store gn::core)
