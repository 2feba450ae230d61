// Parsing of the mission's `environment:` key. Errors name file:line: key.path, and unknown keys
// are errors, so a typo never silently leaves a fault out.
#include <yaml-cpp/yaml.h>

#include <set>

#include "estimation/yaml_map_reader.hpp"
#include "sim/environment/environment.hpp"
#include "sim/environment/mission_yaml.hpp"

namespace hero::sim {
namespace {

using MapReader = YamlMapReader<EnvironmentError>;

constexpr double kMaxTimeS = 1e6;

TimeUs seconds(MapReader& r, const std::string& key, TimeUs fallback_us) {
  double v = fallback_us == kForeverUs ? -1.0 : toSeconds(fallback_us);
  r.number(key, v, 0.0, kMaxTimeS);
  return v < 0.0 ? kForeverUs : fromSeconds(v);
}

// Exactly one of `sphere:` / `box:`, or neither (everywhere).
Region readRegion(MapReader& r) {
  Region region;
  const bool sphere = r.node()["sphere"].IsDefined();
  const bool box = r.node()["box"].IsDefined();
  if (sphere && box) r.fail(r.node(), "give either 'sphere' or 'box', not both");
  r.section("sphere", [&](MapReader& s) {
    const Eigen::Vector3d center = s.vector3("center");
    const double radius_m = s.toNumber(s.require("radius_m"), "radius_m", 0.0, 1e5);
    double edge_m = 0.0;
    s.number("edge_m", edge_m, 0.0, 1e5);
    region = Region::sphere(center, radius_m, edge_m);
  });
  r.section("box", [&](MapReader& s) {
    const Eigen::Vector3d lo = s.vector3("min");
    const Eigen::Vector3d hi = s.vector3("max");
    if (!(lo.array() < hi.array()).all()) {
      s.failKey(s.node()["max"], "max", "must exceed min on every axis");
    }
    double edge_m = 0.0;
    s.number("edge_m", edge_m, 0.0, 1e5);
    region = Region::box(lo, hi, edge_m);
  });
  return region;
}

TimeWindow readWindow(MapReader& r) {
  TimeWindow w;
  w.start_us = seconds(r, "start_s", 0);
  w.duration_us = seconds(r, "duration_s", kForeverUs);
  return w;
}

// The optional name (unique within its list, for messages and plots) and the region of an entry.
void readNamedRegion(MapReader& r, std::set<std::string>& names, std::string& name,
                     Region& region) {
  name = r.text("name", false);
  if (!name.empty() && !names.insert(name).second) {
    r.failKey(r.node()["name"], "name", "duplicate name '" + name + "'");
  }
  region = readRegion(r);
}

// Darkness and featureless entries: a named region, a time window and a scale in [0, 1].
template <typename Entry>
void readScaledRegions(MapReader& r, const std::string& key, const std::string& scale_key,
                       double Entry::*scale, std::vector<Entry>& out) {
  std::set<std::string> names;
  r.list(key, [&](MapReader& s, std::size_t) {
    Entry e;
    readNamedRegion(s, names, e.name, e.region);
    e.window = readWindow(s);
    s.number(scale_key, e.*scale, 0.0, 1.0);
    out.push_back(std::move(e));
  });
}

}  // namespace

EnvironmentSpec parseEnvironment(const std::string& mission_yaml_text, const std::string& file) {
  EnvironmentSpec spec;
  const YAML::Node node = missionKey(mission_yaml_text, file, "environment");
  if (node.IsNull()) return spec;
  MapReader r(node, file, "environment");

  std::uint32_t seed = 0;
  r.count("seed", seed, 4294967295u);
  spec.seed = seed;

  r.section("rotor_wash", [&](MapReader& s) {
    RotorWash& w = spec.rotor_wash;
    s.number("floor_dust", w.floor_dust, 0.0, 1.0);
    s.number("onset_height_m", w.onset_height_m, 0.0, 100.0);
    s.number("full_height_m", w.full_height_m, 0.0, 100.0);
    s.number("rise_s", w.rise_s, 1e-3, 1e4);
    s.number("settle_s", w.settle_s, 1e-3, 1e4);
    s.number("radius_m", w.radius_m, 0.01, 1e3);
    if (w.onset_height_m <= w.full_height_m) {
      s.fail(s.node(), "onset_height_m must exceed full_height_m");
    }
  });

  std::set<std::string> names;
  r.list("dust_clouds", [&](MapReader& s, std::size_t) {
    DustCloud c;
    readNamedRegion(s, names, c.name, c.region);
    c.start_us = seconds(s, "start_s", 0);
    s.number("rise_s", c.rise_s, 0.0, kMaxTimeS);
    s.number("hold_s", c.hold_s, 0.0, kMaxTimeS);
    s.number("settle_s", c.settle_s, 0.0, kMaxTimeS);
    s.number("peak_density", c.peak_density, 0.0, 1.0);
    spec.dust_clouds.push_back(std::move(c));
  });
  readScaledRegions(r, "darkness", "light_scale", &DarknessRegion::light_scale, spec.darkness);
  readScaledRegions(r, "featureless", "texture_scale", &FeaturelessRegion::texture_scale,
                    spec.featureless);
  r.list("sensor_faults", [&](MapReader& s, std::size_t) {
    SensorFault f;
    const std::string sensor = s.text("sensor", true);
    const std::optional<SensorId> id = parseSensorName(sensor);
    if (!id) {
      s.failKey(s.node()["sensor"], "sensor",
                "unknown sensor '" + sensor +
                    "' (expected imu, lidar, range_finder, stereo_camera or up_camera)");
    }
    f.sensor = *id;
    f.window = readWindow(s);
    s.number("rate_factor", f.rate_factor, 0.0, 1.0);
    if (const YAML::Node n = s.get("imu")) {
      if (f.sensor != SensorId::Imu) s.failKey(n, "imu", "only a fault of sensor imu names an IMU");
      // One name, or a list of the IMUs it takes together.
      if (n.IsScalar() && !n.Scalar().empty()) {
        f.imus.push_back(n.Scalar());
      } else if (n.IsSequence() && n.size() > 0) {
        for (const auto& e : n) {
          if (!e.IsScalar() || e.Scalar().empty()) s.failKey(n, "imu", "expected IMU names");
          f.imus.push_back(e.Scalar());
        }
      } else {
        s.failKey(n, "imu", "expected an IMU name or a list of IMU names");
      }
    }
    spec.sensor_faults.push_back(f);
  });
  r.finish();
  return spec;
}

}  // namespace hero::sim
