add_executable(core_test error_test.cpp deadline_test.cpp random_test.cpp statistics_test.cpp)
target_link_libraries(core_test PRIVATE htamp_core GTest::gtest_main)
gtest_discover_tests(core_test)
