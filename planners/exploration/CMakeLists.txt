# hero_planners_exploration: the next frontier to visit, or when to go home (docs/exploration.md).
add_library(hero_planners_exploration exploration_planner.cpp)
hero_target_defaults(hero_planners_exploration)
target_link_libraries(hero_planners_exploration
  PUBLIC hero_planners_global hero_maps_occupancy hero_maps_collision hero_estimation)
