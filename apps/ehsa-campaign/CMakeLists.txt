if(NOT TARGET ehsa_campaign)
  return()
endif()
find_package(CLI11 REQUIRED)
add_executable(ehsa-campaign main.cpp)
target_link_libraries(ehsa-campaign PRIVATE ehsa::campaign CLI11::CLI11)
ehsa_target_defaults(ehsa-campaign)
target_compile_definitions(ehsa-campaign PRIVATE
  EHSA_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_campaign.py"
  EHSA_HELI_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_heli_campaign.py")
