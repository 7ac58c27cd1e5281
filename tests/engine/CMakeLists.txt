ehsa_add_gtest(test_engine SOURCES test_engine.cpp LIBS ehsa::core ehsa::eval LABELS core)
ehsa_add_gtest(test_engine_allocation SOURCES test_engine_allocation.cpp
  LIBS ehsa::core ehsa::eval ehsa_test_alloc_counter LABELS core)
target_compile_definitions(test_engine_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
