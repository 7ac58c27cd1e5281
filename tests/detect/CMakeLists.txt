ehsa_add_gtest(test_detect_statistics SOURCES test_statistics.cpp LIBS ehsa::core LABELS core detect)
ehsa_add_gtest(test_detect_detector SOURCES test_detector.cpp
               LIBS ehsa::core ehsa_test_alloc_counter LABELS core detect)
ehsa_add_gtest(test_detect_isolation SOURCES test_isolation.cpp
               LIBS ehsa::core ehsa_test_alloc_counter LABELS core detect)
