add_executable(harness_test experiment_test.cpp report_test.cpp)
target_link_libraries(harness_test PRIVATE htamp_harness GTest::gtest_main)
target_compile_definitions(harness_test PRIVATE HTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(harness_test DISCOVERY_TIMEOUT 30)

# The success rates CI checks: `htamp sweep experiments/ci.yaml` exits 1 when a group misses its `require`.
if(TARGET htamp)
  add_test(NAME harness_ci_sweep
           COMMAND htamp sweep ${PROJECT_SOURCE_DIR}/experiments/ci.yaml --out ${CMAKE_BINARY_DIR}/ci-sweep)
  set_tests_properties(harness_ci_sweep PROPERTIES TIMEOUT 600)
endif()
