# Throughput benchmarks: particle-steps per second (docs/performance.md).
add_executable(sph_bench_dam_break dam_break_bench.cpp)
target_link_libraries(sph_bench_dam_break PRIVATE sph::core)
add_executable(sph_bench_two_phase two_phase_bench.cpp)
target_link_libraries(sph_bench_two_phase PRIVATE sph::core)
if(TARGET sph::spec)
  add_executable(sph_bench_case case_bench.cpp)
  target_link_libraries(sph_bench_case PRIVATE sph::spec sph::core)
endif()
