add_executable(pddl_test parser_test.cpp malformed_input_test.cpp garbled_input_test.cpp)
target_link_libraries(pddl_test PRIVATE htamp_pddl htamp_task GTest::gtest_main)
target_compile_definitions(pddl_test PRIVATE HTAMP_PDDL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(pddl_test)
