# Tests of apps/: the replay library (configuration, replayed streams, the figures on real EuRoC data).
hero_add_test(test_replay MODULE apps
  SOURCES test_replay_config.cpp test_replayed_stream.cpp test_replay_euroc.cpp test_replay_mixed.cpp
  LIBS hero_replay)
target_compile_definitions(test_replay PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hero fly: mission files, and closed-loop flights in the simulated mine with emulated odometry,
# the resiliency logic and the flight controller in the loop.
hero_add_test(test_fly MODULE apps
  SOURCES test_fly_mission.cpp test_fly_flights.cpp
  LIBS hero_fly nlohmann_json::nlohmann_json)
target_compile_definitions(test_fly PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# hero explore: mission files, and whole runs of the mission tree on the real mobility services in
# the simulated mine (calm exploration, a dust blast with landing and resume, repeated blasts until
# the recoveries are spent).
hero_add_test(test_explore MODULE apps
  SOURCES test_explore_mission.cpp test_explore_runs.cpp test_explore_outputs.cpp
  LIBS hero_explore hero_lcmtypes hero_bt_xml)
target_compile_definitions(test_explore PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
