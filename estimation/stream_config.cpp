// YAML loading of the resiliency configuration. Every error names the file, the line and the key,
// and unknown keys are errors so that a typo never silently leaves a default in place.
#include "estimation/stream_config.hpp"

#include "estimation/yaml_map_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <set>
#include <sstream>

namespace hero::estimation {
namespace {

using MapReader = YamlMapReader<ConfigError>;

constexpr double kBig = 1e12;

FieldMask parseFields(const YAML::Node& n, const MapReader& r) {
  if (!n.IsSequence()) r.fail(n, "provides: expected a list such as [position, attitude]");
  FieldMask mask = 0;
  for (const auto& item : n) {
    const std::string f = item.IsScalar() ? item.Scalar() : std::string();
    if (f == "position")
      mask |= kPosition;
    else if (f == "attitude")
      mask |= kAttitude;
    else if (f == "velocity")
      mask |= kBodyVelocity;
    else if (f == "angular_rate")
      mask |= kAngularRate;
    else if (f == "height")
      mask |= kHeight;
    else if (f == "vertical_velocity")
      mask |= kVerticalVelocity;
    else {
      r.fail(item, "provides: unknown field '" + f +
                       "' (expected position, attitude, velocity, angular_rate, height, "
                       "vertical_velocity)");
    }
  }
  if (mask == 0) r.fail(n, "provides: a stream must provide at least one field");
  return mask;
}

// A list of exactly `n` finite numbers.
std::vector<double> numbers(const YAML::Node& n, std::size_t count, const MapReader& r,
                            const std::string& key) {
  if (!n.IsSequence() || n.size() != count) {
    r.failKey(n, key, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (const auto& item : n) v.push_back(r.toNumber(item, key, -1e6, 1e6));
  return v;
}

// T_BS from a row-major 4x4: the rotation must be orthonormal with determinant +1 (within 1e-3,
// as files print a few digits; it is then re-orthonormalised) and the last row 0 0 0 1.
SensorToBody fromMatrix(const std::vector<double>& m, const std::string& where,
                        const std::function<void(const std::string&)>& fail) {
  Eigen::Matrix4d t;
  for (int i = 0; i < 16; ++i) t(i / 4, i % 4) = m[static_cast<std::size_t>(i)];
  if (!t.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9)) {
    fail(where + ": the last row of T_BS must be 0 0 0 1");
  }
  const Eigen::Matrix3d r = t.topLeftCorner<3, 3>();
  const double orthonormality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality > 1e-3 || r.determinant() < 0.0) {
    std::ostringstream what;
    what << where << ": the rotation part of T_BS is not a rotation (R^T R differs from I by "
         << orthonormality << ", det " << r.determinant() << ")";
    fail(what.str());
  }
  SensorToBody e;
  e.q_body_sensor = Eigen::Quaterniond(r).normalized();
  e.p_body_sensor = t.topRightCorner<3, 1>();
  return e;
}

// T_BS of a EuRoC sensor.yaml (`T_BS: {cols: 4, rows: 4, data: [16 numbers]}`). The file starts
// with OpenCV's `%YAML:1.0` directive, which yaml-cpp does not accept: that line is skipped.
SensorToBody readEurocSensorYaml(const std::string& path, const std::string& cited_from) {
  std::ifstream in(path);
  if (!in) throw ConfigError(cited_from + ": " + path + ": cannot open the EuRoC sensor.yaml");
  std::stringstream text;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if (first && line.rfind("%YAML", 0) == 0) line = "# " + line;
    first = false;
    text << line << '\n';
  }
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  const YAML::Node t = root.IsMap() ? root["T_BS"] : YAML::Node();
  const auto fail = [&](const std::string& what) { throw ConfigError(path + ": " + what); };
  if (!t || !t.IsMap() || !t["data"] || !t["data"].IsSequence() || t["data"].size() != 16) {
    fail("expected T_BS: {cols: 4, rows: 4, data: [16 numbers]} (EuRoC sensor.yaml)");
  }
  if ((t["rows"] && t["rows"].as<std::string>() != "4") ||
      (t["cols"] && t["cols"].as<std::string>() != "4")) {
    fail("T_BS: expected rows: 4 and cols: 4");
  }
  std::vector<double> m;
  for (const auto& v : t["data"]) {
    double x = 0.0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail("T_BS.data: expected numbers, got '" + (v.IsScalar() ? v.Scalar() : "a list or map") +
           "'");
    }
    if (!std::isfinite(x)) fail("T_BS.data: non-finite value");
    m.push_back(x);
  }
  return fromMatrix(m, "T_BS", fail);
}

SensorToBody readSensorPose(MapReader& r, const std::string& data_dir) {
  SensorToBody e;
  const YAML::Node matrix = r.get("T_BS");
  const YAML::Node translation = r.get("translation");
  const YAML::Node quaternion = r.get("quaternion_xyzw");
  const YAML::Node euroc = r.get("euroc_sensor_yaml");
  const int forms = (matrix ? 1 : 0) + ((translation || quaternion) ? 1 : 0) + (euroc ? 1 : 0);
  if (forms != 1) {
    r.fail(r.node(),
           "give exactly one of T_BS: [16 numbers], {translation, quaternion_xyzw}, or "
           "euroc_sensor_yaml: PATH");
  }
  const auto fail_at = [&](const YAML::Node& at) {
    return [&r, at](const std::string& what) { r.fail(at, what); };
  };
  if (matrix) {
    e = fromMatrix(numbers(matrix, 16, r, "T_BS"), "T_BS", fail_at(matrix));
  } else if (euroc) {
    if (!euroc.IsScalar() || euroc.Scalar().empty())
      r.failKey(euroc, "euroc_sensor_yaml", "expected a file path");
    std::filesystem::path path(euroc.Scalar());
    if (path.is_relative()) path = std::filesystem::path(data_dir) / path;
    e = readEurocSensorYaml(path.lexically_normal().string(),
                            r.file() + ":" + std::to_string(euroc.Mark().line + 1));
  } else {
    if (translation) {
      const auto t = numbers(translation, 3, r, "translation");
      e.p_body_sensor = Eigen::Vector3d(t[0], t[1], t[2]);
    }
    if (quaternion) {
      const auto q = numbers(quaternion, 4, r, "quaternion_xyzw");
      const Eigen::Quaterniond qq(q[3], q[0], q[1], q[2]);
      if (std::abs(qq.norm() - 1.0) > 1e-3) {
        r.failKey(quaternion, "quaternion_xyzw",
                  "expected a unit quaternion (norm within 1e-3 of 1)");
      }
      e.q_body_sensor = qq.normalized();
    }
  }
  return e;
}

void parseRate(MapReader& r, RateThresholds& t) {
  r.number("min_fraction", t.min_fraction, 0.0, 1.0);
  r.number("window_s", t.window_s, 1e-3, 60.0);
  r.number("gap_periods", t.gap_periods, 1.0, 1000.0);
  r.number("recover_hold_s", t.recover_hold_s, 0.0, 600.0);
}

}  // namespace

SensorToBody parseSensorToBody(const YAML::Node& node, const std::string& file,
                               const std::string& key_path, const std::string& data_dir) {
  MapReader r(node, file, key_path);
  const SensorToBody e = readSensorPose(r, data_dir);
  r.finish();
  return e;
}

const char* toString(WorldFrame w) {
  switch (w) {
    case WorldFrame::GravityAligned:
      return "gravity_aligned";
    case WorldFrame::Tilted:
      return "tilted";
    case WorldFrame::Auto:
      return "auto";
  }
  return "?";
}

StreamConfig parseStreamConfig(const YAML::Node& node, const std::string& file,
                               const std::vector<std::string>& keys_for_caller,
                               const std::string& data_dir) {
  StreamConfig c;
  c.name = MapReader(node, file, "stream").text("name", true);
  MapReader named(node, file, "stream '" + c.name + "'");
  named.get("name");
  named.integer("rank", c.rank, 0, 1000);
  named.number("nominal_rate_hz", c.nominal_rate_hz, 1e-3, 1e5);
  if (const YAML::Node p = named.get("provides")) c.provides = parseFields(p, named);
  named.section("validity", [&](MapReader& s) {
    s.number("max_abs_position_m", c.validity.max_abs_position_m, 0.0, kBig);
    s.number("max_speed_m_s", c.validity.max_speed_m_s, 0.0, kBig);
    s.number("max_angular_rate_rad_s", c.validity.max_angular_rate_rad_s, 0.0, kBig);
    s.number("quaternion_norm_tolerance", c.validity.quaternion_norm_tolerance, 0.0, 1.0);
    s.number("covariance_symmetry_tolerance", c.validity.covariance_symmetry_tolerance, 0.0, 1.0);
  });
  named.section("rate", [&](MapReader& s) { parseRate(s, c.rate); });
  named.section("jump", [&](MapReader& s) {
    s.number("max_speed_m_s", c.jump.max_speed_m_s, 0.0, kBig);
    s.number("max_accel_m_s2", c.jump.max_accel_m_s2, 0.0, kBig);
    s.number("max_angular_rate_rad_s", c.jump.max_angular_rate_rad_s, 0.0, kBig);
    s.number("position_margin_m", c.jump.position_margin_m, 0.0, kBig);
    s.number("velocity_margin_m_s", c.jump.velocity_margin_m_s, 0.0, kBig);
    s.number("velocity_sigmas", c.jump.velocity_sigmas, 0.0, 1000.0);
    s.number("attitude_margin_rad", c.jump.attitude_margin_rad, 0.0, 10.0);
  });
  named.section("divergence", [&](MapReader& s) {
    s.number("max_position_cov_trace_m2", c.divergence.max_position_cov_trace_m2, 0.0, kBig);
    s.number("max_trace_growth_m2_s", c.divergence.max_trace_growth_m2_s, 0.0, kBig);
  });
  named.section("metrics", [&](MapReader& s) {
    s.number("min_tracked_features", c.metrics.min_tracked_features, 0.0, kBig);
    s.number("min_inliers", c.metrics.min_inliers, 0.0, kBig);
    s.number("max_fitness", c.metrics.max_fitness, 0.0, kBig);
    s.number("max_degeneracy", c.metrics.max_degeneracy, 0.0, kBig);
  });
  named.section("consistency", [&](MapReader& s) {
    s.number("increment_sigma_m", c.consistency.increment_sigma_m, 1e-6, kBig);
    s.number("increment_sigma_per_m", c.consistency.increment_sigma_per_m, 0.0, 10.0);
    s.number("increment_sigma_rad", c.consistency.increment_sigma_rad, 1e-6, 10.0);
  });
  named.section("reinit", [&](MapReader& s) {
    s.count("max_attempts", c.reinit.max_attempts, 1000);
    s.number("backoff_s", c.reinit.backoff_s, 0.0, 3600.0);
    s.number("backoff_factor", c.reinit.backoff_factor, 1.0, 100.0);
    s.number("timeout_s", c.reinit.timeout_s, 1e-3, 3600.0);
    s.number("probation_s", c.reinit.probation_s, 0.0, 3600.0);
    s.boolean("expect_reset", c.reinit.expect_reset);
  });
  const std::string base =
      data_dir.empty() ? std::filesystem::absolute(file).parent_path().string() : data_dir;
  named.section("sensor_to_body", [&](MapReader& s) {
    c.sensor_to_body = readSensorPose(s, base);
    c.has_sensor_to_body = true;
  });
  if (const YAML::Node w = named.get("world")) {
    const std::string v = w.IsScalar() ? w.Scalar() : std::string();
    if (v == "gravity_aligned")
      c.world = WorldFrame::GravityAligned;
    else if (v == "tilted")
      c.world = WorldFrame::Tilted;
    else if (v == "auto")
      c.world = WorldFrame::Auto;
    else
      named.failKey(w, "world",
                    "expected gravity_aligned, tilted or auto, got '" +
                        (w.IsScalar() ? v : std::string(w.IsSequence() ? "a list" : "a map")) +
                        "'");
  }
  named.finish(keys_for_caller);
  return c;
}

ResiliencyConfig parseResiliencyConfig(const YAML::Node& root, const std::string& file,
                                       const std::vector<std::string>& stream_keys_for_caller,
                                       const std::vector<std::string>& root_keys_for_caller,
                                       const std::string& data_dir) {
  ResiliencyConfig c;
  MapReader r(root, file, "");
  r.section("resiliency", [&](MapReader& s) {
    const std::string policy = s.text("selection", false);
    if (policy == "ranked" || policy.empty()) {
      c.selection = SelectionPolicy::Ranked;
    } else if (policy == "quality_weighted") {
      c.selection = SelectionPolicy::QualityWeighted;
    } else {
      s.fail(s.get("selection"),
             "selection: expected 'ranked' or 'quality_weighted', got '" + policy + "'");
    }
    s.number("quality_switch_margin", c.quality_switch_margin, 0.0, 1e6);
    s.number("return_hold_s", c.return_hold_s, 0.0, 3600.0);
    s.number("startup_s", c.startup_s, 0.0, 3600.0);
    s.boolean("gravity_aligned_frames", c.gravity_aligned_frames);
    s.boolean("consensus_correction", c.consensus_correction);
    s.boolean("imu_rate_output", c.imu_rate_output);
    s.count("consensus_min_jurors", c.consensus_min_jurors, 1000);
    s.number("correction_rate_m_s", c.correction_rate_m_s, 0.0, 100.0);
    s.number("dead_reckoning_decay_s", c.dead_reckoning_decay_s, 0.01, 3600.0);
    s.number("max_velocity_sigma_m_s", c.max_velocity_sigma_m_s, 0.0, 100.0);
    s.number("correction_rate_rad_s", c.correction_rate_rad_s, 0.0, 10.0);
    s.section("consistency", [&](MapReader& k) {
      k.number("window_s", c.consistency.window_s, 1e-2, 60.0);
      k.number("period_s", c.consistency.period_s, 1e-3, 60.0);
      k.number("gate_probability", c.consistency.gate_probability, 0.5, 0.999999);
    });
    s.section("frames", [&](MapReader& k) {
      k.number("level_window_s", c.frames.level_window_s, 0.1, 60.0);
      k.number("level_agreement_rad", c.frames.level_agreement_rad, 1e-4, 1.0);
      k.number("gravity_tolerance_m_s2", c.frames.gravity_tolerance_m_s2, 0.01, 9.0);
      k.number("max_tilt_rad", c.frames.max_tilt_rad, 0.0, 3.2);
      k.number("min_mismatch_rad", c.frames.min_mismatch_rad, 0.01, 3.2);
      k.number("min_rate_spread_rad_s", c.frames.min_rate_spread_rad_s, 1e-3, 10.0);
    });
    s.section("imu", [&](MapReader& k) {
      c.imu.enabled = true;
      k.boolean("enabled", c.imu.enabled);
      k.number("nominal_rate_hz", c.imu.nominal_rate_hz, 1.0, 1e5);
      k.number("gyro_saturation_rad_s", c.imu.gyro_saturation_rad_s, 0.0, kBig);
      k.number("accel_saturation_m_s2", c.imu.accel_saturation_m_s2, 0.0, kBig);
      k.number("bias_rollback_s", c.imu.bias_rollback_s, 0.0, 6.0);
      k.section("rate", [&](MapReader& q) { parseRate(q, c.imu.rate); });
      if (const YAML::Node n = k.get("sources")) {
        if (!n.IsSequence() || n.size() == 0 || n.size() > kMaxImuSources) {
          k.failKey(n, "sources",
                    "expected a list of 1 to " + std::to_string(kMaxImuSources) + " IMU names");
        }
        for (const auto& e : n) {
          if (!e.IsScalar() || e.Scalar().empty())
            k.failKey(e, "sources", "expected an IMU name (text)");
          for (const auto& other : c.imu.sources) {
            if (other == e.Scalar())
              k.failKey(e, "sources", "duplicate IMU name '" + e.Scalar() + "'");
          }
          c.imu.sources.push_back(e.Scalar());
        }
      }
      k.number("vote_gyro_rad_s", c.imu.vote_gyro_rad_s, 1e-4, 10.0);
      k.number("vote_accel_m_s2", c.imu.vote_accel_m_s2, 1e-3, 100.0);
      k.number("vote_hold_s", c.imu.vote_hold_s, 1e-3, 60.0);
      k.number("offset_time_constant_s", c.imu.offset_time_constant_s, 1e-2, 600.0);
    });
  });
  const YAML::Node streams = r.get("streams");
  if (!streams) r.fail(root, "missing required key 'streams' (a list of odometry streams)");
  if (!streams.IsSequence() || streams.size() == 0)
    r.fail(streams, "streams: expected a non-empty list");
  for (const auto& s : streams) {
    StreamConfig sc = parseStreamConfig(s, file, stream_keys_for_caller, data_dir);
    for (const auto& other : c.streams) {
      if (other.name == sc.name) r.fail(s, "streams: duplicate stream name '" + sc.name + "'");
    }
    c.streams.push_back(std::move(sc));
  }
  r.finish(root_keys_for_caller);
  return c;
}

ResiliencyConfig loadResiliencyConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  return parseResiliencyConfig(root, path);
}

namespace {

void mergeDefaults(YAML::Node target, const YAML::Node& defaults) {
  for (const auto& kv : defaults) {
    const std::string key = kv.first.Scalar();
    YAML::Node mine = target[key];
    if (!mine) {
      target[key] = kv.second;
    } else if (mine.IsMap() && kv.second.IsMap()) {
      mergeDefaults(mine, kv.second);
    }
  }
}

}  // namespace

void applyStreamDefaults(YAML::Node root, const std::string& file,
                         const std::vector<std::string>& per_stream_keys) {
  const YAML::Node defaults = root["stream_defaults"];
  if (!defaults) return;
  const auto fail = [&](const YAML::Node& at, const std::string& what) {
    throw ConfigError(file + ":" + std::to_string(at.Mark().line + 1) + ": " + what);
  };
  if (!defaults.IsMap()) fail(defaults, "stream_defaults: expected a map");
  for (const std::string& own : per_stream_keys) {
    if (defaults[own]) fail(defaults[own], "stream_defaults: '" + own + "' belongs to each stream");
  }
  if (!root["streams"] || !root["streams"].IsSequence()) return;
  for (YAML::Node s : root["streams"]) {
    if (s.IsMap()) mergeDefaults(s, defaults);
  }
}

}  // namespace hero::estimation
