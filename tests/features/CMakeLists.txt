ehsa_add_gtest(test_features_pressure_gain SOURCES test_pressure_gain.cpp
  LIBS ehsa::core ehsa_test_alloc_counter LABELS core features)
ehsa_add_gtest(test_features_window_extractors SOURCES test_window_extractors.cpp
  LIBS ehsa::core LABELS core features)
ehsa_add_gtest(test_features_filter_resistance SOURCES test_filter_resistance.cpp
  LIBS ehsa::core LABELS core features)
