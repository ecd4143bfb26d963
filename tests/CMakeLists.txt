find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of core/: one executable, one test per case (ctest label `unit`).
add_executable(sph_unit_tests
  unit/kernels_test.cpp
  unit/eos_test.cpp
  unit/pair_terms_test.cpp
  unit/cell_list_test.cpp
  unit/engine_test.cpp
  unit/precision_test.cpp
)
target_link_libraries(sph_unit_tests PRIVATE sph::core GTest::gtest_main)
# Unit tests are small: one thread each, so `ctest -j2` runs two at once without oversubscribing.
gtest_discover_tests(sph_unit_tests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)

if(SPH_BUILD_SPEC)
  add_subdirectory(validation)
endif()
if(SPH_HAVE_CUDA)
  add_subdirectory(gpu)
endif()
