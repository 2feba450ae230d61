# hero_controllers: the flight-control cascade and the landing profiles. Depends on Eigen and the
# estimator's state types (hero_estimation) only; never on the simulator.
add_library(hero_controllers
  names.cpp
  controller_params.cpp
  thrust_vector.cpp
  attitude_control.cpp
  touchdown_detector.cpp
  attitude_estimator.cpp
  flight_controller.cpp
)
hero_target_defaults(hero_controllers)
target_link_libraries(hero_controllers PUBLIC Eigen3::Eigen hero_estimation)
