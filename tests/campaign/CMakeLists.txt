if(NOT TARGET ehsa_campaign)
  return()
endif()
ehsa_add_gtest(test_campaign_bit SOURCES test_bit.cpp LIBS ehsa::campaign LABELS campaign)
ehsa_add_gtest(test_campaign_life SOURCES test_life.cpp LIBS ehsa::campaign LABELS campaign)
# One process for the whole suite: its fixture runs the campaign once (SetUpTestSuite);
# discovering the tests separately would rerun it for every test.
add_executable(test_campaign_e2e test_campaign_e2e.cpp)
target_link_libraries(test_campaign_e2e PRIVATE ehsa::campaign GTest::gtest GTest::gtest_main)
ehsa_target_defaults(test_campaign_e2e)
target_compile_definitions(test_campaign_e2e PRIVATE
  EHSA_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
add_test(NAME campaign.ShortCampaignEndToEnd COMMAND test_campaign_e2e)
set_tests_properties(campaign.ShortCampaignEndToEnd PROPERTIES LABELS "campaign;e2e" TIMEOUT 600)
