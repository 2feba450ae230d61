# Tests of the stack's control period (label: runtime), tick by tick.
hero_add_test(test_runtime MODULE runtime
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_stack_step.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_step_halves.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/test_bus_messages.cpp
  LIBS hero_runtime hero_sim_sensors)
