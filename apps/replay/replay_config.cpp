#include "apps/replay/replay_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace hero::replay {

using estimation::ConfigError;

const char* toString(FaultType t) {
  switch (t) {
    case FaultType::Gap:
      return "gap";
    case FaultType::Jump:
      return "jump";
    case FaultType::Drift:
      return "drift";
    case FaultType::Divergence:
      return "divergence";
    case FaultType::Freeze:
      return "freeze";
    case FaultType::Nan:
      return "nan";
  }
  return "?";
}

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& what) {
  throw ConfigError(file + ":" + std::to_string(at.Mark().line + 1) + ": " + what);
}

double number(const std::string& file, const YAML::Node& n, const std::string& key, double min,
              double max) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v) || v < min || v > max)
      fail(file, n, key + ": value " + n.Scalar() + " out of range");
    return v;
  } catch (const YAML::Exception&) {
    fail(file, n,
         key + ": expected a number, got '" +
             (n.IsScalar() ? n.Scalar() : std::string("a map or list")) + "'");
  }
}

FaultSpec parseFault(const std::string& file, const YAML::Node& n, const std::string& stream) {
  const std::string where = "stream '" + stream + "' fault";
  if (!n.IsMap())
    fail(file, n, where + ": expected a map like {type: gap, start_s: 10, duration_s: 2}");
  FaultSpec f;
  const std::string type = n["type"] ? n["type"].Scalar() : "";
  if (type == "gap")
    f.type = FaultType::Gap;
  else if (type == "jump")
    f.type = FaultType::Jump;
  else if (type == "drift")
    f.type = FaultType::Drift;
  else if (type == "divergence")
    f.type = FaultType::Divergence;
  else if (type == "freeze")
    f.type = FaultType::Freeze;
  else if (type == "nan")
    f.type = FaultType::Nan;
  else
    fail(file, n,
         where + ": type must be one of gap, jump, drift, divergence, freeze, nan (got '" + type +
             "')");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "type") continue;
    if (key == "start_s")
      f.start_s = number(file, kv.second, where + ".start_s", 0.0, 1e7);
    else if (key == "duration_s")
      f.duration_s = number(file, kv.second, where + ".duration_s", 0.0, 1e7);
    else if (key == "magnitude")
      f.magnitude = number(file, kv.second, where + ".magnitude", -1e6, 1e6);
    else if (key == "axis") {
      const std::string a = kv.second.Scalar();
      if (a == "x")
        f.axis = 0;
      else if (a == "y")
        f.axis = 1;
      else if (a == "z")
        f.axis = 2;
      else
        fail(file, kv.second, where + ".axis: expected x, y or z");
    } else {
      fail(file, kv.first, where + ": unknown key '" + key + "'");
    }
  }
  const bool needs_duration = f.type != FaultType::Jump;
  if (needs_duration && f.duration_s <= 0.0)
    fail(file, n, where + " (" + type + "): duration_s must be > 0");
  const bool needs_magnitude =
      f.type == FaultType::Jump || f.type == FaultType::Drift || f.type == FaultType::Divergence;
  if (needs_magnitude && f.magnitude == 0.0)
    fail(file, n, where + " (" + type + "): magnitude must be non-zero");
  return f;
}

// What a node holds, for "got ..." in a message: its text, or what kind of thing it is.
std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

std::string resolve(const std::string& base, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(base) / p).lexically_normal().string();
}

}  // namespace

ReplayConfig loadReplayConfig(const std::string& path, const std::optional<std::string>& data_dir) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open replay configuration");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(path + ":1: expected a map with 'streams:'");

  ReplayConfig c;
  c.source = path;
  const fs::path config_dir = fs::absolute(path).parent_path();
  std::string base = config_dir.string();
  if (root["data_dir"]) base = resolve(config_dir.string(), root["data_dir"].Scalar());
  if (data_dir) base = fs::absolute(*data_dir).string();

  estimation::applyStreamDefaults(root, path, {"name", "file", "faults", "derive"});
  c.resiliency = estimation::parseResiliencyConfig(
      root, path, {"file", "faults", "format", "time_unit", "derive"},
      {"data_dir", "ground_truth", "imu", "replay", "stream_defaults"}, base);

  for (const auto& s : root["streams"]) {
    ReplayStreamSpec spec;
    const std::string name = s["name"].Scalar();
    if (!s["file"])
      fail(path, s,
           "stream '" + name + "': missing required key 'file' (a TUM or EuRoC CSV trajectory)");
    if (!s["file"].IsScalar() || s["file"].Scalar().empty())
      fail(path, s["file"], "stream '" + name + "'.file: expected a file path");
    spec.file = resolve(base, s["file"].Scalar());
    if (const YAML::Node f = s["format"]) {
      const std::string v = f.IsScalar() ? f.Scalar() : std::string();
      spec.read.format = estimation::trajectoryFormatFromName(v);
      if (!spec.read.format && v != "auto")
        fail(path, f,
             "stream '" + name + "'.format: expected auto, tum or euroc_csv, got " + shown(f));
    }
    if (const YAML::Node u = s["time_unit"]) {
      const std::string v = u.IsScalar() ? u.Scalar() : std::string();
      spec.read.time_unit = estimation::timeUnitFromName(v);
      if (!spec.read.time_unit && v != "auto")
        fail(path, u, "stream '" + name + "'.time_unit: expected auto, s or ns, got " + shown(u));
    }
    if (const YAML::Node d = s["derive"])
      spec.derive = parseDerivedRecording(d, path, "stream '" + name + "'.derive", base);
    if (const YAML::Node faults = s["faults"]) {
      if (!faults.IsSequence()) fail(path, faults, "stream '" + name + "'.faults: expected a list");
      for (const auto& f : faults) spec.faults.push_back(parseFault(path, f, name));
    }
    c.streams.push_back(std::move(spec));
  }
  if (root["ground_truth"]) c.ground_truth = resolve(base, root["ground_truth"].Scalar());
  if (root["imu"]) c.imu = resolve(base, root["imu"].Scalar());
  if (const YAML::Node r = root["replay"]) {
    if (!r.IsMap()) fail(path, r, "replay: expected a map");
    for (const auto& kv : r) {
      const std::string key = kv.first.Scalar();
      if (key == "reinit_delay_s")
        c.reinit_delay_s = number(path, kv.second, "replay.reinit_delay_s", 0.0, 600.0);
      else if (key == "pose_sigma_m")
        c.pose_sigma_m = number(path, kv.second, "replay.pose_sigma_m", 1e-6, 100.0);
      else if (key == "pose_sigma_rad")
        c.pose_sigma_rad = number(path, kv.second, "replay.pose_sigma_rad", 1e-6, 10.0);
      else
        fail(path, kv.first, "replay: unknown key '" + key + "'");
    }
  }
  return c;
}

}  // namespace hero::replay
