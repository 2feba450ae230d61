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

# hero campaign: campaign files, expansion and fault draws, generated missions, the report over
# hand-made run folders (test_campaign); whole campaigns of short explore runs made by
# `hero campaign -j 2`, stopped by SIGTERM, and made by GNU parallel from commands.txt with the
# same campaign.json (test_campaign_runs, which runs the hero binary).
hero_add_test(test_campaign MODULE apps
  SOURCES test_campaign.cpp
  LIBS hero_campaign hero_lcmtypes nlohmann_json::nlohmann_json)
target_compile_definitions(test_campaign PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(test_campaign_runs test_campaign_runs.cpp)
hero_target_defaults(test_campaign_runs)
target_link_libraries(test_campaign_runs PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gmock
                                                 GTest::gtest_main)
target_compile_definitions(test_campaign_runs PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HERO_BINARY="$<TARGET_FILE:hero>"
                           CAMPAIGN_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/campaign_runs")
add_dependencies(test_campaign_runs hero)
# The GNU-parallel run compares its campaign.json with the one `hero campaign -j 2` made.
foreach(name TwoWorkersMakeEveryRunAndReport GnuParallelFromCommandsTxtGivesTheSameCampaignJson
             SigtermStopsTheRunsAndReportsTheFinishedOnesAsIncomplete)
  add_test(NAME CampaignRuns.${name} COMMAND test_campaign_runs --gtest_filter=CampaignRuns.${name})
  set_tests_properties(CampaignRuns.${name} PROPERTIES LABELS apps TIMEOUT 120)
endforeach()
set_tests_properties(CampaignRuns.TwoWorkersMakeEveryRunAndReport PROPERTIES FIXTURES_SETUP campaign_j2)
set_tests_properties(CampaignRuns.GnuParallelFromCommandsTxtGivesTheSameCampaignJson PROPERTIES
                     FIXTURES_REQUIRED campaign_j2)

# SIGINT / SIGTERM during hero explore and hero fly: the hero binary stopped mid-run leaves a
# complete run folder (test_signals).
add_executable(test_signals test_signals.cpp)
hero_target_defaults(test_signals)
target_link_libraries(test_signals PRIVATE hero_lcmtypes nlohmann_json::nlohmann_json GTest::gtest
                                           GTest::gtest_main)
target_compile_definitions(test_signals PRIVATE HERO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HERO_BINARY="$<TARGET_FILE:hero>"
                           SIGNALS_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/signals")
add_dependencies(test_signals hero)
foreach(name SigtermEndsHeroExploreWithACompleteRunFolder SigintEndsHeroFlyWithACompleteRunFolder)
  add_test(NAME Signals.${name} COMMAND test_signals --gtest_filter=Signals.${name})
  set_tests_properties(Signals.${name} PROPERTIES LABELS apps TIMEOUT 120)
endforeach()
