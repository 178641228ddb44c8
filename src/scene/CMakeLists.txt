# scene: problem files (YAML), the paper's problems (clutter generator, tray/shelf scene), grasps, and the
# bridge to the collision layer used by the reachability checks.
file(GLOB HTAMP_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_scene STATIC ${HTAMP_SCENE_SOURCES})
target_link_libraries(htamp_scene
  PUBLIC htamp_core htamp_geometry htamp_collision Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
