# ehsa::campaign: the seed 000 system end to end on the plant: the leakage BIT into the engine,
# feature candidates and selection, life histories, the campaign runner and its settings files
# (life.yaml, campaign.yaml). Host only.
if(NOT TARGET ehsa_plant OR NOT TARGET ehsa_sim)
  return()
endif()
add_library(ehsa_campaign STATIC campaign.cpp engine_setup.cpp failure.cpp features.cpp heli_campaign.cpp heli_selection.cpp heli_settings.cpp life.cpp
  scoring.cpp shard.cpp
  selection.cpp settings.cpp)
add_library(ehsa::campaign ALIAS ehsa_campaign)
# PIC: linked into the Python module (src/python) too.
set_target_properties(ehsa_campaign PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(ehsa_campaign PUBLIC cxx_std_17)
target_include_directories(ehsa_campaign PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(ehsa_campaign PUBLIC ehsa_core ehsa_eval ehsa_plant ehsa_sim)
ehsa_target_defaults(ehsa_campaign)
find_package(Threads REQUIRED)
target_link_libraries(ehsa_campaign PUBLIC Threads::Threads)
# summary.json is built as a JSON value (campaign.cpp); header-only, Debian nlohmann-json3-dev.
find_package(nlohmann_json 3.2 REQUIRED)
target_link_libraries(ehsa_campaign PRIVATE nlohmann_json::nlohmann_json)
