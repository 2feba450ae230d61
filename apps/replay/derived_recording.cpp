#include "apps/replay/derived_recording.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>
#include <sstream>

#include "estimation/recorded/euroc_trajectory.hpp"
#include "estimation/recorded/tum.hpp"
#include "estimation/stream_config.hpp"
#include "estimation/yaml_map_reader.hpp"

namespace hero::replay {

using estimation::ConfigError;
using estimation::StampedPose;
using estimation::TimeUnit;
using estimation::TrajectoryFormat;
using MapReader = YamlMapReader<ConfigError>;

std::string deriveRecordingText(const std::vector<StampedPose>& recording,
                                const DerivedRecording& d) {
  std::vector<StampedPose> out;
  out.reserve(recording.size() + recording.size() / std::max<std::size_t>(d.duplicate_every, 1));
  std::mt19937 rng(d.seed);
  std::uniform_real_distribution<double> interval(1.0 / d.max_hz, 1.0 / d.min_hz);
  const TimeUs first_us = recording.empty() ? 0 : recording.front().stamp_us;
  TimeUs next_us = first_us;
  std::size_t published = 0;
  for (const StampedPose& body : recording) {
    if (d.irregular) {
      if (body.stamp_us < next_us) continue;
      next_us = body.stamp_us + fromSeconds(interval(rng));
      if (d.hole_every_s > 0.0) {
        const double since_s = toSeconds(body.stamp_us - first_us);
        const double phase = std::fmod(since_s, d.hole_every_s);
        if (since_s >= d.hole_every_s && phase < d.hole_s) continue;
      }
    }
    StampedPose p = body;
    if (d.publish_sensor) {
      p.p = body.p + body.q * d.sensor.p_body_sensor;
      p.q = (body.q * d.sensor.q_body_sensor).normalized();
    }
    if (d.rotate_world) {
      p.p = d.q_world * p.p;
      p.q = (d.q_world * p.q).normalized();
    }
    out.push_back(p);
    ++published;
    if (d.duplicate_every > 0 && published % d.duplicate_every == 0) out.push_back(p);
  }
  std::ostringstream text;
  if (d.write_as == TrajectoryFormat::EurocCsv) {
    estimation::writeEurocTrajectory(text, out);
  } else {
    estimation::writeTum(text, out, d.time_unit);
  }
  return text.str();
}

const char* derivedExtension(const DerivedRecording& d) {
  return d.write_as == TrajectoryFormat::EurocCsv ? ".csv" : ".tum";
}

DerivedRecording parseDerivedRecording(const YAML::Node& node, const std::string& file,
                                       const std::string& where, const std::string& data_dir) {
  DerivedRecording d;
  MapReader r(node, file, where);
  if (const YAML::Node sensor = r.get("publish_sensor")) {
    d.sensor = estimation::parseSensorToBody(sensor, file, where + ".publish_sensor", data_dir);
    d.publish_sensor = true;
  }
  r.section("world_rotation", [&](MapReader& w) {
    const Eigen::Vector3d axis = w.vector3("axis");
    double angle_deg = 0.0;
    w.number("angle_deg", angle_deg, -360.0, 360.0);
    if (axis.norm() < 1e-9) w.failKey(w.get("axis"), "axis", "expected a non-zero axis");
    d.q_world = Eigen::Quaterniond(Eigen::AngleAxisd(angle_deg * M_PI / 180.0, axis.normalized()));
    d.rotate_world = true;
  });
  r.section("irregular_rate", [&](MapReader& k) {
    d.irregular = true;
    k.number("min_hz", d.min_hz, 0.1, 1e4);
    k.number("max_hz", d.max_hz, 0.1, 1e4);
    k.number("hole_every_s", d.hole_every_s, 0.0, 1e6);
    k.number("hole_s", d.hole_s, 0.0, 60.0);
    k.count("seed", d.seed, 1u << 31);
    if (d.max_hz < d.min_hz) k.fail(k.node(), "max_hz must not be below min_hz");
    if (d.hole_every_s > 0.0 && d.hole_s >= d.hole_every_s)
      k.fail(k.node(), "hole_s must be shorter than hole_every_s");
  });
  std::uint32_t every = 0;
  r.count("duplicate_every", every, 1u << 31);
  d.duplicate_every = every;
  r.section("write_as", [&](MapReader& w) {
    const std::string format = w.text("format", false);
    if (!format.empty()) {
      const auto f = estimation::trajectoryFormatFromName(format);
      if (!f)
        w.failKey(w.get("format"), "format", "expected tum or euroc_csv, got '" + format + "'");
      d.write_as = *f;
    }
    const std::string unit = w.text("time_unit", false);
    if (!unit.empty()) {
      const auto u = estimation::timeUnitFromName(unit);
      if (!u) w.failKey(w.get("time_unit"), "time_unit", "expected s or ns, got '" + unit + "'");
      d.time_unit = *u;
    }
    if (d.write_as == TrajectoryFormat::EurocCsv && d.time_unit == TimeUnit::Seconds &&
        !unit.empty())
      w.failKey(w.get("time_unit"), "time_unit", "EuRoC CSV stamps are always in ns");
    if (d.write_as == TrajectoryFormat::EurocCsv) d.time_unit = TimeUnit::Nanoseconds;
  });
  r.finish();
  return d;
}

}  // namespace hero::replay
