# ehsa-bench: every bench_*.cpp in this folder registers Google Benchmark cases; figures are
# compared over time by their fixed names (BM_ParticleFilterUpdate/1000, ...). Run e.g.
#   ./build/release/apps/ehsa-bench/ehsa-bench --benchmark_format=json --benchmark_out=bench.json
find_package(benchmark REQUIRED)
file(GLOB _ehsa_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(_ehsa_bench_sources)
  add_executable(ehsa-bench ${_ehsa_bench_sources})
  target_link_libraries(ehsa-bench PRIVATE ehsa::core benchmark::benchmark_main)
  foreach(lib ehsa_plant ehsa_sim ehsa_eval)
    if(TARGET ${lib})
      target_link_libraries(ehsa-bench PRIVATE ${lib})
    endif()
  endforeach()
  ehsa_target_defaults(ehsa-bench)
endif()

# ehsa-pf-h2h: the particle filter on a measurement file, for the ProgPy head-to-head
# (tools/bench/progpy_head_to_head.py).
add_executable(ehsa-pf-h2h pf_head_to_head.cpp)
target_link_libraries(ehsa-pf-h2h PRIVATE ehsa::core)
ehsa_target_defaults(ehsa-pf-h2h)
