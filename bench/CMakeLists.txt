# The benchmark program: particle-steps per second of any case file (docs/performance.md;
# bench/sets.txt names every benchmark run, bench/run.sh runs them).
if(TARGET sph::caselib)
  add_executable(sph_bench_case case_bench.cpp)
  target_link_libraries(sph_bench_case PRIVATE sph::caselib sph::core)
endif()
