# ehsa-hil: the HIL loop (local / rig / external over UDP). Needs the plant model, ehsa::sim
# (parameter and settings files), ehsa::hil and ehsa::campaign (the failure definition and its
# mapping to the feature threshold).
if(NOT TARGET ehsa_hil OR NOT TARGET ehsa_plant OR NOT TARGET ehsa_sim OR NOT TARGET ehsa_campaign)
  return()
endif()
find_package(CLI11 REQUIRED)
add_executable(ehsa-hil main.cpp)
target_link_libraries(ehsa-hil PRIVATE ehsa::hil ehsa::sim ehsa::campaign CLI11::CLI11)
ehsa_target_defaults(ehsa-hil)
