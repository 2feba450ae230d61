# hero_recorded: readers and writers of recorded data (TUM and EuRoC CSV trajectories, EuRoC IMU)
# and trajectory evaluation, for replay and for tests on real data. Eigen and yaml-cpp only.
add_library(hero_recorded
  text_fields.cpp
  trajectory_format.cpp
  trajectory_file.cpp
  tum.cpp
  euroc_trajectory.cpp
  euroc_imu.cpp
  trajectory_evaluation.cpp
)
hero_target_defaults(hero_recorded)
target_link_libraries(hero_recorded PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
