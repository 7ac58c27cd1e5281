ehsa_add_gtest(test_sim_field_table SOURCES test_field_table.cpp LIBS ehsa::sim LABELS sim)
ehsa_add_gtest(test_sim_scenario SOURCES test_scenario.cpp LIBS ehsa::sim LABELS sim)
if(TARGET ehsa_plant)
  ehsa_add_gtest(test_sim_params_config SOURCES test_params_config.cpp LIBS ehsa::sim LABELS sim)
  # The tests compare the embedded copies with the files in the source tree.
  target_compile_definitions(test_sim_params_config PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
