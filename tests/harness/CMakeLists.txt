add_executable(harness_test experiment_test.cpp report_test.cpp run_record_test.cpp sweep_test.cpp)
target_link_libraries(harness_test PRIVATE htamp_harness GTest::gtest_main)
target_compile_definitions(harness_test PRIVATE HTAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(harness_test DISCOVERY_TIMEOUT 30)

if(TARGET htamp)
  # The sweep command end to end: --jobs, kill and --resume, shards merged by htamp report, figures.
  add_executable(harness_cli_test sweep_cli_test.cpp)
  target_link_libraries(harness_cli_test PRIVATE htamp_harness GTest::gtest_main)
  target_compile_definitions(harness_cli_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>")
  add_dependencies(harness_cli_test htamp)
  gtest_discover_tests(harness_cli_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)

  # The success rates CI checks: `htamp sweep experiments/ci.yaml` exits 1 when a group misses its `require`.
  add_test(NAME harness_ci_sweep
           COMMAND htamp sweep ${PROJECT_SOURCE_DIR}/experiments/ci.yaml --out ${CMAKE_BINARY_DIR}/ci-sweep --force)
  set_tests_properties(harness_ci_sweep PROPERTIES TIMEOUT 600)

  # A real one-node Slurm cluster (tools/slurm-local.sh): a sweep as an array job, merged, equals the serial one.
  add_test(NAME harness_slurm_sweep
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/harness/slurm_sweep_test.sh $<TARGET_FILE:htamp>
                   ${CMAKE_BINARY_DIR}/slurm-sweep)
  set_tests_properties(harness_slurm_sweep PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()
