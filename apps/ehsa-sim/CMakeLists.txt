# ehsa-sim: one scenario of the reference plant -> CSV. Needs the plant model (ehsa::plant with
# its EhsaPlant implementation) and ehsa::sim.
if(NOT TARGET ehsa_sim OR NOT TARGET ehsa_plant)
  return()
endif()
# Until the plant's EhsaPlant implementation is in its library the executable cannot link.
get_target_property(_ehsa_plant_sources ehsa_plant SOURCES)
list(FILTER _ehsa_plant_sources INCLUDE REGEX "(ehsa_plant|ehsa_model)\\.cpp$")
if(NOT _ehsa_plant_sources)
  message(STATUS "ehsa-sim: skipped, ehsa_plant has no EhsaPlant implementation yet")
  return()
endif()
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
add_executable(ehsa-sim main.cpp)
target_link_libraries(ehsa-sim PRIVATE ehsa::sim CLI11::CLI11 spdlog::spdlog)
ehsa_target_defaults(ehsa-sim)
