# apps/: the command-line programs, and the libraries that wire files and processes to the logic.
add_library(hero_replay
  replay/replay_config.cpp
  replay/derived_recording.cpp
  replay/replayed_stream.cpp
  replay/replay_runner.cpp
  replay/replay_report.cpp
)
hero_target_defaults(hero_replay)
target_link_libraries(hero_replay PUBLIC hero_estimation hero_recorded PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# hero_fly: the lockstep simulation of `hero fly` (mission files, runner, run folder).
add_library(hero_fly
  fly/fly_mission.cpp
  fly/sim_loop.cpp
  fly/fly_runner.cpp
  fly/fly_report.cpp
)
hero_target_defaults(hero_fly)
target_link_libraries(hero_fly
  PUBLIC hero_runtime hero_estimation hero_controllers hero_sim_world hero_sim_vehicle
         hero_sim_environment hero_sim_odometry hero_sim_sensors hero_planners_local
         hero_planners_landing
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# hero_explore: the lockstep run of `hero explore` (the mission tree on the real mobility services
# in the simulated mine).
add_library(hero_explore
  explore/explore_mission.cpp
  explore/explore_runner.cpp
  explore/explore_report.cpp
  explore/explore_plot.cpp
  explore/run_lcm_log.cpp
)
hero_target_defaults(hero_explore)
target_link_libraries(hero_explore
  PUBLIC hero_fly hero_planners_services
  PRIVATE hero_bt_observers hero_mobility_services hero_estimation_lcm yaml-cpp
          nlohmann_json::nlohmann_json)

# hero_campaign: seeded fault campaigns of explore runs (expansion, fault draws, the report over
# run folders); the process pool is the command's.
add_library(hero_campaign
  campaign/campaign_spec.cpp
  campaign/fault_draw.cpp
  campaign/campaign_plan.cpp
  campaign/run_outcome.cpp
  campaign/campaign_report.cpp
)
hero_target_defaults(hero_campaign)
target_link_libraries(hero_campaign
  PUBLIC hero_explore hero_sim_world
  PRIVATE hero_lcmtypes yaml-cpp nlohmann_json::nlohmann_json)

add_executable(hero
  hero/main.cpp
  hero/arguments.cpp
  hero/replay_command.cpp
  hero/export_map_command.cpp
  hero/fly_command.cpp
  hero/explore_command.cpp
  hero/campaign_command.cpp
  hero/stop_signal.cpp
)
hero_target_defaults(hero)
target_link_libraries(hero PRIVATE hero_replay hero_fly hero_explore hero_campaign hero_sim_ground_truth
                           nlohmann_json::nlohmann_json)
add_subdirectory(hero_tree)
