if(NOT TARGET ehsa_campaign)
  return()
endif()
ehsa_add_gtest(test_campaign_bit SOURCES test_bit.cpp LIBS ehsa::campaign LABELS campaign)
ehsa_add_gtest(test_campaign_life SOURCES test_life.cpp LIBS ehsa::campaign LABELS campaign)
ehsa_add_gtest(test_campaign_parallel SOURCES test_parallel.cpp LIBS ehsa::campaign LABELS campaign)
target_include_directories(test_campaign_parallel PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the internal header
# One process for the whole suite: its fixture runs the campaign once (SetUpTestSuite);
# discovering the tests separately would rerun it for every test.
add_executable(test_campaign_e2e test_campaign_e2e.cpp)
target_link_libraries(test_campaign_e2e PRIVATE ehsa::campaign GTest::gtest GTest::gtest_main)
ehsa_target_defaults(test_campaign_e2e)
target_compile_definitions(test_campaign_e2e PRIVATE
  EHSA_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_test(NAME campaign.ShortCampaignEndToEnd COMMAND test_campaign_e2e)
set_tests_properties(campaign.ShortCampaignEndToEnd PROPERTIES LABELS "campaign;e2e" TIMEOUT 600)

# Histories stopped by a CVODE failure while the others run. One process: the fixture runs its
# two campaigns once for all the tests.
add_executable(test_campaign_solver_failure test_campaign_solver_failure.cpp)
target_link_libraries(test_campaign_solver_failure PRIVATE ehsa::campaign GTest::gtest
                      GTest::gtest_main)
ehsa_target_defaults(test_campaign_solver_failure)
add_test(NAME campaign.SolverFailureStopsOnlyItsHistory COMMAND test_campaign_solver_failure)
set_tests_properties(campaign.SolverFailureStopsOnlyItsHistory PROPERTIES
  LABELS "campaign" TIMEOUT 600)

# Shards merged equal the unsharded run's files (one process: the fixture runs the reference).
add_executable(test_campaign_shards test_campaign_shards.cpp)
target_link_libraries(test_campaign_shards PRIVATE ehsa::campaign GTest::gtest GTest::gtest_main)
ehsa_target_defaults(test_campaign_shards)
add_test(NAME campaign.ShardsMergeToTheUnshardedRun COMMAND test_campaign_shards)
set_tests_properties(campaign.ShardsMergeToTheUnshardedRun PROPERTIES
  LABELS "campaign;e2e" TIMEOUT 900)

# The helicopter campaign (seed 001): one short accelerated history and one healthy one, with one
# and with two jobs (one process: the fixture runs both once).
add_executable(test_heli_campaign test_heli_campaign.cpp)
target_link_libraries(test_heli_campaign PRIVATE ehsa::campaign GTest::gtest GTest::gtest_main)
ehsa_target_defaults(test_heli_campaign)
add_test(NAME campaign.HeliShortCampaign COMMAND test_heli_campaign)
set_tests_properties(campaign.HeliShortCampaign PROPERTIES LABELS "campaign;e2e" TIMEOUT 900)

if(NOT TARGET ehsa-campaign)
  return()
endif()
# The app: a campaign in which one history meets a CVODE failure (in the BIT after its fifth
# flight) still writes its results and exits with 3, one message line per failed history (call, flag name, time, state) and a count.
set(_e2e_dir ${CMAKE_CURRENT_BINARY_DIR}/e2e)
file(MAKE_DIRECTORY ${_e2e_dir})
add_test(NAME ehsa_campaign_e2e.SolverFailureOfOneHistoryExitsWith3AndKeepsTheOthers
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-campaign>
          "-DARGS=run|--histories|2|--healthy|1|--particles|100|--jobs|2|--no-plots|--out|${_e2e_dir}/failure|--history-param|degraded:1@5:integrator.max_steps_per_sample=1"
          -DEXPECT_CODE=3
          "-DEXPECT_STDERR=^ehsa-campaign: error: degraded history 1: CVode failed with CV_TOO_MUCH_WORK [^\n]* at t = [^\n]* s; state = \\[[^\n]*\\]\nehsa-campaign: error: 1 of 3 histories stopped by a solver error; the others ran to the end [^\n]*\n$"
          "-DEXPECT_STDOUT=failure threshold \\(fault indicator, temperature-compensated, p = [^\n]*\\): mean [^\n]*healthy feature \\(m/Pa\\) mean .*histories stopped by a solver error \\| 1 \\|"
          -DEXPECT_FILE=${_e2e_dir}/failure/summary.json
          -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
set_tests_properties(ehsa_campaign_e2e.SolverFailureOfOneHistoryExitsWith3AndKeepsTheOthers
  PROPERTIES LABELS "campaign;e2e" TIMEOUT 300)
# A CVODE failure in the threshold sweep that every history shares: exit 3 with one line, from
# worker threads too.
add_test(NAME ehsa_campaign_e2e.SolverFailureInTheSharedSweepExitsWith3
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-campaign>
          "-DARGS=run|--jobs|2|--no-plots|--out|${_e2e_dir}/sweep|--param|integrator.max_steps_per_sample=1"
          -DEXPECT_CODE=3
          "-DEXPECT_STDERR=^ehsa-campaign: error: CVode failed with CV_TOO_MUCH_WORK [^\n]* at t = [^\n]*\n$"
          -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
set_tests_properties(ehsa_campaign_e2e.SolverFailureInTheSharedSweepExitsWith3
  PROPERTIES LABELS "campaign;e2e" TIMEOUT 300)
# ehsa-campaign heli's settings: a --setting out of its limit, and the plant's file given as the
# campaign's settings, each exit 2 with one line naming the key (and the file and line) before
# any plant runs.
add_test(NAME ehsa_campaign_e2e.HeliBadSettingNamesTheKeyAndItsLimit
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-campaign>
          "-DARGS=heli|--setting|windows.window_s=0.1|--out|${_e2e_dir}/heli_bad_setting"
          -DEXPECT_CODE=2
          "-DEXPECT_STDERR=^ehsa-campaign: error: --setting: windows.window_s: value 0.1 below minimum 0.5 \\(s\\)\n$"
          -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
add_test(NAME ehsa_campaign_e2e.HeliWrongSettingsFileNamesFileLineAndKey
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ehsa-campaign>
          "-DARGS=heli|--settings|${PROJECT_SOURCE_DIR}/config/heli_reference.yaml|--out|${_e2e_dir}/heli_bad_file"
          -DEXPECT_CODE=2
          "-DEXPECT_STDERR=^ehsa-campaign: error: [^\n]*config/heli_reference.yaml:[0-9]+:1: fluid: unknown key\n$"
          -P ${PROJECT_SOURCE_DIR}/tests/support/run_expect.cmake)
set_tests_properties(ehsa_campaign_e2e.HeliBadSettingNamesTheKeyAndItsLimit
  ehsa_campaign_e2e.HeliWrongSettingsFileNamesFileLineAndKey PROPERTIES LABELS "campaign;e2e" TIMEOUT 60)
