# ehsa::sim: host-side simulation support: validated configuration (YAML through one field
# table), scenarios and command generators, the run loop and CSV output behind ehsa-sim.
# Allocates, throws (typed ConfigError / the plant's errors) and does I/O: never on target.
find_package(yaml-cpp REQUIRED)
include(EhsaEmbed)

add_library(ehsa_sim STATIC
  embedded.cpp
  field_table.cpp
  yaml_fields.cpp
  scenario.cpp
  scenario_config.cpp)
add_library(ehsa::sim ALIAS ehsa_sim)
set_target_properties(ehsa_sim PROPERTIES OUTPUT_NAME ehsa_sim POSITION_INDEPENDENT_CODE ON)
target_compile_features(ehsa_sim PUBLIC cxx_std_17)
target_include_directories(ehsa_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# SensorFrame (core, plain data) is how the plant's output reaches the CSV.
target_link_libraries(ehsa_sim PUBLIC ehsa::core PRIVATE yaml-cpp)
if(TARGET ehsa_plant)
  target_sources(ehsa_sim PRIVATE params_config.cpp heli_params_config.cpp heli_run.cpp run.cpp plant_inputs.cpp bit.cpp bit_config.cpp
    engine_config.cpp settings_yaml.cpp)
  target_link_libraries(ehsa_sim PUBLIC ehsa::plant)
endif()
ehsa_target_defaults(ehsa_sim)

# The files of config/ are the built-in defaults: every config/*.yaml is embedded (by file
# name, e.g. embedded_file("scenarios.yaml")) so the apps run with no arguments. CONFIGURE_DEPENDS
# picks up a new file at the next build; editing one regenerates the .cpp (EhsaEmbed.cmake).
file(GLOB _ehsa_embedded_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/*.yaml)
list(SORT _ehsa_embedded_configs)
ehsa_embed_files(ehsa_sim
  NAMESPACE ehsa::sim
  HEADER ehsa/sim/embedded.hpp
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_configs.cpp
  FILES ${_ehsa_embedded_configs})
