# Tests of the simulated quadrotor (hero_sim_vehicle), label: sim.
hero_add_test(test_sim_vehicle MODULE sim
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mixer.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_quadrotor_dynamics.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_quadrotor_contact.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_battery_model.cpp
  LIBS hero_sim_vehicle)
# Counts heap allocations with a replaced global operator new, so it needs an executable of its own.
hero_add_test(test_sim_vehicle_no_alloc MODULE sim
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_quadrotor_no_alloc.cpp
  LIBS hero_sim_vehicle hero_alloc_counter)
