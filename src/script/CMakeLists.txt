# script: the scripted pick-and-place, a hand-written planner for one object and one arm (IK grasp search,
# straight TCP lines, RRT-Connect free motions) that emits a hybrid plan. It sits above motion and below
# sim: the simulation runs its plans without linking it.
file(GLOB HTAMP_SCRIPT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_script STATIC ${HTAMP_SCRIPT_SOURCES})
target_include_directories(htamp_script PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_script
  PUBLIC htamp_core htamp_geometry htamp_scene htamp_plan htamp_motion Eigen3::Eigen)
