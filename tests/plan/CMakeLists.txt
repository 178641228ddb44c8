add_executable(plan_test plan_json_test.cpp path_timing_test.cpp)
target_link_libraries(plan_test PRIVATE htamp_plan GTest::gtest_main)
gtest_discover_tests(plan_test DISCOVERY_TIMEOUT 30)
