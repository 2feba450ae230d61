# hero_sim_vehicle: quadrotor dynamics, mixer, contact and battery for the simulator (Eigen only).
add_library(hero_sim_vehicle
  quadrotor_params.cpp
  mixer.cpp
  quadrotor.cpp
  battery_model.cpp
)
hero_target_defaults(hero_sim_vehicle)
target_link_libraries(hero_sim_vehicle PUBLIC Eigen3::Eigen)
