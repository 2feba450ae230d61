# hero_runtime: one control period of the whole stack (StackStep), called by the lockstep
# simulator loop and by the onboard processes (ARCHITECTURE.md rule 3).
add_library(hero_runtime
  estimator_step.cpp
  executive_step.cpp
  stack_step.cpp
  bus_messages.cpp
  bus_scan.cpp
)
hero_target_defaults(hero_runtime)
target_link_libraries(hero_runtime
  PUBLIC hero_estimation hero_controllers hero_planners_services hero_executive hero_mobility_services
         hero_bt_domain hero_lcmtypes
  PRIVATE hero_bt_xml hero_sensor_checks pcl_common)
