# hero_planners_local: the Local service's behaviours from one LiDAR scan, without a position
# (corridor estimation, wall following / centring, obstacle stop, hover). docs/local_behaviors.md.
# PCL is seen only by corridor_estimator.cpp; the headers forward-declare the cloud.
add_library(hero_planners_local
  corridor_estimator.cpp
  wall_follower.cpp
)
hero_target_defaults(hero_planners_local)
target_link_libraries(hero_planners_local
  PUBLIC hero_estimation hero_controllers Eigen3::Eigen
  PRIVATE pcl_common)

# `hero fly` (apps/fly) flies these behaviours closed loop. Its library is declared in
# apps/CMakeLists.txt, which this module does not own; the link is added once that file has been
# read (the end of the top-level directory).
function(hero_link_planners_into_fly)
  if(TARGET hero_fly)
    target_link_libraries(hero_fly PUBLIC hero_planners_local hero_planners_landing)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL hero_link_planners_into_fly)
