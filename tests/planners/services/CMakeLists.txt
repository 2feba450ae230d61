# Tests of the MobilityStack (label planners): the stack stepped tick by tick with a kinematic
# stand-in for the vehicle in the simulated test tunnel, and closed loop with the flight controller
# on the simulated quadrotor (the tests link sim/, the library never does).
hero_add_test(test_planners_services MODULE planners
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mobility_stack.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_landing_keep_off.cpp
  LIBS hero_planners_services hero_sim_sensors hero_sim_world hero_sim_vehicle)
target_compile_definitions(test_planners_services PRIVATE
  HERO_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
