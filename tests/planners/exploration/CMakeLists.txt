# Tests of the exploration planner on maps built from simulated scans (label: planners).
hero_add_test(test_planners_exploration MODULE planners
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_exploration_planner.cpp
  LIBS hero_planners_exploration hero_sim_sensors hero_sim_world octomap octomath)
target_compile_definitions(test_planners_exploration PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
