// Parsing of the mission's `emulated_streams:` list: each entry a name, a kind and overrides of
// that kind's defaults. Unknown keys are errors; errors name file:line: key.path.
#include <yaml-cpp/yaml.h>

#include <set>

#include "estimation/yaml_map_reader.hpp"
#include "sim/environment/mission_yaml.hpp"
#include "sim/odometry/emulated_spec_check.hpp"
#include "sim/odometry/emulated_stream.hpp"

namespace hero::sim {
namespace {

using MapReader = YamlMapReader<EnvironmentError>;

constexpr double kBig = 1e6;

EmulatedKind readKind(MapReader& r) {
  const std::string kind = r.text("kind", true);
  for (EmulatedKind k : {EmulatedKind::Vio, EmulatedKind::Lio, EmulatedKind::Flow}) {
    if (kind == emulatedKindName(k)) return k;
  }
  r.failKey(r.node()["kind"], "kind", "unknown kind '" + kind + "' (expected vio, lio or flow)");
}

void readOverrides(MapReader& r, EmulatedStreamSpec& s) {
  r.number("rate_hz", s.rate_hz, 1e-3, 1e4);
  double latency_s = toSeconds(s.latency_us);
  r.number("latency_s", latency_s, 0.0, 10.0);
  s.latency_us = fromSeconds(latency_s);
  r.section("noise", [&](MapReader& n) {
    n.number("position_m", s.noise.position_m, 0.0, kBig);
    n.number("attitude_rad", s.noise.attitude_rad, 0.0, kBig);
    n.number("velocity_m_s", s.noise.velocity_m_s, 0.0, kBig);
    n.number("angular_rate_rad_s", s.noise.angular_rate_rad_s, 0.0, kBig);
    n.number("height_m", s.noise.height_m, 0.0, kBig);
  });
  r.section("drift", [&](MapReader& d) {
    d.number("position_m_per_sqrt_s", s.drift.position_m_per_sqrt_s, 0.0, kBig);
    d.number("yaw_rad_per_sqrt_s", s.drift.yaw_rad_per_sqrt_s, 0.0, kBig);
    d.number("scale_sigma", s.drift.scale_sigma, 0.0, 1.0);
    d.number("covariance_horizon_s", s.drift.covariance_horizon_s, 1e-3, kBig);
  });
  r.section("failure", [&](MapReader& f) {
    EmulatedFailure& x = s.failure;
    f.number("dust_clear", x.dust_clear, 0.0, 1.0);
    f.number("dust_opaque", x.dust_opaque, 0.0, 1.0);
    f.number("light_min", x.light_min, 0.0, 1.0);
    f.number("light_full", x.light_full, 0.0, 1.0);
    f.number("texture_min", x.texture_min, 0.0, 1.0);
    f.number("texture_full", x.texture_full, 0.0, 1.0);
    f.number("degraded_quality", x.degraded_quality, 0.0, 1.0);
    f.number("lost_quality", x.lost_quality, 0.0, 1.0);
    f.number("lost_after_s", x.lost_after_s, 0.0, kBig);
    f.number("max_sensor_gap_s", x.max_sensor_gap_s, 0.0, kBig);
    f.number("drift_exponent", x.drift_exponent, 0.0, 10.0);
    f.number("max_height_m", x.max_height_m, 0.0, kBig);
  });
  r.section("metrics", [&](MapReader& m) {
    m.number("nominal_features", s.metrics.nominal_features, 0.0, kBig);
    m.number("nominal_fitness", s.metrics.nominal_fitness, 0.0, kBig);
    m.number("nominal_degeneracy", s.metrics.nominal_degeneracy, 0.0, 1.0);
  });
  r.section("reinit", [&](MapReader& i) {
    EmulatedReinit& x = s.reinit;
    i.number("init_time_s", x.init_time_s, 0.0, kBig);
    i.number("max_dust", x.max_dust, 0.0, 1.0);
    i.number("min_light", x.min_light, 0.0, 1.0);
    i.number("min_texture", x.min_texture, 0.0, 1.0);
    i.number("max_speed_m_s", x.max_speed_m_s, 0.0, kBig);
    i.boolean("auto", x.auto_reinit);
  });
}

}  // namespace

std::vector<EmulatedStreamSpec> parseEmulatedStreams(const std::string& mission_yaml_text,
                                                     const std::string& file) {
  std::vector<EmulatedStreamSpec> specs;
  const YAML::Node list = missionKey(mission_yaml_text, file, "emulated_streams");
  if (list.IsNull()) return specs;
  if (!list.IsSequence()) {
    throw EnvironmentError(file + ":" + std::to_string(list.Mark().line + 1) +
                           ": emulated_streams: expected a list");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader r(list[i], file, "emulated_streams[" + std::to_string(i) + "]");
    const std::string name = r.text("name", true);
    if (!names.insert(name).second) {
      r.failKey(r.node()["name"], "name", "duplicate stream name '" + name + "'");
    }
    EmulatedStreamSpec spec = defaultSpec(readKind(r), name);
    if (r.node()["imu"]) spec.imu = r.text("imu", true);
    readOverrides(r, spec);
    r.finish();
    const std::string problem = checkEmulatedSpec(spec);
    if (!problem.empty()) r.fail(r.node(), problem);
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace hero::sim
