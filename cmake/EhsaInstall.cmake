# install() + exported package: another project does
#   find_package(ehsa_phm CONFIG REQUIRED)  and links  ehsa::core (and, in host builds,
#   ehsa::eval, ehsa::plant and ehsa::sim: a rig project can run the reference plant and load
#   its YAML configuration). ehsa::campaign and ehsa::hil stay internal to this build.
include(CMakePackageConfigHelpers)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ehsa
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

# Exported names match the in-tree aliases: ehsa::core, ehsa::eval, ehsa::plant, ehsa::sim.
set_target_properties(ehsa_core PROPERTIES EXPORT_NAME core)
set_target_properties(ehsa_build_flags PROPERTIES EXPORT_NAME build_flags)
set_target_properties(ehsa_warnings PROPERTIES EXPORT_NAME warnings)
set(_ehsa_export_targets ehsa_core)
foreach(_ehsa_lib eval plant sim)
  if(TARGET ehsa_${_ehsa_lib})
    set_target_properties(ehsa_${_ehsa_lib} PROPERTIES EXPORT_NAME ${_ehsa_lib})
    list(APPEND _ehsa_export_targets ehsa_${_ehsa_lib})
  endif()
endforeach()
# What the exported static libraries need from the consumer's side (ehsa_phmConfig.cmake):
# the plant's SUNDIALS (imported targets when its CMake package was usable, else the library
# files themselves are in the link interface) and the sim's yaml-cpp.
set(EHSA_EXPORT_SUNDIALS_TARGETS OFF)
set(EHSA_EXPORT_YAML_CPP OFF)
if(TARGET ehsa_plant)
  get_target_property(_ehsa_plant_libs ehsa_plant LINK_LIBRARIES)
  if(_ehsa_plant_libs MATCHES "SUNDIALS::")
    set(EHSA_EXPORT_SUNDIALS_TARGETS ON)
  endif()
endif()
if(TARGET ehsa_sim)
  set(EHSA_EXPORT_YAML_CPP ON)
endif()
install(TARGETS ${_ehsa_export_targets} ehsa_build_flags
        EXPORT ehsa_phmTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The warnings target is private to our build; exported targets link it only at build time.
install(TARGETS ehsa_warnings EXPORT ehsa_phmTargets)

set(_ehsa_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ehsa_phm)
install(EXPORT ehsa_phmTargets NAMESPACE ehsa:: DESTINATION ${_ehsa_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ehsa_phmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ehsa_phmConfig.cmake INSTALL_DESTINATION ${_ehsa_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ehsa_phmConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ehsa_phmConfig.cmake
              ${PROJECT_BINARY_DIR}/ehsa_phmConfigVersion.cmake
        DESTINATION ${_ehsa_cmake_dir})
