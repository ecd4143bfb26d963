# Validation against exact and published answers (ctest label `validation`). They run one at a
# time with both cores (RUN_SERIAL): two OpenMP runs sharing two cores slow each other down far
# more than twice.
add_executable(sph_validation_tests validation_test.cpp)
target_link_libraries(sph_validation_tests PRIVATE sph::caselib sph::core GTest::gtest_main)
set(_fine 0)
if(SPH_TEST_RESOLUTION STREQUAL "fine")
  set(_fine 1)
endif()
target_compile_definitions(sph_validation_tests PRIVATE
  SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases" SPH_FINE=${_fine})
gtest_discover_tests(sph_validation_tests
  PROPERTIES LABELS validation RUN_SERIAL TRUE TIMEOUT 1800 DISCOVERY_TIMEOUT 60)
if(SPH_HAVE_CUDA)
  gtest_discover_tests(sph_validation_tests TEST_PREFIX "gpu."
    PROPERTIES LABELS gpu ENVIRONMENT SPH_TEST_DEVICE=cuda RUN_SERIAL TRUE TIMEOUT 1800
               SKIP_REGULAR_EXPRESSION "SKIPPED" DISCOVERY_TIMEOUT 60)
endif()

# Stiff and extreme cases (docs/stability.md): stable or stopped with a named limit, never NaN.
add_executable(sph_stability_tests stability_test.cpp)
target_link_libraries(sph_stability_tests PRIVATE sph::caselib sph::core GTest::gtest_main)
target_compile_definitions(sph_stability_tests PRIVATE SPH_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(sph_stability_tests PROPERTIES LABELS validation RUN_SERIAL TRUE TIMEOUT 1800 DISCOVERY_TIMEOUT 60)
