add_executable(task_test
  test_support.cpp
  grounding_test.cpp
  ff_heuristic_test.cpp
  search_test.cpp
  validator_test.cpp
  h2_pruning_test.cpp
  tabletop_test.cpp
  orderings_test.cpp
  pattern_dead_ends_test.cpp
  plan_loops_test.cpp)
target_link_libraries(task_test PRIVATE htamp_task GTest::gtest_main)
target_compile_definitions(task_test PRIVATE
  HTAMP_PDDL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/pddl/data"
  HTAMP_TABLETOP_DIR="${PROJECT_SOURCE_DIR}/domains/tabletop")
gtest_discover_tests(task_test)

# The IPC sweep of the acceptance criteria: minutes, so only with `ctest -L heavy`.
add_executable(task_ipc_sweep_test ipc_sweep_test.cpp)
target_link_libraries(task_ipc_sweep_test PRIVATE htamp_task GTest::gtest_main)
gtest_discover_tests(task_ipc_sweep_test PROPERTIES LABELS heavy TIMEOUT 7200 DISCOVERY_TIMEOUT 30)

if(TARGET htamp)
  add_executable(task_cli_test cli_test.cpp)
  target_link_libraries(task_cli_test PRIVATE GTest::gtest_main)
  target_compile_definitions(task_cli_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>"
                             HTAMP_PDDL_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/pddl/data")
  add_dependencies(task_cli_test htamp)
  gtest_discover_tests(task_cli_test DISCOVERY_TIMEOUT 30)
endif()
