# Cross build for aarch64 Linux with Debian's g++-aarch64-linux-gnu; the test executables run
# under qemu-user through CMAKE_CROSSCOMPILING_EMULATOR, so ctest and gtest_discover_tests work
# unchanged (.ci/aarch64). Use with -DEHSA_CORE_ONLY=ON (the core and its tests).
#
#   cmake -S . -B build/h6-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake \
#         -DEHSA_CORE_ONLY=ON -DEHSA_CROSS_PREFIX=<prefix with an aarch64 GoogleTest>
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(_ehsa_triple aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${_ehsa_triple}-gcc)
set(CMAKE_CXX_COMPILER ${_ehsa_triple}-g++)

# Debian puts the target's libc and libstdc++ under /usr/aarch64-linux-gnu. An aarch64
# GoogleTest (Debian ships its sources in /usr/src/googletest; .ci/aarch64 builds them with this
# toolchain) is found through EHSA_CROSS_PREFIX.
set(EHSA_CROSS_PREFIX "" CACHE PATH "Install prefix of target libraries (GoogleTest) for aarch64")
set(CMAKE_FIND_ROOT_PATH /usr/${_ehsa_triple} ${EHSA_CROSS_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Eigen is header-only and architecture-independent: the host's package config is the right one.
# (Re-rooting would otherwise hide /usr/share/eigen3/cmake from find_package(Eigen3).)
if(NOT DEFINED Eigen3_DIR AND EXISTS /usr/share/eigen3/cmake/Eigen3Config.cmake)
  set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3 package config (header-only)")
endif()

# -L: qemu's ELF interpreter prefix, so dynamically linked test binaries find ld-linux-aarch64.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/${_ehsa_triple})
