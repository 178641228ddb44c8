# Motion planning per arm: OMPL RRT-Connect over the collision world, shortcutting.
# OMPL appears only in the internal headers (rrt_connect.h, ompl_arm_adapters.h, seeded_state_sampler.h);
# arm_motion_planner.h, what other layers include, is OMPL-free.
add_library(htamp_motion STATIC
  arm_motion_planner.cpp
  arm_state_checker.cpp
  edge_checker.cpp
  ompl_arm_adapters.cpp
  ompl_logging.cpp
  rrt_connect.cpp
  seeded_state_sampler.cpp
  shortcut.cpp
  table_scene.cpp)
target_include_directories(htamp_motion PUBLIC ${PROJECT_SOURCE_DIR}/src)
# PUBLIC so that tests of the internal OMPL pieces can include them too; SYSTEM keeps OMPL's warnings out.
target_include_directories(htamp_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(htamp_motion PUBLIC htamp_collision htamp_geometry htamp_core ${OMPL_LIBRARIES})
