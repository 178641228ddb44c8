# reasoning: the relaxed geometric reasoning of HTAMP (paper section 5): reachability (IK + collision over
# pre-grasp poses, naming blocking objects), spatial (placement sampling), manipulation (a grasp valid at
# pick and place), and the cache of geometric details.
file(GLOB HTAMP_REASONING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(htamp_reasoning STATIC ${HTAMP_REASONING_SOURCES})
target_include_directories(htamp_reasoning PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_reasoning PUBLIC htamp_core htamp_geometry htamp_collision htamp_scene Eigen3::Eigen)
