# Tests of the landing profiles (hero_planners_landing), label planners: the profiles step the real
# flight controller flying the simulated quadrotor (tests/controllers/closed_loop.hpp's bench).
hero_add_test(test_planners_landing MODULE planners
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_landing_profiles.cpp
  LIBS hero_planners_landing hero_sim_vehicle)
