ehsa_add_gtest(test_core_containers SOURCES test_containers.cpp LIBS ehsa::core LABELS core)
ehsa_add_gtest(test_core_rng SOURCES test_rng.cpp LIBS ehsa::core ehsa_test_alloc_counter LABELS core)
ehsa_add_gtest(test_core_status SOURCES test_status.cpp LIBS ehsa::core LABELS core)
