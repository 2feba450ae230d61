#pragma once
// A `hero explore` mission: the simulation set-up of a hero fly mission (world, start, vehicle,
// estimation stack, environment and its faults; apps/fly/fly_mission.hpp) flown by a mission tree
// on the real mobility services instead of a list of setpoints. Format: docs/hero_explore.md.
#include <string>

#include "apps/fly/fly_mission.hpp"
#include "planners/services/mobility_stack.hpp"

namespace hero::explore {

using fly::MissionError;

struct ExploreMission {
  fly::FlyMission sim;    // no setpoints
  std::string tree_path;  // absolute
  // The tree is ticked this often, [0.1, 100] Hz and at most the controller rate (ticks happen on
  // controller periods).
  double tick_rate_hz = 10.0;
  // The mobility services (map, frontiers, planners, local behaviors, landings); the mission file
  // sets the exploration budget and the cruise speed, the rest are the defaults.
  planners::MobilityStackParams stack;
  // Returns closer than this are not mapped, [0.3, 5] m: the simulated LiDAR's dust returns lie
  // within 1 m (sim::LidarParams::dust_near_range_max_m), and a dust cloud mapped as rock around
  // the vehicle would leave the planner no free start.
  double map_min_range_m = 1.0;
  // After the tree has finished, the run goes on this long, [0, 60] s, so a landing the tree ended
  // on is seen to its end (motors off, at rest).
  double end_hold_s = 3.0;
};

// Parses a mission; `file` labels messages and relative paths (world, tree) resolve against its
// directory. Throws MissionError naming file:line: key and what was expected.
ExploreMission parseExploreMission(const std::string& yaml_text, const std::string& file);
ExploreMission loadExploreMission(const std::string& path);

}  // namespace hero::explore
