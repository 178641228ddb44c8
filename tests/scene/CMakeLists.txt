# scene layer tests: problem format (load/validate/write), generators, grasps, and the proofs of the
# paper's scene constraints.
add_executable(scene_format_test problem_yaml_test.cpp)
target_link_libraries(scene_format_test PRIVATE htamp_scene GTest::gtest_main)
gtest_discover_tests(scene_format_test)
