# hero_planners_local: the Local service's behaviours from one LiDAR scan, without a position
# (corridor estimation, wall following / centring, obstacle stop, hover) and the rock near the
# vehicle a blind landing keeps off. docs/local_behaviors.md. PCL is seen only by the .cpp files
# that read a cloud; the headers forward-declare it.
add_library(hero_planners_local
  corridor_estimator.cpp
  near_rock.cpp
  scan_coherence.cpp
  wall_follower.cpp
)
hero_target_defaults(hero_planners_local)
target_link_libraries(hero_planners_local
  PUBLIC hero_estimation hero_controllers hero_mobility_services Eigen3::Eigen
  PRIVATE pcl_common)

