# hero_estimation: the resiliency logic (Eigen and yaml-cpp only; PCL/OpenCV stay in sensor_checks).
add_library(hero_estimation
  names.cpp
  stream_config.cpp
  checks/chi_square.cpp
  checks/consistency_check.cpp
  checks/divergence_check.cpp
  checks/imu_health.cpp
  checks/imu_vote.cpp
  checks/jump_check.cpp
  checks/metrics_check.cpp
  checks/rate_check.cpp
  checks/validity_check.cpp
  stream_supervisor.cpp
  stream_selector.cpp
  transform_manager.cpp
  consensus_anchors.cpp
  frames/sensor_to_body.cpp
  frames/rotation_alignment.cpp
  frames/imu_trace.cpp
  frames/gravity_direction.cpp
  frames/frame_monitor.cpp
  imu/pose_imu_filter.cpp
  resiliency_logic.cpp
)
hero_target_defaults(hero_estimation)
target_link_libraries(hero_estimation PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)

foreach(sub recorded sensor_checks lcm_edge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
