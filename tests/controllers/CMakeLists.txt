# Tests of the flight controllers (label: controllers), closed loop with the simulated quadrotor.
hero_add_test(test_controllers MODULE controllers
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_cascade_parts.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_flight_modes.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_autopilot_attitude.cpp
  LIBS hero_controllers hero_sim_vehicle)
# Counts heap allocations with a replaced global operator new, so it needs an executable of its own.
hero_add_test(test_controllers_no_alloc MODULE controllers
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_flight_controller_no_alloc.cpp
  LIBS hero_controllers hero_alloc_counter)
