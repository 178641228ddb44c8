add_executable(motion_test edge_checker_test.cpp planner_test.cpp sampler_test.cpp)
target_link_libraries(motion_test PRIVATE htamp_motion GTest::gtest_main)
gtest_discover_tests(motion_test)

# A larger sweep of planned paths, each re-validated at a finer resolution: ctest -L heavy.
add_executable(motion_sweep_test planner_sweep_test.cpp)
target_link_libraries(motion_sweep_test PRIVATE htamp_motion GTest::gtest_main)
gtest_discover_tests(motion_sweep_test PROPERTIES LABELS heavy)
