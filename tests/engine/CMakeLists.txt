ehsa_add_gtest(test_engine SOURCES test_engine.cpp LIBS ehsa::core ehsa::eval LABELS core)
ehsa_add_gtest(test_call_budget SOURCES test_call_budget.cpp LIBS ehsa::core ehsa::eval LABELS core)
ehsa_add_gtest(test_fault_chain_model SOURCES test_fault_chain_model.cpp LIBS ehsa::core
  LABELS core)
ehsa_add_gtest(test_frame_screen_segmenter SOURCES test_frame_screen_segmenter.cpp
  LIBS ehsa::core LABELS core)
ehsa_add_gtest(test_engine_chains SOURCES test_engine_chains.cpp LIBS ehsa::core ehsa::eval
  LABELS core)
ehsa_add_gtest(test_rul_probability SOURCES test_rul_probability.cpp LIBS ehsa::core ehsa::eval
  LABELS core)
ehsa_add_gtest(test_engine_allocation SOURCES test_engine_allocation.cpp
  LIBS ehsa::core ehsa::eval ehsa_test_alloc_counter LABELS core)
target_compile_definitions(test_engine_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)

# The C interface from a C translation unit (linked by the C++ driver for the core's runtime).
add_executable(test_engine_c_api test_c_api.c)
set_target_properties(test_engine_c_api PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                                                   LINKER_LANGUAGE CXX)
target_link_libraries(test_engine_c_api PRIVATE ehsa::core m)
ehsa_target_defaults(test_engine_c_api)
add_test(NAME engine.CApiDrivesTheEngineFromC COMMAND test_engine_c_api)
set_tests_properties(engine.CApiDrivesTheEngineFromC PROPERTIES LABELS core
                     PASS_REGULAR_EXPRESSION "c api: ok")

# ---- h6: cross-platform determinism vectors (tests/golden/determinism_*.txt) ----------------
# Bit-for-bit comparison with the vectors recorded on x86-64; also run under qemu-aarch64 by
# .ci/aarch64. Re-record deliberately: EHSA_DETERMINISM_RECORD=1 test_determinism_vectors.
ehsa_add_gtest(test_determinism_vectors SOURCES test_determinism_vectors.cpp
  LIBS ehsa::core ehsa::eval LABELS core golden)
target_compile_definitions(test_determinism_vectors PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# ---- hA: bad sensor input (issue 5) ------------------------------------------------------------
ehsa_add_gtest(test_engine_bad_input SOURCES test_engine_bad_input.cpp
  LIBS ehsa::core ehsa::eval LABELS core)
# The checks' defaults on healthy plant BIT frames (needs the plant: host builds only).
if(TARGET ehsa_campaign)
  ehsa_add_gtest(test_engine_plant_bit SOURCES test_engine_plant_bit.cpp LIBS ehsa::campaign
    LABELS core campaign)
endif()
if(TARGET ehsa_campaign)
  ehsa_add_gtest(test_dp_zero_plant SOURCES test_dp_zero_plant.cpp LIBS ehsa::campaign
    LABELS core campaign)
endif()
