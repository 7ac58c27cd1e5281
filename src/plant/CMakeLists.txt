# ehsa::plant: plant models on SUNDIALS CVODE (host only; may allocate, throw and log). Links
# ehsa::core PUBLIC because EhsaPlant::step() returns ehsa::core::SensorFrame.
#   plant/            the generic parts: CVODE wrapper and kernels, DenseLu, sampled-plant driver,
#                     first-order hold, degradation profiles, parameter-table types, errors
#   plant/components  free templated components (fluid, servo valve, actuator, mechanics, loads,
#                     sensors) and their parameter structs
#   plant/ehsa        the reference EHSA assembly (parameters, model, sampled model, plant)
find_package(SUNDIALS 6 CONFIG QUIET)
set(_ehsa_klu)
if(SUNDIALS_FOUND AND TARGET SUNDIALS::cvode AND TARGET SUNDIALS::nvecserial)
  set(_ehsa_sundials SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
      SUNDIALS::sunlinsoldense)
  if(TARGET SUNDIALS::sunlinsolklu AND TARGET SUNDIALS::sunmatrixsparse)
    set(_ehsa_klu SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse)
  endif()
else()
  # Debian's config package can fail on MPI/PETSc extras: fall back to the four libraries.
  set(_ehsa_sundials)
  foreach(lib sundials_cvode sundials_nvecserial sundials_sunmatrixdense sundials_sunlinsoldense)
    find_library(EHSA_${lib}_LIBRARY ${lib} REQUIRED)
    list(APPEND _ehsa_sundials ${EHSA_${lib}_LIBRARY})
  endforeach()
  find_library(EHSA_sundials_sunlinsolklu_LIBRARY sundials_sunlinsolklu)
  find_library(EHSA_sundials_sunmatrixsparse_LIBRARY sundials_sunmatrixsparse)
  find_path(EHSA_KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
  if(EHSA_sundials_sunlinsolklu_LIBRARY AND EHSA_sundials_sunmatrixsparse_LIBRARY AND EHSA_KLU_INCLUDE_DIR)
    set(_ehsa_klu ${EHSA_sundials_sunlinsolklu_LIBRARY} ${EHSA_sundials_sunmatrixsparse_LIBRARY})
  endif()
endif()

add_library(ehsa_plant STATIC
  errors.cpp
  degradation.cpp
  integrator.cpp
  param_groups.cpp
  components/fluid.cpp
  components/servovalve.cpp
  components/loads.cpp
  components/sensors.cpp
  components/pump.cpp
  components/debris.cpp
  components/swash_plate.cpp
  components/rotor_loads.cpp
  ehsa/params.cpp
  heli/params.cpp
  heli/heli_model.cpp
  heli/heli_simulation.cpp
  heli/heli_frame.cpp
  heli/heli_plant.cpp
  heli/slow_states.cpp
  heli/heli_sensors.cpp
  heli/mission.cpp
  heli/life.cpp
  ehsa/ehsa_model.cpp
  ehsa/ehsa_plant.cpp)
add_library(ehsa::plant ALIAS ehsa_plant)
set_target_properties(ehsa_plant PROPERTIES OUTPUT_NAME ehsa_plant POSITION_INDEPENDENT_CODE ON)
target_compile_features(ehsa_plant PUBLIC cxx_std_17)
target_include_directories(ehsa_plant PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# SUNDIALS' and Eigen's headers are usage requirements of cvode_kernels.hpp and
# sampled_plant.hpp, which a target instantiating the fixed-size kernels includes (the plant's
# tests, ehsa-bench): PUBLIC. EhsaPlant's own header needs neither.
target_link_libraries(ehsa_plant PUBLIC ehsa::core Eigen3::Eigen ${_ehsa_sundials})
if(_ehsa_klu)
  target_link_libraries(ehsa_plant PRIVATE ${_ehsa_klu})
  if(EHSA_KLU_INCLUDE_DIR)
    target_include_directories(ehsa_plant SYSTEM PRIVATE ${EHSA_KLU_INCLUDE_DIR})
  endif()
  target_compile_definitions(ehsa_plant PRIVATE EHSA_PLANT_HAVE_KLU=1)
endif()
ehsa_target_defaults(ehsa_plant)
