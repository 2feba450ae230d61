#include "apps/campaign/campaign_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "apps/campaign/text_file.hpp"
#include "apps/explore/explore_mission.hpp"
#include "sim/odometry/emulated_stream.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Numbers as the generated missions show them: the drawn values are already rounded.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

YAML::Node scalar(double v) {
  return YAML::Node(num(v));
}

YAML::Node vec3(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int k = 0; k < 3; ++k) n.push_back(scalar(v[k]));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

const MissionInfo& missionOf(const CampaignPlan& plan, const PlannedRun& run) {
  return plan.missions.at(run.mission);
}

const StreamInfo* findStream(const MissionInfo& m, const std::string& name) {
  for (const StreamInfo& s : m.streams) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

// The environment entry of one applied fault, and the list it goes in.
std::pair<std::string, YAML::Node> environmentEntry(const DrawnFault& f, const MissionInfo& m) {
  YAML::Node e(YAML::NodeType::Map);
  auto region = [&] {
    if (f.mine_wide) return;
    YAML::Node sphere(YAML::NodeType::Map);
    sphere["center"] = vec3(f.center_m);
    sphere["radius_m"] = scalar(f.radius_m);
    sphere["edge_m"] = scalar(f.edge_m);
    e["sphere"] = sphere;
  };
  std::string list;
  switch (f.kind) {
    case FaultKind::DustCloud:
      list = "dust_clouds";
      e["name"] = f.name;
      region();
      e["start_s"] = scalar(f.start_s);
      e["rise_s"] = scalar(f.rise_s);
      e["hold_s"] = scalar(f.duration_s);
      e["settle_s"] = scalar(f.settle_s);
      e["peak_density"] = scalar(f.peak_density);
      break;
    case FaultKind::Darkness:
    case FaultKind::Featureless:
      list = f.kind == FaultKind::Darkness ? "darkness" : "featureless";
      e["name"] = f.name;
      region();
      e["start_s"] = scalar(f.start_s);
      e["duration_s"] = scalar(f.duration_s);
      e[f.kind == FaultKind::Darkness ? "light_scale" : "texture_scale"] = scalar(f.scale);
      break;
    case FaultKind::SensorDropout:
    case FaultKind::StreamCrash:
    case FaultKind::ImuOutage:
      list = "sensor_faults";
      e["sensor"] =
          f.kind == FaultKind::StreamCrash ? crashSensor(findStream(m, f.stream)->kind) : f.sensor;
      e["start_s"] = scalar(f.start_s);
      e["duration_s"] = scalar(f.duration_s);
      e["rate_factor"] = scalar(f.kind == FaultKind::SensorDropout ? f.scale : 0.0);
      if (!f.imus.empty()) {
        YAML::Node imus(YAML::NodeType::Sequence);
        for (const std::string& name : f.imus) imus.push_back(name);
        imus.SetStyle(YAML::EmitterStyle::Flow);
        e["imu"] = imus;
      }
      break;
  }
  e.SetStyle(YAML::EmitterStyle::Flow);
  return {list, e};
}

std::optional<FaultKind> parseFaultKind(const std::string& name) {
  for (FaultKind k : {FaultKind::DustCloud, FaultKind::Darkness, FaultKind::Featureless,
                      FaultKind::SensorDropout, FaultKind::StreamCrash, FaultKind::ImuOutage}) {
    if (name == faultKindName(k)) return k;
  }
  return std::nullopt;
}

json faultJson(const DrawnFault& f, bool applied) {
  json j = {
      {"name", f.name},       {"kind", faultKindName(f.kind)}, {"distribution", f.distribution},
      {"applied", applied},   {"start_s", f.start_s},          {"duration_s", f.duration_s},
      {"end_s", faultEndS(f)}};
  if (isRegional(f.kind)) {
    j["mine_wide"] = f.mine_wide;
    if (!f.mine_wide) {
      j["center_m"] = {f.center_m.x(), f.center_m.y(), f.center_m.z()};
      j["radius_m"] = f.radius_m;
      j["edge_m"] = f.edge_m;
    }
  }
  switch (f.kind) {
    case FaultKind::DustCloud:
      j["rise_s"] = f.rise_s;
      j["settle_s"] = f.settle_s;
      j["peak_density"] = f.peak_density;
      break;
    case FaultKind::Darkness:
      j["light_scale"] = f.scale;
      break;
    case FaultKind::Featureless:
      j["texture_scale"] = f.scale;
      break;
    case FaultKind::SensorDropout:
      j["sensor"] = f.sensor;
      j["rate_factor"] = f.scale;
      break;
    case FaultKind::StreamCrash:
      j["stream"] = f.stream;
      break;
    case FaultKind::ImuOutage:
      j["sensor"] = f.sensor;
      if (!f.imus.empty()) j["imus"] = f.imus;
      break;
  }
  return j;
}

DrawnFault faultFromJson(const json& j) {
  DrawnFault f;
  const auto kind = parseFaultKind(j.at("kind").get<std::string>());
  if (!kind) throw CampaignError("unknown fault kind " + j.at("kind").dump());
  f.kind = *kind;
  f.name = j.at("name").get<std::string>();
  f.distribution = j.value("distribution", std::size_t{0});
  f.start_s = j.at("start_s").get<double>();
  f.duration_s = j.at("duration_s").get<double>();
  f.mine_wide = j.value("mine_wide", true);
  if (!f.mine_wide) {
    const json& c = j.at("center_m");
    f.center_m = {c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()};
    f.radius_m = j.at("radius_m").get<double>();
    f.edge_m = j.value("edge_m", 0.0);
  }
  f.rise_s = j.value("rise_s", 0.0);
  f.settle_s = j.value("settle_s", 0.0);
  f.peak_density = j.value("peak_density", 0.0);
  f.scale = j.value("light_scale", j.value("texture_scale", j.value("rate_factor", 0.0)));
  f.sensor = j.value("sensor", std::string());
  f.stream = j.value("stream", std::string());
  f.imus = j.value("imus", std::vector<std::string>());
  return f;
}

// The thresholds of sim::EmulatedFailure the report uses.
json failureJson(const sim::EmulatedFailure& f) {
  return {{"dust_clear", f.dust_clear},
          {"dust_opaque", f.dust_opaque},
          {"light_min", f.light_min},
          {"light_full", f.light_full},
          {"texture_min", f.texture_min},
          {"texture_full", f.texture_full},
          {"degraded_quality", f.degraded_quality},
          {"lost_quality", f.lost_quality},
          {"max_sensor_gap_s", f.max_sensor_gap_s}};
}

sim::EmulatedFailure failureFromJson(const json& j) {
  sim::EmulatedFailure f;
  f.dust_clear = j.at("dust_clear").get<double>();
  f.dust_opaque = j.at("dust_opaque").get<double>();
  f.light_min = j.at("light_min").get<double>();
  f.light_full = j.at("light_full").get<double>();
  f.texture_min = j.at("texture_min").get<double>();
  f.texture_full = j.at("texture_full").get<double>();
  f.degraded_quality = j.at("degraded_quality").get<double>();
  f.lost_quality = j.at("lost_quality").get<double>();
  f.max_sensor_gap_s = j.at("max_sensor_gap_s").get<double>();
  return f;
}

bool plainShellWord(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
           std::string("_./=:+-,@%").find(c) != std::string::npos;
  });
}

}  // namespace

std::string crashSensor(const std::string& kind) {
  if (kind == "vio") return "stereo_camera";
  if (kind == "lio") return "lidar";
  return "range_finder";
}

MissionInfo describeMission(const std::string& mission_file) {
  const explore::ExploreMission m = explore::loadExploreMission(mission_file);
  MissionInfo info;
  info.file = fs::absolute(mission_file).lexically_normal().string();
  info.name = m.sim.name;
  info.world = m.sim.world_path;
  info.tree = m.tree_path;
  const sim::MineWorld world = sim::MineWorld::load(m.sim.world_path);
  info.start_world = {
      m.sim.start_x_m, m.sim.start_y_m,
      world.floorHeightAt(m.sim.start_x_m, m.sim.start_y_m) + m.sim.vehicle.ground_clearance_m};
  info.start_yaw_rad = m.sim.start_yaw_rad;
  for (const sim::EmulatedStreamSpec& s : m.sim.emulated_streams) {
    info.streams.push_back({s.name, sim::emulatedKindName(s.kind), s.failure, s.imu});
  }
  info.hero_imus = m.sim.resiliency.imu.sources;
  if (info.hero_imus.empty()) info.hero_imus.push_back(m.sim.imus.front().name);
  for (const sim::SegmentSpec& s : world.description().segments) {
    info.drifts.push_back({s.name, s.points_m});
  }
  return info;
}

CampaignPlan expandCampaign(const CampaignSpec& spec, const std::vector<MissionInfo>& missions,
                            const std::string& out_dir, const std::string& hero) {
  CampaignPlan plan;
  plan.spec = spec;
  plan.missions = missions;
  plan.out_dir = fs::absolute(out_dir).lexically_normal().string();
  plan.hero = hero;
  std::set<std::string> names;
  for (std::size_t mi = 0; mi < missions.size(); ++mi) {
    const MissionInfo& m = missions[mi];
    const std::string at = spec.source + ": missions[" + std::to_string(mi) + "]";
    if (!names.insert(m.name).second) {
      throw CampaignError(at + ": a second mission named '" + m.name + "'");
    }
    if (!std::all_of(m.name.begin(), m.name.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
        })) {
      throw CampaignError(at + ": the mission's name '" + m.name +
                          "' names run folders: use letters, digits, '_' and '-' only");
    }
    for (const Stack& st : spec.stacks) {
      for (const std::string& s : st.streams) {
        if (findStream(m, s) == nullptr) {
          throw CampaignError(spec.source + ":" + std::to_string(st.line) + ": stacks: stack '" +
                              st.name + "' keeps stream '" + s + "', which " + m.file +
                              " does not have");
        }
      }
    }
    for (const FaultDistribution& d : spec.faults) {
      for (const std::string& s : d.streams) {
        if (findStream(m, s) == nullptr) {
          throw CampaignError(spec.source + ":" + std::to_string(d.line) +
                              ": faults: stream_crash names stream '" + s + "', which " + m.file +
                              " does not have");
        }
      }
    }
    for (std::uint32_t k = 0; k < spec.seed_count; ++k) {
      const std::uint64_t seed = spec.first_seed + k;
      const std::vector<DrawnFault> faults = drawFaults(spec, m.drifts, seed);
      for (std::size_t si = 0; si < spec.stacks.size(); ++si) {
        const Stack& st = spec.stacks[si];
        PlannedRun r;
        r.id = m.name + "_s" + std::to_string(seed) + "_" + st.name;
        r.mission = mi;
        r.stack = si;
        r.seed = seed;
        r.faults = faults;
        for (const DrawnFault& f : faults) {
          r.applied.push_back(f.kind != FaultKind::StreamCrash ||
                              std::find(st.streams.begin(), st.streams.end(), f.stream) !=
                                  st.streams.end());
        }
        r.run_dir = (fs::path(plan.out_dir) / "runs" / r.id).string();
        r.mission_file = (fs::path(r.run_dir) / "mission.yaml").string();
        plan.runs.push_back(std::move(r));
      }
    }
  }
  return plan;
}

std::string runMissionYaml(const std::string& base_text, const CampaignPlan& plan,
                           const PlannedRun& run) {
  const MissionInfo& m = missionOf(plan, run);
  const Stack& stack = plan.spec.stacks.at(run.stack);
  YAML::Node root = YAML::Load(base_text);
  root["name"] = run.id;
  root["world"] = m.world;
  root["tree"] = m.tree;
  root["seed"] = std::to_string(run.seed);
  auto keep = [&](const YAML::Node& n) {
    return n.IsMap() && n["name"] &&
           std::find(stack.streams.begin(), stack.streams.end(), n["name"].Scalar()) !=
               stack.streams.end();
  };
  for (const char* list : {"streams", "emulated_streams"}) {
    YAML::Node kept(YAML::NodeType::Sequence);
    for (const YAML::Node& n : root[list]) {
      if (keep(n)) kept.push_back(n);
    }
    root[list] = kept;
  }
  YAML::Node env = root["environment"];
  if (!env || !env.IsMap()) env = YAML::Node(YAML::NodeType::Map);
  for (std::size_t i = 0; i < run.faults.size(); ++i) {
    if (!run.applied[i]) continue;
    auto [list, entry] = environmentEntry(run.faults[i], m);
    YAML::Node l = env[list];
    if (!l || !l.IsSequence()) {
      l = YAML::Node(YAML::NodeType::Sequence);
      env[list] = l;
    }
    l.push_back(entry);
  }
  if (env.size() > 0) root["environment"] = env;
  YAML::Emitter out;
  out << root;
  return "# Generated by hero campaign from " + m.file + " for campaign '" + plan.spec.name +
         "' (stack " + stack.name + ", seed " + std::to_string(run.seed) +
         "); docs/hero_campaign.md.\n" + out.c_str() + "\n";
}

std::vector<std::string> runArgv(const CampaignPlan& plan, const PlannedRun& run) {
  return {plan.hero,   "explore", run.mission_file, "--out",
          run.run_dir, "--quiet", "--seed",         std::to_string(run.seed)};
}

std::string commandLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    if (!line.empty()) line += ' ';
    if (plainShellWord(a)) {
      line += a;
      continue;
    }
    line += '\'';
    for (char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

std::string planJson(const CampaignPlan& plan) {
  json missions = json::array();
  for (const MissionInfo& m : plan.missions) {
    json streams = json::array();
    for (const StreamInfo& s : m.streams) {
      streams.push_back({{"name", s.name},
                         {"kind", s.kind},
                         {"imu", s.imu},
                         {"failure", failureJson(s.failure)}});
    }
    missions.push_back({{"name", m.name},
                        {"file", m.file},
                        {"world", m.world},
                        {"tree", m.tree},
                        {"start_world", {m.start_world.x(), m.start_world.y(), m.start_world.z()}},
                        {"start_yaw_rad", m.start_yaw_rad},
                        {"streams", streams},
                        {"hero_imus", m.hero_imus}});
  }
  json stacks = json::array();
  for (const Stack& s : plan.spec.stacks)
    stacks.push_back({{"name", s.name}, {"streams", s.streams}});
  json runs = json::array();
  for (const PlannedRun& r : plan.runs) {
    json faults = json::array();
    for (std::size_t i = 0; i < r.faults.size(); ++i)
      faults.push_back(faultJson(r.faults[i], r.applied[i]));
    runs.push_back({{"id", r.id},
                    {"mission", plan.missions.at(r.mission).name},
                    {"stack", plan.spec.stacks.at(r.stack).name},
                    {"seed", r.seed},
                    {"faults", faults},
                    {"mission_file", r.mission_file},
                    {"run_dir", r.run_dir},
                    {"command", commandLine(runArgv(plan, r))}});
  }
  const json j = {{"campaign", plan.spec.name},
                  {"source", plan.spec.source},
                  {"campaign_seed", plan.spec.seed},
                  {"seeds", {{"first", plan.spec.first_seed}, {"count", plan.spec.seed_count}}},
                  {"out_dir", plan.out_dir},
                  {"hero", plan.hero},
                  {"missions", missions},
                  {"stacks", stacks},
                  {"runs", runs}};
  return j.dump(2) + "\n";
}

CampaignPlan parsePlanJson(const std::string& text, const std::string& file) {
  CampaignPlan p;
  try {
    const json j = json::parse(text);
    p.spec.name = j.at("campaign").get<std::string>();
    p.spec.source = j.at("source").get<std::string>();
    p.spec.seed = j.at("campaign_seed").get<std::uint64_t>();
    p.spec.first_seed = j.at("seeds").at("first").get<std::uint64_t>();
    p.spec.seed_count = j.at("seeds").at("count").get<std::uint32_t>();
    p.out_dir = j.at("out_dir").get<std::string>();
    p.hero = j.at("hero").get<std::string>();
    for (const json& m : j.at("missions")) {
      MissionInfo info;
      info.name = m.at("name").get<std::string>();
      info.file = m.at("file").get<std::string>();
      info.world = m.at("world").get<std::string>();
      info.tree = m.at("tree").get<std::string>();
      const json& s = m.at("start_world");
      info.start_world = {s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>()};
      info.start_yaw_rad = m.at("start_yaw_rad").get<double>();
      for (const json& st : m.at("streams")) {
        info.streams.push_back({st.at("name").get<std::string>(), st.at("kind").get<std::string>(),
                                failureFromJson(st.at("failure")), st.value("imu", std::string())});
      }
      info.hero_imus = m.value("hero_imus", std::vector<std::string>());
      p.missions.push_back(std::move(info));
    }
    for (const json& s : j.at("stacks")) {
      p.spec.stacks.push_back(
          {s.at("name").get<std::string>(), s.at("streams").get<std::vector<std::string>>(), 0});
    }
    auto index = [](const auto& items, const std::string& name, const char* what) {
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].name == name) return i;
      }
      throw CampaignError(std::string("a run names an unknown ") + what + " '" + name + "'");
    };
    for (const json& r : j.at("runs")) {
      PlannedRun run;
      run.id = r.at("id").get<std::string>();
      run.mission = index(p.missions, r.at("mission").get<std::string>(), "mission");
      run.stack = index(p.spec.stacks, r.at("stack").get<std::string>(), "stack");
      run.seed = r.at("seed").get<std::uint64_t>();
      for (const json& f : r.at("faults")) {
        run.faults.push_back(faultFromJson(f));
        run.applied.push_back(f.at("applied").get<bool>());
      }
      run.run_dir = r.at("run_dir").get<std::string>();
      run.mission_file = r.at("mission_file").get<std::string>();
      p.runs.push_back(std::move(run));
    }
  } catch (const json::exception& e) {
    throw CampaignError(file + ": not a campaign plan: " + e.what());
  } catch (const CampaignError& e) {
    throw CampaignError(file + ": " + e.what());
  }
  return p;
}

void writePlan(const CampaignPlan& plan) {
  const fs::path out(plan.out_dir);
  fs::create_directories(out / "runs");
  std::vector<std::string> base_texts;
  for (const MissionInfo& m : plan.missions) base_texts.push_back(readTextFile(m.file));
  std::string commands;
  for (const PlannedRun& r : plan.runs) {
    const std::string text = runMissionYaml(base_texts.at(r.mission), plan, r);
    try {
      explore::parseExploreMission(text, r.mission_file);
    } catch (const std::exception& e) {
      throw CampaignError("the generated mission of run " + r.id + " does not parse: " + e.what());
    }
    const fs::path dir(r.run_dir);
    std::error_code ec;
    const bool same =
        fs::is_regular_file(r.mission_file, ec) && readTextFile(r.mission_file) == text;
    if (!same) {
      fs::remove_all(dir);
      fs::create_directories(dir);
      writeTextFile(r.mission_file, text);
    }
    commands += commandLine(runArgv(plan, r)) + "\n";
  }
  writeTextFile(out / "plan.json", planJson(plan));
  writeTextFile(out / "commands.txt", commands);
}

}  // namespace hero::campaign
