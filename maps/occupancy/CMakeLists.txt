#hero_maps_occupancy : the occupancy map built from LiDAR scans(OctoMap, PCL voxel filter) and its
#frontiers(docs / maps.md).OctoMap and PCL filters are included only by its.cpp files.
add_library(hero_maps_occupancy occupancy_map.cpp frontiers.cpp)
    hero_target_defaults(hero_maps_occupancy)
#estimation 's LidarPoint (a header of hero_sensor_checks) is the scan' s point type.
        target_link_libraries(hero_maps_occupancy PUBLIC Eigen3::Eigen hero_sensor_checks PRIVATE
                                  octomap octomath pcl_filters pcl_common)
