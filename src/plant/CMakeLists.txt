# ehsa::plant: the reference EHSA plant model on SUNDIALS CVODE (host only; may allocate, throw
# and log). Links ehsa::core PUBLIC because its step() returns ehsa::core::SensorFrame.
find_package(SUNDIALS 6 CONFIG QUIET)
if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode AND TARGET SUNDIALS::nvecserial)
  set(_ehsa_sundials SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
      SUNDIALS::sunlinsoldense)
else()
  # Debian's config package can fail on MPI/PETSc extras: fall back to the four libraries.
  set(_ehsa_sundials)
  foreach(lib sundials_cvode sundials_nvecserial sundials_sunmatrixdense sundials_sunlinsoldense)
    find_library(EHSA_${lib}_LIBRARY ${lib} REQUIRED)
    list(APPEND _ehsa_sundials ${EHSA_${lib}_LIBRARY})
  endforeach()
endif()

add_library(ehsa_plant STATIC
  errors.cpp
  params.cpp
  degradation.cpp
  fluid.cpp
  servovalve.cpp
  loads.cpp
  sensors.cpp
  integrator.cpp
  ehsa_model.cpp
  ehsa_plant.cpp)
add_library(ehsa::plant ALIAS ehsa_plant)
set_target_properties(ehsa_plant PROPERTIES OUTPUT_NAME ehsa_plant POSITION_INDEPENDENT_CODE ON)
target_compile_features(ehsa_plant PUBLIC cxx_std_17)
target_include_directories(ehsa_plant PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ehsa_plant PUBLIC ehsa::core PRIVATE Eigen3::Eigen ${_ehsa_sundials})
ehsa_target_defaults(ehsa_plant)
