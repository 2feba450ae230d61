# hero_planners_global: OMPL planning in R^3 over the collision world (docs/global_planner.md). The
# only library that includes OMPL, and only in its .cpp.
add_library(hero_planners_global global_planner.cpp)
hero_target_defaults(hero_planners_global)
target_include_directories(hero_planners_global SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(hero_planners_global PUBLIC hero_maps_collision PRIVATE ${OMPL_LIBRARIES})
