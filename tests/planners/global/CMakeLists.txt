# Tests of the global planner (hero_planners_global) over the test tunnel's ground-truth map,
# hand-made maps and the recorded geb079 OctoMap.
hero_add_test(test_planners_global MODULE planners
  SOURCES test_global_planner.cpp
  LIBS hero_planners_global hero_sim_ground_truth octomap octomath)
target_compile_definitions(test_planners_global PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
