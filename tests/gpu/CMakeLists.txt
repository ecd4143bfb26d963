# CPU-vs-GPU tests and the validation cases on the GPU (ctest label `gpu`). Without a visible GPU
# they report themselves skipped.
add_executable(sph_gpu_tests gpu_vs_cpu_test.cpp)
target_link_libraries(sph_gpu_tests PRIVATE sph::core GTest::gtest_main)
gtest_discover_tests(sph_gpu_tests
  PROPERTIES LABELS gpu RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "SKIPPED" DISCOVERY_TIMEOUT 60)
