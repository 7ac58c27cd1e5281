ehsa_add_gtest(test_sim_field_table SOURCES test_field_table.cpp LIBS ehsa::sim LABELS sim)
ehsa_add_gtest(test_sim_scenario SOURCES test_scenario.cpp LIBS ehsa::sim LABELS sim)
if(NOT TARGET ehsa_plant)
  return()
endif()
ehsa_add_gtest(test_sim_params_config SOURCES test_params_config.cpp LIBS ehsa::sim LABELS sim)
# The tests compare the embedded copies with the files in the source tree.
target_compile_definitions(test_sim_params_config PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Every key of config/ehsa_reference.yaml and config/scenarios.yaml, each bad in every way.
ehsa_add_gtest(test_sim_config_every_key SOURCES test_config_every_key.cpp LIBS ehsa::sim LABELS sim)
target_compile_definitions(test_sim_config_every_key PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ehsa_add_gtest(test_sim_run SOURCES test_run.cpp LIBS ehsa::sim LABELS sim)
ehsa_add_gtest(test_sim_golden_run SOURCES test_golden_run.cpp LIBS ehsa::sim LABELS sim golden)
target_compile_definitions(test_sim_golden_run PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Everything below needs the executable (EHSA_BUILD_APPS).
if(NOT TARGET ehsa-sim)
  return()
endif()

# Deliberate regeneration of the golden CSV (review the diff, then commit it):
#   cmake --build build/<dir> --target regen-golden
add_custom_target(regen-golden
  COMMAND ehsa-sim --scenario step_1mm --duration 1 --seed 42
          --out ${PROJECT_SOURCE_DIR}/tests/golden/ehsa_sim_step_1mm_seed42.csv
  DEPENDS ehsa-sim
  COMMENT "Regenerating tests/golden/ehsa_sim_step_1mm_seed42.csv"
  VERBATIM)

# After the plant adds or retunes a parameter: rewrite config/ehsa_reference.yaml from the
# struct defaults, keeping every existing comment (new keys get "[tag] (unit); valid [...]",
# to be completed by hand with their source). Review the diff, then commit it.
#   cmake --build build/<dir> --target regen-reference-config
add_custom_target(regen-reference-config
  COMMAND ehsa-sim --defaults --write-params ${PROJECT_SOURCE_DIR}/config/ehsa_reference.yaml
  DEPENDS ehsa-sim
  COMMENT "Rewriting config/ehsa_reference.yaml from the EhsaParams defaults"
  VERBATIM)

# End-to-end: the executable's exit codes and messages (apps/ehsa-sim/README.md).
set(_e2e_dir ${CMAKE_CURRENT_BINARY_DIR}/e2e)
file(MAKE_DIRECTORY ${_e2e_dir})
function(ehsa_sim_e2e name code)
  cmake_parse_arguments(ARG "" "STDERR;STDOUT;FILE;NO_FILE" "ARGS" ${ARGN})
  list(JOIN ARG_ARGS "|" _args)
  set(_defs -DEXE=$<TARGET_FILE:ehsa-sim> "-DARGS=${_args}" -DEXPECT_CODE=${code})
  if(ARG_STDERR)
    list(APPEND _defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  if(ARG_STDOUT)
    list(APPEND _defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  if(ARG_FILE)
    list(APPEND _defs "-DEXPECT_FILE=${ARG_FILE}")
  endif()
  if(ARG_NO_FILE)
    list(APPEND _defs "-DFORBID_FILE=${ARG_NO_FILE}")
  endif()
  add_test(NAME ehsa_sim_e2e.${name}
           COMMAND ${CMAKE_COMMAND} ${_defs} -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa_sim_e2e.${name} PROPERTIES LABELS "sim;e2e")
endfunction()

ehsa_sim_e2e(BadParamValueExitsWith2NamingTheKey 2
  ARGS --scenario step_1mm --duration 0.01 --out ${_e2e_dir}/bad_param.csv
       --param leakage.k1_m3_s_pa=abc
  STDERR "^ehsa-sim: error: --param: leakage\\.k1_m3_s_pa: expected a number, got 'abc'\n$"
  NO_FILE ${_e2e_dir}/bad_param.csv)
ehsa_sim_e2e(OutOfRangeParamExitsWith2NamingTheLimit 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/range.csv --param leakage.k1_m3_s_pa=-2e-13
  STDERR "leakage\\.k1_m3_s_pa: value -2e-13 below minimum 0")
ehsa_sim_e2e(UnknownParamKeySuggestsTheNearest 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/unknown.csv --param leakage.k1=2e-13
  STDERR "did you mean 'leakage\\.k1_m3_s_pa'")
ehsa_sim_e2e(UnknownScenarioExitsWith2 2
  ARGS --scenario no_such --out ${_e2e_dir}/none.csv
  STDERR "<builtin>/scenarios\\.yaml: scenario: no scenario named 'no_such'")
ehsa_sim_e2e(UnknownOptionExitsWith2 2 ARGS --scenaro step_1mm STDERR "ehsa-sim: error: ")
ehsa_sim_e2e(BadDurationExitsWith2 2
  ARGS --scenario step_1mm --duration -1 --out ${_e2e_dir}/dur.csv STDERR "duration_s")
ehsa_sim_e2e(GarbageConfigFileExitsWith2NamingIt 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/g.csv --config $<TARGET_FILE:ehsa-sim>
  STDERR "ehsa-sim: error: .*ehsa-sim:[0-9]+: not a text file")
ehsa_sim_e2e(UnwritableOutputExitsWith4 4
  ARGS --scenario step_1mm --duration 0.01 --out ${_e2e_dir}/no/such/dir/x.csv
  STDERR "cannot open")
ehsa_sim_e2e(SolverFailureExitsWith3 3
  ARGS --scenario step_10mm --duration 0.2 --out ${_e2e_dir}/solver.csv
       --param integrator.max_steps_per_sample=1
  STDERR "ehsa-sim: error: .*CV_TOO_MUCH_WORK"
  NO_FILE ${_e2e_dir}/solver.csv)
ehsa_sim_e2e(WriteParamsRoundTripsAnOverride 0
  ARGS --param leakage.k1_m3_s_pa=2e-13 --write-params ${_e2e_dir}/written.yaml
  FILE ${_e2e_dir}/written.yaml)
ehsa_sim_e2e(WrittenParamsLoadBack 0
  ARGS --config ${_e2e_dir}/written.yaml --print-params
  STDOUT "leakage\\.k1_m3_s_pa=2e-13\n")
set_tests_properties(ehsa_sim_e2e.WrittenParamsLoadBack PROPERTIES
  DEPENDS ehsa_sim_e2e.WriteParamsRoundTripsAnOverride)
ehsa_sim_e2e(BadScenarioOverrideExitsWith2NamingTheKey 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/set.csv --set amplitude_m=1
  STDERR "^ehsa-sim: error: --set: amplitude_m: value 1 above maximum 0\\.1 \\(m\\)\n$")
ehsa_sim_e2e(ListShowsTheBuiltinScenarios 0 ARGS --list STDOUT "step_1mm +step")
ehsa_sim_e2e(ShortRunWritesCsvAndPrintsTheRealTimeFactor 0
  ARGS --scenario bit_preflight --duration 0.05 --out ${_e2e_dir}/ok.csv
  STDERR "bit_preflight: 50 samples.*real-time factor"
  FILE ${_e2e_dir}/ok.csv)
