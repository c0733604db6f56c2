gn_add_test(store_test SOURCES database_test.cpp snapshot_store_test.cpp metric_store_test.cpp
  database_fuzz_test.cpp
  jamming_store_test.cpp shard_merge_test.cpp run_store_test.cpp
  LIBS gn::store)
