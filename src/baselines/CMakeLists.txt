# baselines: the paper's comparison planners in the same harness — Ap2 (KPIECE over MuJoCo states) and
# Ap1 (plan-then-refine). OMPL appears only in the .cpp files.
file(GLOB HTAMP_BASELINES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_baselines STATIC ${HTAMP_BASELINES_SOURCES})
target_include_directories(htamp_baselines PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(htamp_baselines SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(htamp_baselines PUBLIC htamp_tamp htamp_sim htamp_scene ${OMPL_LIBRARIES})
