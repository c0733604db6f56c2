gn_add_test(core_test SOURCES rng_test.cpp sha256_test.cpp LIBS gn::core)
