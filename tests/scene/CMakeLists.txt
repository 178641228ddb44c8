# scene layer tests: problem format (load/validate/write), generators, grasps, and the proofs of the
# paper's scene constraints (IK from geometry, collision checks from collision).
add_executable(scene_format_test problem_yaml_test.cpp clutter_test.cpp grasps_test.cpp)
target_link_libraries(scene_format_test PRIVATE htamp_scene GTest::gtest_main)
gtest_discover_tests(scene_format_test)

add_executable(scene_proof_test tray_shelf_test.cpp clutter_reach_test.cpp)
target_link_libraries(scene_proof_test PRIVATE htamp_scene GTest::gtest_main)
# The fine-grid sweeps are slow: they carry the label "heavy" (ctest -L heavy).
gtest_discover_tests(scene_proof_test TEST_FILTER "-*Heavy*" DISCOVERY_MODE PRE_TEST)
gtest_discover_tests(scene_proof_test TEST_FILTER "*Heavy*" TEST_PREFIX "heavy." PROPERTIES LABELS heavy TIMEOUT 7200 DISCOVERY_MODE PRE_TEST)

# The CLI test runs the htamp executable, so it exists only where that target does.
if(TARGET htamp)
  add_executable(scene_cli_test cli_test.cpp)
  target_link_libraries(scene_cli_test PRIVATE htamp_scene GTest::gtest_main)
  target_compile_definitions(scene_cli_test PRIVATE HTAMP_BINARY="$<TARGET_FILE:htamp>")
  add_dependencies(scene_cli_test htamp)
  gtest_discover_tests(scene_cli_test DISCOVERY_TIMEOUT 30)
endif()
