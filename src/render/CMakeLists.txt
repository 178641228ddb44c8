# render: OSMesa offscreen rendering of MuJoCo scenes, PNG frames, ffmpeg video, contact sheets.
file(GLOB HTAMP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_render STATIC ${HTAMP_RENDER_SOURCES})
target_include_directories(htamp_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_render PUBLIC htamp_sim htamp_core mujoco::mujoco PRIVATE PNG::PNG OSMesa)
