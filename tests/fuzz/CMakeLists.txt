# libFuzzer targets (clang only, -DEHSA_FUZZ=ON): the link frame decoder, the plant-parameter
# config loader (ehsa::sim) and the engine's step on arbitrary frames. Two ways in:
#  - standalone, what .ci/fuzz does (the host build never sees this folder):
#      CC=clang CXX=clang++ cmake -S tests/fuzz -B build/h6-fuzz -G Ninja
#    builds the project below with ASan + UBSan + libFuzzer coverage on every library;
#  - as tests/fuzz of the main project (if "fuzz" is listed in tests/CMakeLists.txt), which
#    then needs -DCMAKE_CXX_COMPILER=clang++ -DEHSA_FUZZ=ON
#    -DEHSA_SANITIZE="address;undefined;fuzzer-no-link".
# Each target gets a ctest entry running it for a bounded time on its seed corpus
# (tests/fuzz/corpus/<target>); EHSA_FUZZ_SECONDS sets the time (default 60 s).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(ehsa_fuzz LANGUAGES C CXX)
  set(EHSA_FUZZ ON CACHE BOOL "Build the libFuzzer targets")
  # Directory options set before add_subdirectory reach every target of the project: the code
  # under test must carry the sanitizers and libFuzzer's coverage instrumentation, not only the
  # fuzz drivers (this is what -DEHSA_SANITIZE=... does in the main build).
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  get_filename_component(_ehsa_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  add_subdirectory(${_ehsa_root} ehsa)
  enable_testing()
endif()

option(EHSA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT EHSA_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(EHSA_FUZZ_SECONDS 60 CACHE STRING "Time per fuzz target in its ctest run (s)")

# ehsa_add_fuzzer(<name> LIBS <targets...>)
function(ehsa_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  ehsa_target_defaults(${name})
  # A fresh working corpus per run (the committed seeds stay as they are); crashes go to
  # <build>/fuzz-artifacts/<name>-crash-<sha1>.
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus-work/${name})
  set(_art ${CMAKE_CURRENT_BINARY_DIR}/fuzz-artifacts)
  file(MAKE_DIRECTORY ${_work} ${_art})
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${EHSA_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${_art}/${name}-
            ${_work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       TIMEOUT 600)
endfunction()

ehsa_add_fuzzer(fuzz_frame_decoder LIBS ehsa::core)
ehsa_add_fuzzer(fuzz_engine_step LIBS ehsa::core ehsa::eval)
if(TARGET ehsa_sim AND TARGET ehsa_plant)
  ehsa_add_fuzzer(fuzz_params_config LIBS ehsa::sim)
endif()

# The seed generator (plain executable, no fuzzer runtime).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE ehsa::core)

# Reproducers of fuzz findings become regular tests of their module once fixed
# (tests/engine/test_rul_probability.cpp).
