# Tests of the mine worlds (hero_sim_world) against the shipped missions/worlds files.
hero_add_test(test_sim_world MODULE sim
  SOURCES test_mine_world_loading.cpp test_mine_world_geometry.cpp
  LIBS hero_sim_world)
target_compile_definitions(test_sim_world PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
# deep_mine on its own: its load and flood fills stay out of test_sim_world's process.
hero_add_test(test_sim_world_deep_mine MODULE sim
  SOURCES test_deep_mine.cpp
  LIBS hero_sim_world)
target_compile_definitions(test_sim_world_deep_mine PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
