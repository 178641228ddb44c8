# sim: MuJoCo scene builder, hybrid-plan executor, physics verdict, scripted pick-and-place.
file(GLOB HTAMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The pick-and-place's RRT-Connect motions need the motion layer; without it the script uses straight lines.
if(NOT TARGET htamp_motion)
  list(FILTER HTAMP_SIM_SOURCES EXCLUDE REGEX "rrt_free_motion\\.cpp$")
endif()
add_library(htamp_sim STATIC ${HTAMP_SIM_SOURCES})
target_include_directories(htamp_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_sim
  PUBLIC htamp_core htamp_geometry htamp_scene htamp_plan mujoco::mujoco Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
if(TARGET htamp_motion)
  target_link_libraries(htamp_sim PUBLIC htamp_motion)
endif()
