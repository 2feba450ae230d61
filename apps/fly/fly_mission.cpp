#include "apps/fly/fly_mission.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "estimation/yaml_map_reader.hpp"

namespace hero::fly {
namespace {

using Reader = YamlMapReader<MissionError>;
constexpr double kDeg = std::numbers::pi / 180.0;

struct TypeName {
  SegmentType type;
  const char* name;
};
constexpr TypeName kTypes[] = {
    {SegmentType::Takeoff, "takeoff"},
    {SegmentType::Hover, "hover"},
    {SegmentType::Waypoints, "waypoints"},
    {SegmentType::Velocity, "velocity"},
    {SegmentType::AltitudeHold, "altitude_hold"},
    {SegmentType::AttitudeLand, "attitude_land"},
    {SegmentType::OpenLoopLand, "open_loop_land"},
    {SegmentType::Wait, "wait"},
    {SegmentType::WallFollow, "wall_follow"},
    {SegmentType::LocalHover, "local_hover"},
};

Segment parseSegment(Reader& r, std::size_t index) {
  Segment s;
  s.line = r.node().Mark().line + 1;
  const std::string type = r.text("type", true);
  bool known = false;
  std::string names;
  for (const TypeName& t : kTypes) {
    names += std::string(names.empty() ? "" : ", ") + t.name;
    if (type == t.name) {
      s.type = t.type;
      known = true;
    }
  }
  if (!known)
    r.failKey(r.get("type"), "type", "unknown segment type '" + type + "' (" + names + ")");
  s.label = std::to_string(index) + " " + type;

  if (isTimed(s.type)) {
    r.number("duration_s", s.duration_s, 0.0, 3600.0);
    if (!r.get("duration_s")) r.fail(r.node(), "missing required key 'duration_s'");
  } else {
    r.number("timeout_s", s.timeout_s, 0.1, 3600.0);
  }
  double yaw_deg = 0.0;
  switch (s.type) {
    case SegmentType::Takeoff:
      r.number("height_m", s.height_m, 0.2, 100.0);
      r.number("climb_rate_m_s", s.climb_rate_m_s, 0.0, 5.0);
      break;
    case SegmentType::AltitudeHold:
      r.number("height_m", s.height_m, 0.2, 100.0);
      r.number("yaw_rate_deg_s", yaw_deg, -180.0, 180.0);
      s.yaw_rate_rad_s = yaw_deg * kDeg;
      break;
    case SegmentType::Hover:
      if (r.get("position_m")) s.position_m = r.vector3("position_m");
      if (r.get("yaw_deg")) {
        r.number("yaw_deg", yaw_deg, -360.0, 360.0);
        s.yaw_rad = yaw_deg * kDeg;
      }
      break;
    case SegmentType::Waypoints: {
      const YAML::Node points = r.require("points_m");
      if (!points.IsSequence() || points.size() == 0) {
        r.failKey(points, "points_m", "expected a non-empty list of [x, y, z]");
      }
      for (const auto& p : points) s.points_m.push_back(r.vector3(p, "points_m"));
      r.number("speed_m_s", s.speed_m_s, 0.05, 10.0);
      r.number("tolerance_m", s.tolerance_m, 0.02, 10.0);
      if (r.get("yaw_deg")) {
        r.number("yaw_deg", yaw_deg, -360.0, 360.0);
        s.yaw_rad = yaw_deg * kDeg;
      }
      break;
    }
    case SegmentType::Velocity:
      s.velocity_m_s = r.vector3("velocity_m_s");
      if (s.velocity_m_s.norm() > 10.0) {
        r.failKey(r.get("velocity_m_s"), "velocity_m_s", "faster than 10 m/s");
      }
      r.number("yaw_rate_deg_s", yaw_deg, -180.0, 180.0);
      s.yaw_rate_rad_s = yaw_deg * kDeg;
      break;
    case SegmentType::WallFollow: {
      r.number("duration_s", s.duration_s, 0.0, 3600.0);
      r.number("distance_m", s.distance_m, 0.0, 1e5);
      if (s.duration_s <= 0.0 && s.distance_m <= 0.0) {
        r.fail(r.node(), "wall_follow needs duration_s or distance_m (> 0)");
      }
      r.number("speed_m_s", s.speed_m_s, 0.05, 5.0);
      const std::string mode = r.text("mode", false);
      if (!mode.empty()) {
        if (const auto side = mobility::parseWallSide(mode)) {
          s.wall_mode = *side;
        } else {
          r.failKey(r.get("mode"), "mode", "expected centre, left or right, got '" + mode + "'");
        }
      }
      r.number("wall_distance_m", s.wall_distance_m, 0.3, 20.0);
      r.number("stop_distance_m", s.stop_distance_m, 0.5, 20.0);
      if (r.get("height_m")) {
        double h = 0.0;
        r.number("height_m", h, 0.2, 100.0);
        s.hold_height_m = h;
      }
      break;
    }
    case SegmentType::AttitudeLand:
    case SegmentType::OpenLoopLand:
    case SegmentType::Wait:
    case SegmentType::LocalHover:
      break;
  }
  return s;
}

}  // namespace

std::string readMissionFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MissionError(path + ": cannot open the mission file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* toString(SegmentType type) {
  for (const TypeName& t : kTypes) {
    if (t.type == type) return t.name;
  }
  return "?";
}

bool isTimed(SegmentType type) {
  return type == SegmentType::Hover || type == SegmentType::Velocity ||
         type == SegmentType::AltitudeHold || type == SegmentType::Wait ||
         type == SegmentType::LocalHover;
}

FlyMission parseSimMission(const std::string& yaml_text, const std::string& file,
                           const std::vector<std::string>& caller_keys, bool with_setpoints) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw MissionError(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw MissionError(file + ":1: expected a map (a mission)");

  // Keys the estimation and simulator loaders own.
  std::vector<std::string> theirs = {"resiliency", "stream_defaults", "streams", "emulated_streams",
                                     "environment"};
  theirs.insert(theirs.end(), caller_keys.begin(), caller_keys.end());
  FlyMission m;
  m.source = file;
  Reader r(root, file, "");
  m.name = r.text("name", true);
  const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
  const std::string world = r.text("world", true);
  m.world_path = std::filesystem::path(world).is_absolute()
                     ? world
                     : (dir / world).lexically_normal().string();
  double seed = 1.0;
  r.number("seed", seed, 0.0, 9.0e15);
  if (seed != std::floor(seed)) r.failKey(r.get("seed"), "seed", "expected a whole number");
  m.seed = static_cast<std::uint64_t>(seed);
  r.section("start", [&](Reader& s) {
    s.number("x_m", m.start_x_m, -1e5, 1e5);
    s.number("y_m", m.start_y_m, -1e5, 1e5);
    double yaw_deg = 0.0;
    s.number("yaw_deg", yaw_deg, -360.0, 360.0);
    m.start_yaw_rad = yaw_deg * kDeg;
  });
  r.number("max_duration_s", m.max_duration_s, 1.0, 86400.0);
  r.number("controller_rate_hz", m.controller_rate_hz, 50.0, 1000.0);
  r.number("csv_rate_hz", m.csv_rate_hz, 1.0, 1000.0);
  r.boolean("contact_sensor", m.contact_sensor);
  if (const YAML::Node list = r.get("imus")) {
    if (!list.IsSequence() || list.size() == 0 || list.size() > 8)
      r.failKey(list, "imus", "expected a list of 1 to 8 IMUs");
    m.imus.clear();
    r.list("imus", [&](Reader& s, std::size_t) {
      ImuSpec imu;
      imu.name = s.text("name", true);
      for (const auto& other : m.imus) {
        if (other.name == imu.name)
          s.failKey(s.get("name"), "name", "duplicate IMU name '" + imu.name + "'");
      }
      if (s.get("gyro_bias_rad_s")) {
        imu.initial_gyro_bias_rad_s = s.vector3("gyro_bias_rad_s");
        if (imu.initial_gyro_bias_rad_s.cwiseAbs().maxCoeff() > 1.0)
          s.failKey(s.get("gyro_bias_rad_s"), "gyro_bias_rad_s",
                    "expected at most 1 rad/s per axis");
      }
      if (s.get("accel_bias_m_s2")) {
        imu.initial_accel_bias_m_s2 = s.vector3("accel_bias_m_s2");
        if (imu.initial_accel_bias_m_s2.cwiseAbs().maxCoeff() > 5.0)
          s.failKey(s.get("accel_bias_m_s2"), "accel_bias_m_s2",
                    "expected at most 5 m/s^2 per axis");
      }
      m.imus.push_back(imu);
    });
  }
  const auto imuNamed = [&](const std::string& name) {
    for (const auto& imu : m.imus) {
      if (imu.name == name) return true;
    }
    return false;
  };
  std::string imu_names;
  for (const auto& imu : m.imus) imu_names += (imu_names.empty() ? "" : ", ") + imu.name;
  r.section("autopilot", [&](Reader& s) {
    m.autopilot_imu = s.text("imu", true);
    if (!imuNamed(m.autopilot_imu)) {
      s.failKey(s.get("imu"), "imu",
                "no IMU named '" + m.autopilot_imu + "' on the vehicle (imus: " + imu_names + ")");
    }
    s.number("accel_gain", m.autopilot_estimator.accel_gain, 1e-3, 100.0);
    s.number("aid_gain", m.autopilot_estimator.aid_gain, 1e-3, 100.0);
    s.number("bias_gain", m.autopilot_estimator.bias_gain, 1e-4, 100.0);
  });
  r.section("battery", [&](Reader& s) {
    sim::BatteryParams b;
    s.number("capacity_wh", b.capacity_wh, 1e-3, 1e5);
    s.number("initial_fraction", b.initial_fraction, 0.0, 1.0);
    s.number("rotor_radius_m", b.rotor_radius_m, 0.01, 5.0);
    s.number("figure_of_merit", b.figure_of_merit, 0.05, 1.0);
    s.number("air_density_kg_m3", b.air_density_kg_m3, 0.1, 10.0);
    s.number("avionics_w", b.avionics_w, 0.0, 1e4);
    m.battery = b;
  });
  r.list("operator", [&](Reader& s, std::size_t) {
    OperatorEvent e;
    s.number("at_s", e.at_s, 0.0, 86400.0);
    const std::string command = s.text("command", true);
    if (command == "abort") {
      e.command = bt::domain::OperatorCommand::Abort;
    } else if (command == "return_home") {
      e.command = bt::domain::OperatorCommand::ReturnHome;
    } else if (command == "resume") {
      e.command = bt::domain::OperatorCommand::Resume;
    } else {
      s.failKey(s.get("command"), "command",
                "expected abort, return_home or resume, got '" + command + "'");
    }
    if (!m.operator_commands.empty() && e.at_s < m.operator_commands.back().at_s) {
      s.failKey(s.get("at_s"), "at_s", "operator commands must be in time order");
    }
    m.operator_commands.push_back(e);
  });
  if (with_setpoints) {
    r.list("setpoints",
           [&](Reader& s, std::size_t i) { m.segments.push_back(parseSegment(s, i)); });
    if (m.segments.empty()) r.fail(root, "missing required key 'setpoints' (a non-empty list)");
  }
  r.finish(theirs);

  try {
    estimation::applyStreamDefaults(root, file, {"name"});
    std::vector<std::string> mine;
    for (const auto& kv : root) {
      const std::string key = kv.first.Scalar();
      if (key != "resiliency" && key != "streams") mine.push_back(key);
    }
    m.resiliency = estimation::parseResiliencyConfig(root, file, {}, mine);
  } catch (const estimation::ConfigError& e) {
    throw MissionError(e.what());
  }
  try {
    m.emulated_streams = sim::parseEmulatedStreams(yaml_text, file);
    m.environment = sim::parseEnvironment(yaml_text, file);
  } catch (const std::runtime_error& e) {
    throw MissionError(e.what());
  }

  // The IMUs HeRO, the faults and the inertial streams name are on the vehicle.
  const YAML::Node& croot = root;
  const auto imuNode = [&](const char* list, std::size_t i, const char* key) {
    const YAML::Node n = croot[list];
    if (n && n.IsSequence() && i < n.size() && n[i].IsMap() && n[i][key]) return n[i][key];
    return croot;
  };
  const auto failImu = [&](const YAML::Node& at, const std::string& where,
                           const std::string& name) {
    throw MissionError(file + ":" + std::to_string(at.Mark().line + 1) + ": " + where +
                       ": no IMU named '" + name + "' on the vehicle (imus: " + imu_names + ")");
  };
  const YAML::Node resiliency = croot["resiliency"];
  for (const std::string& source : m.resiliency.imu.sources) {
    if (!imuNamed(source)) {
      failImu(resiliency && resiliency["imu"] ? resiliency["imu"]["sources"] : croot,
              "resiliency.imu.sources", source);
    }
  }
  const std::string first_hero_imu =
      m.resiliency.imu.sources.empty() ? m.imus.front().name : m.resiliency.imu.sources.front();
  for (std::size_t i = 0; i < m.emulated_streams.size(); ++i) {
    auto& e = m.emulated_streams[i];
    if (e.imu.empty()) {
      e.imu = first_hero_imu;
    } else if (!imuNamed(e.imu)) {
      failImu(imuNode("emulated_streams", i, "imu"),
              "emulated_streams[" + std::to_string(i) + "].imu", e.imu);
    }
  }
  const YAML::Node env = croot["environment"];
  for (std::size_t i = 0; i < m.environment.sensor_faults.size(); ++i) {
    for (const std::string& name : m.environment.sensor_faults[i].imus) {
      if (imuNamed(name)) continue;
      const YAML::Node faults = env ? env["sensor_faults"] : YAML::Node();
      failImu(faults && faults.IsSequence() && i < faults.size() ? faults[i]["imu"] : croot,
              "environment.sensor_faults[" + std::to_string(i) + "].imu", name);
    }
  }

  // Every supervised stream is emulated, and every emulated stream supervised.
  std::set<std::string> emulated;
  for (const auto& e : m.emulated_streams) emulated.insert(e.name);
  for (const auto& s : m.resiliency.streams) {
    if (emulated.erase(s.name) == 0) {
      throw MissionError(file + ": stream '" + s.name +
                         "' is supervised (streams:) but not emulated (emulated_streams:)");
    }
  }
  if (!emulated.empty()) {
    throw MissionError(file + ": emulated stream '" + *emulated.begin() +
                       "' has no supervision entry under streams:");
  }
  return m;
}

FlyMission parseFlyMission(const std::string& yaml_text, const std::string& file) {
  return parseSimMission(yaml_text, file, {}, true);
}

FlyMission loadFlyMission(const std::string& path) {
  return parseFlyMission(readMissionFile(path), path);
}

}  // namespace hero::fly
