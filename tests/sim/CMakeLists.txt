ehsa_add_gtest(test_sim_field_table SOURCES test_field_table.cpp LIBS ehsa::sim LABELS sim)
