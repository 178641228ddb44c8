# htamp_geometry: the YuMi model from URDF (urdfdom), forward kinematics, Jacobian and IK.
add_library(htamp_geometry STATIC
  types.cpp
  model_paths.cpp
  robot_model.cpp
  kinematics.cpp
  ik.cpp)
target_include_directories(htamp_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(htamp_geometry SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(htamp_geometry
  PUBLIC htamp_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${urdfdom_LIBRARIES})
