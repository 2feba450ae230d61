# hero_planners_services: the MobilityStack, the real GlobalNavigator, LocalBehavior and Lander
# over the map, the planners and the local / landing behaviours (docs/mobility_stack.md).
add_library(hero_planners_services mobility_stack.cpp)
hero_target_defaults(hero_planners_services)
target_link_libraries(hero_planners_services
  PUBLIC hero_planners_exploration hero_planners_global hero_planners_local hero_planners_landing
         hero_maps_occupancy hero_maps_collision hero_mobility_services hero_controllers
         hero_estimation
  PRIVATE octomap octomath)
