# ehsa-sim: one scenario of the reference plant -> CSV. Needs the plant model (ehsa::plant with
# its EhsaPlant implementation) and ehsa::sim.
if(NOT TARGET ehsa_sim OR NOT TARGET ehsa_plant)
  return()
endif()
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
add_executable(ehsa-sim main.cpp)
target_link_libraries(ehsa-sim PRIVATE ehsa::sim CLI11::CLI11 spdlog::spdlog)
ehsa_target_defaults(ehsa-sim)
