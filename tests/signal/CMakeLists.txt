ehsa_add_gtest(test_signal_low_pass SOURCES test_low_pass.cpp
               LIBS ehsa::core ehsa_test_alloc_counter LABELS core signal)
ehsa_add_gtest(test_signal_derivative SOURCES test_derivative.cpp
               LIBS ehsa::core ehsa_test_alloc_counter LABELS core signal)
ehsa_add_gtest(test_signal_running_stats SOURCES test_running_stats.cpp
               LIBS ehsa::core ehsa_test_alloc_counter LABELS core signal)
