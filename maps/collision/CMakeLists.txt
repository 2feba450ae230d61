# hero_maps_collision: the collision world the planners check against, built once per map snapshot
# (docs/collision_world.md). FCL and OctoMap stay inside its .cpp files.
add_library(hero_maps_collision collision_world.cpp clearance_grid.cpp)
hero_target_defaults(hero_maps_collision)
target_link_libraries(hero_maps_collision PUBLIC Eigen3::Eigen PRIVATE fcl octomap octomath)
