# Bare-metal Arm Cortex-M7 with the double-precision FPU (FPv5-D16, e.g. STM32H7 / NXP i.MX RT,
# and qemu's mps2-an500), hard-float ABI, Debian's arm-none-eabi-gcc + newlib. The core is built
# as it is on the host plus -fno-exceptions -fno-rtti for every translation unit (the image
# must not carry the exception runtime). Used by apps/ehsa-baremetal (.ci/embedded):
#   cmake -S apps/ehsa-baremetal -B build/h6-m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m7)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
# No OS to run a test executable on: try_compile builds static libraries only.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# fpv5-d16: the M7's double-precision FPU (the core computes in double; an fpv5-sp-d16 part
# would run every double in software). -ffunction-sections/-fdata-sections + --gc-sections keep
# only what the image uses, so the link map lists exactly the code that is needed.
set(_ehsa_m7 "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${_ehsa_m7} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${_ehsa_m7} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${_ehsa_m7}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_ehsa_m7} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Eigen is header-only: the host's package config is the right one (re-rooting hides it).
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3 package config (header-only)")
endif()
