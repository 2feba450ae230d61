# Tests of the occupancy map and its frontiers (hero_maps_occupancy) on scans simulated in the
# shipped worlds, label: maps.
hero_add_test(test_maps_occupancy MODULE maps
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_occupancy_map.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_frontiers.cpp
  LIBS hero_maps_occupancy hero_sim_sensors hero_sim_world octomap octomath)
target_compile_definitions(test_maps_occupancy PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
