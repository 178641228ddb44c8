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
