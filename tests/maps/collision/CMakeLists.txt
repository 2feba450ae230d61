# Tests of the collision world (hero_maps_collision) over the test tunnel's ground-truth map.
hero_add_test(test_maps_collision MODULE maps
  SOURCES test_collision_world.cpp
  LIBS hero_maps_collision hero_sim_ground_truth octomap octomath)
target_compile_definitions(test_maps_collision PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
