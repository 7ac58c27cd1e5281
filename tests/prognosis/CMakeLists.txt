ehsa_add_gtest(test_prognosis_resampling SOURCES test_resampling.cpp
  LIBS ehsa::core LABELS prognosis)
ehsa_add_gtest(test_prognosis_hazard_zone SOURCES test_hazard_zone.cpp
  LIBS ehsa::core LABELS prognosis)
ehsa_add_gtest(test_prognosis_growth_model SOURCES test_growth_model.cpp
  LIBS ehsa::core LABELS prognosis)
