# Collision checking over FCL primitives: robot links, fixed obstacles, movable and attached objects.
# FCL stays behind the .cpp files (pimpl) so that including collision headers does not pull in its templates.
add_library(htamp_collision STATIC
  aabb.cpp
  allowed_collisions.cpp
  collision_world.cpp
  fcl_shapes.cpp)
target_include_directories(htamp_collision PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(htamp_collision PUBLIC htamp_geometry htamp_core Eigen3::Eigen PRIVATE fcl)
