# hero_planners_local: the Local service's behaviours from one LiDAR scan, without a position
# (corridor estimation, wall following / centring, obstacle stop, hover). docs/local_behaviors.md.
# PCL is seen only by corridor_estimator.cpp; the headers forward-declare the cloud.
add_library(hero_planners_local
  corridor_estimator.cpp
  wall_follower.cpp
)
hero_target_defaults(hero_planners_local)
target_link_libraries(hero_planners_local
  PUBLIC hero_estimation hero_controllers hero_mobility_services Eigen3::Eigen
  PRIVATE pcl_common)

