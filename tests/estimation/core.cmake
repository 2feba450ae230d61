# Tests of the resiliency logic core (hero_estimation).
hero_add_test(test_estimation_core MODULE estimation
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test_stream_config.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_validity_check.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_rate_check.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_sample_checks.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_consistency_check.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_stream_supervisor.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_transform_manager.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_resiliency_logic.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_resiliency_dead_reckoning.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_frames.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_imu_vote.cpp
  LIBS hero_estimation yaml-cpp)
# Counts heap allocations with a replaced global operator new, so it needs an executable of its own.
hero_add_test(test_estimation_no_alloc MODULE estimation
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_resiliency_no_alloc.cpp
  LIBS hero_estimation hero_alloc_counter)
