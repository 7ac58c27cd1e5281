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
target_include_directories(test_sim_config_every_key PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# The same for the settings files (bit, engine, life, campaign, hil), whose loaders are in
# ehsa::sim, ehsa::campaign and ehsa::hil.
if(TARGET ehsa_campaign AND TARGET ehsa_hil)
  ehsa_add_gtest(test_sim_settings_every_key SOURCES test_settings_every_key.cpp
    LIBS ehsa::campaign ehsa::hil LABELS sim)
  target_compile_definitions(test_sim_settings_every_key PRIVATE
    EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(test_sim_settings_every_key PRIVATE
    ${PROJECT_SOURCE_DIR}/tests/support)
endif()

ehsa_add_gtest(test_sim_run SOURCES test_run.cpp LIBS ehsa::sim LABELS sim)
ehsa_add_gtest(test_sim_bit SOURCES test_bit.cpp LIBS ehsa::sim LABELS sim)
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

# A bad configuration file gives every app exit code 2 and one message line
# "<app>: error: <file>:<line>:<column>: <key>: <reason>". The bad files are copies of the
# committed ones with one value replaced; the expected line is counted here from the text.
#   ehsa_bad_config(<out file> <source file> <"\n<key>: " as written> <new value> <line var>
#                   <column var>): the first line starting with the key gets the new value.
function(ehsa_bad_config out src needle value line_var col_var)
  file(READ ${src} _text)
  string(FIND "${_text}" "${needle}" _at)
  if(_at LESS 0)
    message(FATAL_ERROR "ehsa_bad_config: '${needle}' not in ${src}")
  endif()
  string(LENGTH "${needle}" _n)
  math(EXPR _value_at "${_at} + ${_n}")
  string(SUBSTRING "${_text}" 0 ${_value_at} _head)
  string(SUBSTRING "${_text}" ${_value_at} -1 _tail)
  string(FIND "${_tail}" "\n" _eol)
  string(SUBSTRING "${_tail}" ${_eol} -1 _tail)
  file(WRITE ${out} "${_head}${value}${_tail}")
  string(REGEX MATCHALL "\n" _newlines "${_head}")
  list(LENGTH _newlines _lines)
  math(EXPR _line "${_lines} + 1")
  math(EXPR _col "${_n}")  # the needle's leading "\n" is not a column
  set(${line_var} ${_line} PARENT_SCOPE)
  set(${col_var} ${_col} PARENT_SCOPE)
endfunction()
ehsa_bad_config(${_e2e_dir}/bad_params.yaml ${PROJECT_SOURCE_DIR}/config/ehsa_reference.yaml
                "\n  rated_current_a: " "abc" _pl _pc)
ehsa_bad_config(${_e2e_dir}/range_params.yaml ${PROJECT_SOURCE_DIR}/config/ehsa_reference.yaml
                "\n    adc_bits: " "25" _rl _rc)
ehsa_bad_config(${_e2e_dir}/bad_scenarios.yaml ${PROJECT_SOURCE_DIR}/config/scenarios.yaml
                "\n    amplitude_m: " "[1, 2]" _sl _sc)
file(WRITE ${_e2e_dir}/empty.yaml "")
set(_bad_params_msg
    "e2e/bad_params\\.yaml:${_pl}:${_pc}: servovalve\\.rated_current_a: expected a number, got 'abc'\n$")
set(_range_params_msg
    "e2e/range_params\\.yaml:${_rl}:${_rc}: sensors\\.rod_lvdt\\.adc_bits: value 25 above maximum 24 \\(bit\\)\n$")

ehsa_sim_e2e(WrongTypeInConfigFileExitsWith2NamingFileLineAndKey 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/cfg.csv --config e2e/bad_params.yaml
  STDERR "^ehsa-sim: error: ${_bad_params_msg}" NO_FILE ${_e2e_dir}/cfg.csv)
ehsa_sim_e2e(OutOfRangeInConfigFileExitsWith2NamingFileLineAndKey 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/cfg.csv --config e2e/range_params.yaml
  STDERR "^ehsa-sim: error: ${_range_params_msg}" NO_FILE ${_e2e_dir}/cfg.csv)
ehsa_sim_e2e(EmptyConfigFileExitsWith2NamingIt 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/cfg.csv --config e2e/empty.yaml
  STDERR "^ehsa-sim: error: e2e/empty\\.yaml: file is empty[^\n]*\n$")
ehsa_sim_e2e(WrongTypeInScenarioFileExitsWith2NamingFileLineAndKey 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/cfg.csv --scenarios e2e/bad_scenarios.yaml
  STDERR "^ehsa-sim: error: e2e/bad_scenarios\\.yaml:${_sl}:${_sc}: scenarios\\[0\\]\\.amplitude_m: expected a single value, got a sequence\n$")
ehsa_sim_e2e(MissingConfigFileExitsWith2NamingIt 2
  ARGS --scenario step_1mm --out ${_e2e_dir}/cfg.csv --config e2e/no_such.yaml
  STDERR "^ehsa-sim: error: e2e/no_such\\.yaml: cannot open file: [^\n]*\n$")

# The same files through the other apps that read plant parameters. Relative paths: ctest runs
# every test in this directory.
function(ehsa_app_config_e2e app name)
  list(JOIN ARGN "|" _args)
  add_test(NAME ${app}_config_e2e.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${app}> "-DARGS=${_args}" -DEXPECT_CODE=2
                   "-DEXPECT_STDERR=${_expect}" -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(${app}_config_e2e.${name} PROPERTIES LABELS "sim;e2e" TIMEOUT 150)
endfunction()
foreach(_app ehsa-hil ehsa-campaign)
  if(NOT TARGET ${_app})
    continue()
  endif()
  set(_sub)
  if(_app STREQUAL "ehsa-campaign")
    set(_sub run --no-plots --out ${_e2e_dir}/campaign-out)
  endif()
  set(_expect "^${_app}: error: ${_bad_params_msg}")
  ehsa_app_config_e2e(${_app} WrongTypeInConfigFileExitsWith2NamingFileLineAndKey
                      ${_sub} --config e2e/bad_params.yaml)
  set(_expect "^${_app}: error: ${_range_params_msg}")
  ehsa_app_config_e2e(${_app} OutOfRangeInConfigFileExitsWith2NamingFileLineAndKey
                      ${_sub} --config e2e/range_params.yaml)
  set(_expect "^${_app}: error: e2e/empty\\.yaml: file is empty[^\n]*\n$")
  ehsa_app_config_e2e(${_app} EmptyConfigFileExitsWith2NamingIt ${_sub} --config e2e/empty.yaml)
  set(_expect "^${_app}: error: --param: leakage\\.k1_m3_s_pa: expected a number, got 'abc'\n$")
  ehsa_app_config_e2e(${_app} BadParamExitsWith2NamingTheKey
                      ${_sub} --param leakage.k1_m3_s_pa=abc)
endforeach()
if(TARGET ehsa-campaign)
  set(_expect "^ehsa-campaign: error: --history-param: integrator\\.max_steps_per_sample: value 0 below minimum 1\n$")
  ehsa_app_config_e2e(ehsa-campaign BadHistoryParamExitsWith2NamingTheKey
                      run --no-plots --out ${_e2e_dir}/campaign-out
                      --history-param degraded:0:integrator.max_steps_per_sample=0)
  set(_expect "^ehsa-campaign: error: e2e/bad_params\\.yaml:${_pl}:${_pc}: servovalve")
  ehsa_app_config_e2e(ehsa-campaign SelectFeaturesReadsTheConfigFileToo
                      select-features --config e2e/bad_params.yaml)
endif()

# The settings files of config/ through the apps' --*-config options: a bad value gives exit
# code 2 and one line naming file:line:column: key, and a good file is what the run uses (an
# option given on the command line still wins over it).
set(_cfg ${PROJECT_SOURCE_DIR}/config)
ehsa_bad_config(${_e2e_dir}/bad_bit.yaml ${_cfg}/bit.yaml "\nlevel_s: " "abc" _bl _bc)
ehsa_bad_config(${_e2e_dir}/bad_engine.yaml ${_cfg}/engine.yaml "\n  min_samples: " "2" _el _ec)
ehsa_bad_config(${_e2e_dir}/bad_life.yaml ${_cfg}/life.yaml "\n  rated_dp_pa: " "[1]" _ll _lc)
ehsa_bad_config(${_e2e_dir}/bad_campaign.yaml ${_cfg}/campaign.yaml "\nparticles: " "5000" _cl _cc)
ehsa_bad_config(${_e2e_dir}/bad_hil.yaml ${_cfg}/hil.yaml "\nflights: " "1.5" _hl _hc)
set(_bad_bit_msg "e2e/bad_bit\\.yaml:${_bl}:${_bc}: level_s: expected a number, got 'abc'\n$")
set(_bad_engine_msg
    "e2e/bad_engine\\.yaml:${_el}:${_ec}: feature\\.min_samples: value 2 below minimum 3\n$")
set(_bad_life_msg
    "e2e/bad_life\\.yaml:${_ll}:${_lc}: failure\\.rated_dp_pa: expected a single value, got a sequence\n$")
foreach(_app ehsa-hil ehsa-campaign)
  if(NOT TARGET ${_app})
    continue()
  endif()
  set(_sub)
  if(_app STREQUAL "ehsa-campaign")
    set(_sub run --no-plots --out ${_e2e_dir}/campaign-out)
  endif()
  set(_expect "^${_app}: error: ${_bad_bit_msg}")
  ehsa_app_config_e2e(${_app} BadBitFileExitsWith2NamingFileLineAndKey
                      ${_sub} --bit-config e2e/bad_bit.yaml)
  set(_expect "^${_app}: error: ${_bad_engine_msg}")
  ehsa_app_config_e2e(${_app} BadEngineFileExitsWith2NamingFileLineAndKey
                      ${_sub} --engine-config e2e/bad_engine.yaml)
  set(_expect "^${_app}: error: ${_bad_life_msg}")
  ehsa_app_config_e2e(${_app} BadLifeFileExitsWith2NamingFileLineAndKey
                      ${_sub} --life-config e2e/bad_life.yaml)
endforeach()
if(TARGET ehsa-campaign)
  set(_expect "^ehsa-campaign: error: e2e/bad_campaign\\.yaml:${_cl}:${_cc}: particles: value 5000 above maximum 1000\n$")
  ehsa_app_config_e2e(ehsa-campaign BadCampaignFileExitsWith2NamingFileLineAndKey
                      run --no-plots --out ${_e2e_dir}/campaign-out
                      --campaign-config e2e/bad_campaign.yaml)
  set(_expect "^ehsa-campaign: error: ${_bad_bit_msg}")
  ehsa_app_config_e2e(ehsa-campaign SelectFeaturesReadsTheBitFileToo
                      select-features --bit-config e2e/bad_bit.yaml)
  # One degraded history and no healthy one: the run is the file's.
  ehsa_bad_config(${_e2e_dir}/one_history_tmp.yaml ${_cfg}/campaign.yaml
                  "\ndegraded_histories: " "1" _l1 _c1)
  ehsa_bad_config(${_e2e_dir}/one_history.yaml ${_e2e_dir}/one_history_tmp.yaml
                  "\nhealthy_histories: " "0" _l2 _c2)
  add_test(NAME ehsa-campaign_config_e2e.CampaignFileSetsTheRun
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-campaign>
                   "-DARGS=run|--no-plots|--jobs|2|--out|${_e2e_dir}/one-history|--campaign-config|e2e/one_history.yaml"
                   -DEXPECT_CODE=0 "-DEXPECT_STDOUT=^ehsa-campaign: 1 histories, "
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa-campaign_config_e2e.CampaignFileSetsTheRun PROPERTIES
    LABELS "sim;e2e" TIMEOUT 300)
endif()
if(TARGET ehsa-hil)
  set(_expect "^ehsa-hil: error: e2e/bad_hil\\.yaml:${_hl}:${_hc}: flights: expected an integer, got '1\\.5'\n$")
  ehsa_app_config_e2e(ehsa-hil BadHilFileExitsWith2NamingFileLineAndKey
                      --hil-config e2e/bad_hil.yaml)
  # A three-flight life from the file; --flights given on the command line wins over it.
  ehsa_bad_config(${_e2e_dir}/short_hil_tmp.yaml ${_cfg}/hil.yaml "\nflights: " "3" _l3 _c3)
  ehsa_bad_config(${_e2e_dir}/short_hil.yaml ${_e2e_dir}/short_hil_tmp.yaml
                  "\nhealthy_flights: " "2" _l4 _c4)
  foreach(_case "FileSetsTheLife;;3" "OptionOverridesTheFile;|--flights|4;4")
    list(GET _case 0 _name)
    list(GET _case 1 _extra)
    list(GET _case 2 _n)
    add_test(NAME ehsa-hil_config_e2e.${_name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-hil>
                     "-DARGS=--quiet|--hil-config|e2e/short_hil.yaml${_extra}"
                     -DEXPECT_CODE=0 "-DEXPECT_STDOUT=\n  life: ${_n} flights, "
                     -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
    set_tests_properties(ehsa-hil_config_e2e.${_name} PROPERTIES LABELS "sim;e2e" TIMEOUT 150)
  endforeach()
endif()
# An option's value is held to its key's rules too, named after the key.
if(TARGET ehsa-hil)
  set(_expect "^ehsa-hil: error: command line: level_s: value -1 below minimum 0\\.001 \\(s\\)\n$")
  ehsa_app_config_e2e(ehsa-hil BadBitOptionExitsWith2NamingTheKey --bit-level-s -1)
endif()
if(TARGET ehsa-campaign)
  set(_expect "^ehsa-campaign: error: command line: dp_levels_pa\\[1\\]: value 8 below minimum 100000 \\(Pa\\)\n$")
  ehsa_app_config_e2e(ehsa-campaign BadBitLevelOptionExitsWith2NamingTheKey
                      select-features --dp-levels 12e6,8)
  set(_expect "^ehsa-campaign: error: command line: indicator_noise_rel_sd_per_sqrt_h: value 2 above maximum 1 ")
  ehsa_app_config_e2e(ehsa-campaign BadCampaignOptionExitsWith2NamingTheKey
                      run --no-plots --out ${_e2e_dir}/campaign-out --x-noise 2)
endif()
# --setting file:key=value: one key of a settings file without a file of one's own.
if(TARGET ehsa-hil)
  add_test(NAME ehsa-hil_config_e2e.SettingOptionSetsKeysOfTheFiles
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-hil>
                   "-DARGS=--quiet|--setting|hil:flights=3|--setting|hil:healthy_flights=2"
                   -DEXPECT_CODE=0 "-DEXPECT_STDOUT=\n  life: 3 flights, "
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa-hil_config_e2e.SettingOptionSetsKeysOfTheFiles PROPERTIES
    LABELS "sim;e2e" TIMEOUT 150)
  set(_expect "^ehsa-hil: error: --setting: level_s: expected a number, got 'abc'\n$")
  ehsa_app_config_e2e(ehsa-hil BadSettingExitsWith2NamingTheKey --setting bit:level_s=abc)
endif()
if(TARGET ehsa-campaign)
  set(_expect "^ehsa-campaign: error: --setting: particles: value 5000 above maximum 1000\n$")
  ehsa_app_config_e2e(ehsa-campaign BadSettingExitsWith2NamingTheKey
                      run --no-plots --out ${_e2e_dir}/campaign-out
                      --setting campaign:particles=5000)
endif()
ehsa_add_gtest(test_sim_heli_params_config SOURCES test_heli_params_config.cpp LIBS ehsa::sim LABELS sim)
target_compile_definitions(test_sim_heli_params_config PRIVATE EHSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

ehsa_add_gtest(test_sim_heli_run SOURCES test_heli_run.cpp LIBS ehsa::sim LABELS sim)

# ehsa-sim --system heli: the helicopter scenarios through the shared writer (sim/heli_run.hpp),
# every sample; the EHSA-only options are refused and a bad heli parameter names its key.
if(TARGET ehsa-sim)
  add_test(NAME ehsa-sim_e2e.HeliSystemWritesTheHelicopterCsv
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-sim>
                   "-DARGS=--system|heli|--scenario|hover|--duration|0.003|--out|-" -DEXPECT_CODE=0
                   "-DEXPECT_STDOUT=^t_s,cmd_heave_m,[^\n]*,hs2_hp_clogging\n0\\.001,[^\n]*\n0\\.002,[^\n]*\n0\\.003,"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  add_test(NAME ehsa-sim_e2e.HeliSystemRefusesTheEhsaOnlyOptions
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-sim>
                   "-DARGS=--system|heli|--scenario|hover|--set|duration_s=1|--out|-" -DEXPECT_CODE=2
                   "-DEXPECT_STDERR=--set is not available with --system heli"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  add_test(NAME ehsa-sim_e2e.HeliSystemBadParamNamesTheKey
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-sim>
                   "-DARGS=--system|heli|--scenario|hover|--param|condition.hs1.hp_clogging=2|--out|-"
                   -DEXPECT_CODE=2 "-DEXPECT_STDERR=condition.hs1.hp_clogging"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa-sim_e2e.HeliSystemWritesTheHelicopterCsv ehsa-sim_e2e.HeliSystemRefusesTheEhsaOnlyOptions
                       ehsa-sim_e2e.HeliSystemBadParamNamesTheKey PROPERTIES LABELS "sim;e2e")
endif()

# ehsa-heli-sim end to end: a short forward-flight run writes the CSV header and rows; a bad
# parameter file value and an unknown scenario exit 2 naming the key / the known scenarios.
if(TARGET ehsa-heli-sim)
  set(_heli_run ${CMAKE_CURRENT_BINARY_DIR}/heli_e2e.csv)
  add_test(NAME ehsa-heli-sim_e2e.ShortForwardFlightWritesTheCsv
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-heli-sim>
                   "-DARGS=--scenario|forward-flight|--duration|0.05|--out|${_heli_run}"
                   -DEXPECT_CODE=0 -DEXPECT_FILE=${_heli_run}
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  add_test(NAME ehsa-heli-sim_e2e.OutOfRangeParamExitsWith2NamingTheKey
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-heli-sim>
                   "-DARGS=--param|pump.piston_count=2|--duration|0.01" -DEXPECT_CODE=2
                   "-DEXPECT_STDERR=pump.piston_count"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  add_test(NAME ehsa-heli-sim_e2e.UnknownScenarioNamesTheKnownOnes
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-heli-sim>
                   "-DARGS=--scenario|cruise" -DEXPECT_CODE=2 "-DEXPECT_STDERR=known: ground-check"
                   -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
  set_tests_properties(ehsa-heli-sim_e2e.ShortForwardFlightWritesTheCsv
                       ehsa-heli-sim_e2e.OutOfRangeParamExitsWith2NamingTheKey
                       ehsa-heli-sim_e2e.UnknownScenarioNamesTheKnownOnes PROPERTIES LABELS "sim;e2e")
endif()
