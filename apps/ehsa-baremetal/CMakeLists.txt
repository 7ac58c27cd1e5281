# Bare-metal Cortex-M7 image: ehsa::core as a static library linked into a minimal image that
# runs an engine step loop (main.cpp). Only for the Cortex-M7 toolchain build, as its own
# project (apps/CMakeLists.txt never adds this folder, and configuring it without the toolchain
# stops here):
#   cmake -S apps/ehsa-baremetal -B build/h6-m7 -G Ninja \
#         -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/h6-m7
#   qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
#                   -kernel build/h6-m7/ehsa-baremetal.elf
# .ci/embedded does this, checks the link map and compares the output with the x86-64 vectors.
cmake_minimum_required(VERSION 3.25)
project(ehsa_baremetal LANGUAGES C CXX)
if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "cortex-m7" OR NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "apps/ehsa-baremetal builds only with "
                      "-DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake")
endif()

# The core alone: no plant, sim, apps, tests or install rules on target.
set(EHSA_CORE_ONLY ON CACHE BOOL "" FORCE)
set(EHSA_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(EHSA_BUILD_APPS OFF CACHE BOOL "" FORCE)
set(EHSA_INSTALL OFF CACHE BOOL "" FORCE)
get_filename_component(_ehsa_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_subdirectory(${_ehsa_root} ehsa)
# Target adjustments of the host's library definitions, local to this project:
# - no dynamic loading on the target: -fPIC would only add GOT indirections;
# - ehsa::eval (host-only metrics, throws) is part of EHSA_CORE_ONLY but cannot build with
#   the target's -fno-exceptions: keep it out of "all".
set_target_properties(ehsa_core PROPERTIES POSITION_INDEPENDENT_CODE OFF)
if(TARGET ehsa_eval)
  set_target_properties(ehsa_eval PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

add_executable(ehsa-baremetal main.cpp startup.c)
set_target_properties(ehsa-baremetal PROPERTIES SUFFIX ".elf")
target_link_libraries(ehsa-baremetal PRIVATE ehsa::core)
ehsa_target_defaults(ehsa-baremetal)
# -nostartfiles: our own start-up (startup.c), none of crt0's exit/atexit machinery.
# nano.specs: newlib-nano for memcpy/memset and libm; no nosys.specs, so any call into
# _sbrk/_write/... (malloc, stdio) is an undefined symbol at link time instead of a stub.
target_link_options(ehsa-baremetal PRIVATE
  -nostartfiles --specs=nano.specs
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld
  -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/ehsa-baremetal.map,--cref)
set_property(TARGET ehsa-baremetal APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
add_custom_command(TARGET ehsa-baremetal POST_BUILD
  COMMAND ${CMAKE_SIZE} -A -d $<TARGET_FILE:ehsa-baremetal>
  COMMAND ${CMAKE_SIZE} -B -d $<TARGET_FILE:ehsa-baremetal> $<TARGET_FILE:ehsa_core>
  VERBATIM)
