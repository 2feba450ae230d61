# Tests of the Local behaviours (hero_planners_local), label planners: simulated scans in the
# shipped worlds (the tests may link sim/, the library never does).
hero_add_test(test_planners_local MODULE planners
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_corridor_estimator.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_near_rock.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_wall_follower.cpp
  LIBS hero_planners_local hero_sim_sensors hero_sim_world)
target_compile_definitions(test_planners_local PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
# Counts heap allocations with a replaced global operator new, so it needs an executable of its own.
hero_add_test(test_planners_local_no_alloc MODULE planners
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_corridor_no_alloc.cpp
  LIBS hero_planners_local hero_sim_sensors hero_sim_world hero_alloc_counter)
target_compile_definitions(test_planners_local_no_alloc PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
