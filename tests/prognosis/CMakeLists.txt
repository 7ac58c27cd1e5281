ehsa_add_gtest(test_prognosis_resampling SOURCES test_resampling.cpp
  LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_hazard_zone SOURCES test_hazard_zone.cpp
  LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_growth_model SOURCES test_growth_model.cpp
  LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_particle_filter SOURCES test_particle_filter.cpp
  LIBS ehsa::core ehsa::eval LABELS core prognosis)
ehsa_add_gtest(test_prognosis_particle_filter_alloc SOURCES test_particle_filter_alloc.cpp
  LIBS ehsa::core ehsa_test_alloc_counter LABELS core prognosis)
ehsa_add_gtest(test_prognosis_predictor SOURCES test_predictor.cpp
  LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_ziggurat SOURCES test_ziggurat.cpp LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_det_math SOURCES test_det_math.cpp LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_shape_growth_model SOURCES test_shape_growth_model.cpp
  LIBS ehsa::core LABELS core prognosis)
ehsa_add_gtest(test_prognosis_clog_growth_model SOURCES test_clog_growth_model.cpp
  LIBS ehsa::core LABELS core prognosis)
