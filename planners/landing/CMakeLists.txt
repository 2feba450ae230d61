# hero_planners_landing: the attitude-only and open-loop landing profiles the executive steps; they
# command the flight controller's landing modes (docs/landing_profiles.md).
add_library(hero_planners_landing
  attitude_landing.cpp
  open_loop_landing.cpp
)
hero_target_defaults(hero_planners_landing)
target_link_libraries(hero_planners_landing
  PUBLIC hero_estimation hero_controllers hero_planners_local)
