gn_add_test(core_test SOURCES mean_estimate_test.cpp rng_test.cpp sha256_test.cpp LIBS gn::core)
