#include "apps/explore/explore_mission.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>

#include "estimation/yaml_map_reader.hpp"
#include "sim/sensors/lidar_model.hpp"

namespace hero::explore {
namespace {

using Reader = YamlMapReader<MissionError>;

}  // namespace

ExploreMission parseExploreMission(const std::string& yaml_text, const std::string& file) {
  const std::vector<std::string> mine = {"tree", "tick_rate_hz", "end_hold_s", "map_min_range_m",
                                         "exploration"};
  ExploreMission m;
  m.sim = fly::parseSimMission(yaml_text, file, mine, false);
  const YAML::Node root = YAML::Load(yaml_text);  // well-formed: parseSimMission read it
  Reader r(root, file, "");  // the top-level keys were checked there, the sections here
  const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
  const std::string tree = r.text("tree", true);
  m.tree_path =
      std::filesystem::path(tree).is_absolute() ? tree : (dir / tree).lexically_normal().string();
  if (!std::filesystem::is_regular_file(m.tree_path)) {
    r.failKey(r.get("tree"), "tree", "no such file: " + m.tree_path);
  }
  r.number("tick_rate_hz", m.tick_rate_hz, 0.1, 100.0);
  if (m.tick_rate_hz > m.sim.controller_rate_hz) {
    r.failKey(r.get("tick_rate_hz"), "tick_rate_hz",
              "faster than controller_rate_hz (" + std::to_string(m.sim.controller_rate_hz) +
                  " Hz): the tree is ticked on controller periods");
  }
  r.number("end_hold_s", m.end_hold_s, 0.0, 60.0);
  r.number("map_min_range_m", m.map_min_range_m, 0.3, 5.0);
  m.stack.map.min_range_m = m.map_min_range_m;
  planners::ExplorationParams& e = m.stack.exploration;
  r.section("exploration", [&](Reader& s) {
    s.number("max_duration_s", e.max_duration_s, 0.0, 86400.0);
    s.number("home_reserve_s", e.home_reserve_s, 0.0, 3600.0);
    s.number("min_gain_voxels", e.min_gain_voxels, 0.0, 1e6);
    s.number("cruise_speed_m_s", m.stack.cruise_speed_m_s, 0.05, 5.0);
  });
  // The budget counts the flight home at the speed the navigator flies.
  e.nominal_speed_m_s = m.stack.cruise_speed_m_s;
  // The LiDAR the simulation scans with is where the stack levels its corridor from.
  m.stack.T_body_sensor = sim::LidarParams{}.T_body_lidar;
  try {
    planners::validate(m.stack);
  } catch (const std::invalid_argument& ex) {
    throw MissionError(file + ": exploration: " + ex.what());
  }
  return m;
}

ExploreMission loadExploreMission(const std::string& path) {
  return parseExploreMission(fly::readMissionFile(path), path);
}

}  // namespace hero::explore
