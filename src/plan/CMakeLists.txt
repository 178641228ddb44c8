# The hybrid plan (docs/plan-format.md): its plain data, JSON form, the problem hash that ties a plan to
# its problem, and trajectory timing. Planners write it, the simulation runs it; neither links the other.
file(GLOB HTAMP_PLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_plan STATIC ${HTAMP_PLAN_SOURCES})
target_include_directories(htamp_plan PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_plan PUBLIC htamp_core htamp_scene PRIVATE nlohmann_json::nlohmann_json)
