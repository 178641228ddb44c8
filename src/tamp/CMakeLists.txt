# tamp: the HTAMP planner (paper Alg. 1-3): the symbolic task of a problem, the geometric heuristic
# (a RelaxedPlanChecker under CheckedRelaxedPlanHeuristic), lazy motion planning (a TransitionValidator),
# restarts, and the hybrid plan for the MuJoCo executor.
file(GLOB HTAMP_TAMP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_tamp STATIC ${HTAMP_TAMP_SOURCES})
target_include_directories(htamp_tamp PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_tamp PUBLIC htamp_reasoning htamp_task htamp_pddl htamp_motion htamp_plan htamp_scene)
