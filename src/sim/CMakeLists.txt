# sim: MuJoCo scene builder, hybrid-plan executor, execution monitor, physics verdict. It runs plans; it
# plans nothing (the scripted pick-and-place lives in src/script).
file(GLOB HTAMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_sim STATIC ${HTAMP_SIM_SOURCES})
target_include_directories(htamp_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_sim
  PUBLIC htamp_core htamp_geometry htamp_scene htamp_plan mujoco::mujoco Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
