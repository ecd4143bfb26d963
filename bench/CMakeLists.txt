# Throughput benchmarks: particle-steps per second (docs/performance.md).
add_executable(sph_bench_dam_break dam_break_bench.cpp)
target_link_libraries(sph_bench_dam_break PRIVATE sph::core)
