# ehsa::eval: host-only evaluation metrics (Saxena et al. 2008 prognostic metrics, detection
# metrics over life histories). May allocate and throw; not part of the onboard core.
add_library(ehsa_eval STATIC
  prognostic_metrics.cpp
  detection_metrics.cpp)
add_library(ehsa::eval ALIAS ehsa_eval)
set_target_properties(ehsa_eval PROPERTIES OUTPUT_NAME ehsa_eval POSITION_INDEPENDENT_CODE ON)
target_compile_features(ehsa_eval PUBLIC cxx_std_17)
target_include_directories(ehsa_eval PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ehsa_eval PUBLIC ehsa_core)
ehsa_target_defaults(ehsa_eval)
