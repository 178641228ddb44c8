# Geometry layer tests: model loading, FK against the facts and ABB's DH, Jacobian, IK, URDF vs MJCF.
add_executable(geometry_test
  model_test.cpp
  fk_test.cpp
  ik_test.cpp)
target_link_libraries(geometry_test PRIVATE htamp_geometry GTest::gtest_main)
gtest_discover_tests(geometry_test)

# The MuJoCo model against the URDF (needs mujoco).
add_executable(geometry_mjcf_test mjcf_test.cpp)
target_link_libraries(geometry_mjcf_test PRIVATE htamp_geometry mujoco::mujoco GTest::gtest_main)
gtest_discover_tests(geometry_mjcf_test)

# The CLI: a pose as JSON (exit 0), no IK solution (exit 1), a missing model (exit 2).
if(TARGET htamp)
  add_test(NAME geometry_cli_fk COMMAND htamp fk --arm left -- 0 0 0 0 0 0 0)
  set_tests_properties(geometry_cli_fk PROPERTIES PASS_REGULAR_EXPRESSION "\"quaternion\":\\[")
  add_test(NAME geometry_cli_ik COMMAND htamp ik --arm right --solutions 2 -- 0.38 -0.2 0.35 0 1 0 0)
  set_tests_properties(geometry_cli_ik PROPERTIES PASS_REGULAR_EXPRESSION "\"solutions\":\\[")
  add_test(NAME geometry_cli_ik_unreachable COMMAND htamp ik --arm left -- 1.5 0 0.3 1 0 0 0)
  set_tests_properties(geometry_cli_ik_unreachable PROPERTIES WILL_FAIL TRUE)
  add_test(NAME geometry_cli_missing_urdf COMMAND htamp fk --arm left --urdf /nonexistent/yumi.urdf -- 0 0 0 0 0 0 0)
  set_tests_properties(geometry_cli_missing_urdf PROPERTIES WILL_FAIL TRUE)
endif()
