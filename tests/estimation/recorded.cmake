# Recorded-data readers and trajectory evaluation (hero_recorded).
hero_add_test(test_recorded MODULE estimation
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test_recorded_tum.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_recorded_trajectory_file.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_recorded_euroc_imu.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_recorded_trajectory_evaluation.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_recorded_real_data.cpp
  LIBS hero_recorded)
