#include "apps/campaign/campaign_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <set>

#include "apps/campaign/text_file.hpp"
#include "estimation/yaml_map_reader.hpp"
#include "sim/environment/conditions.hpp"

namespace hero::campaign {
namespace {

using Reader = YamlMapReader<CampaignError>;

constexpr double kMaxTimeS = 1e6;

struct KindInfo {
  FaultKind kind;
  const char* name;
};
constexpr KindInfo kKinds[] = {
    {FaultKind::DustCloud, "dust_cloud"},     {FaultKind::Darkness, "darkness"},
    {FaultKind::Featureless, "featureless"},  {FaultKind::SensorDropout, "sensor_dropout"},
    {FaultKind::StreamCrash, "stream_crash"}, {FaultKind::ImuOutage, "imu_outage"},
};

// A number, or [lo, hi] with lo <= hi, every value in [min, max]. Absent: `out` is kept.
void range(Reader& r, const std::string& key, Range& out, double min, double max) {
  const YAML::Node n = r.get(key);
  if (!n) return;
  if (n.IsSequence()) {
    if (n.size() != 2) r.failKey(n, key, "expected a number or [lo, hi]");
    out.lo = r.toNumber(n[0], key, min, max);
    out.hi = r.toNumber(n[1], key, min, max);
    if (out.hi < out.lo) r.failKey(n, key, "hi is below lo");
    return;
  }
  out.lo = out.hi = r.toNumber(n, key, min, max);
}

std::vector<std::string> names(Reader& r, const std::string& key, bool required) {
  const YAML::Node n = required ? r.require(key) : r.get(key);
  std::vector<std::string> out;
  if (!n) return out;
  if (!n.IsSequence() || n.size() == 0) r.failKey(n, key, "expected a non-empty list of names");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().empty()) r.failKey(n[i], key, "expected a name");
    if (!seen.insert(n[i].Scalar()).second) {
      r.failKey(n[i], key, "'" + n[i].Scalar() + "' given twice");
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

void readWhere(Reader& r, Where& w) {
  r.section("where", [&](Reader& s) {
    int given = 0;
    for (const char* k : {"mine_wide", "box", "drifts"}) given += s.node()[k].IsDefined() ? 1 : 0;
    if (given != 1) s.fail(s.node(), "give exactly one of 'mine_wide', 'box' or 'drifts'");
    bool mine_wide = false;
    s.boolean("mine_wide", mine_wide);
    if (s.node()["mine_wide"].IsDefined() && !mine_wide) {
      s.failKey(s.node()["mine_wide"], "mine_wide", "only 'mine_wide: true' is meaningful");
    }
    s.section("box", [&](Reader& b) {
      w.type = Where::Type::Box;
      w.box_min = b.vector3("min");
      w.box_max = b.vector3("max");
      if (!(w.box_min.array() <= w.box_max.array()).all()) {
        b.failKey(b.node()["max"], "max", "must not be below min on any axis");
      }
    });
    s.section("drifts", [&](Reader& d) {
      w.type = Where::Type::Drifts;
      w.segments = names(d, "segments", false);
      range(d, "along_m", w.along_m, 0.0, 1e6);
      d.number("height_m", w.height_m, 0.0, 100.0);
    });
    if (mine_wide) {
      w.type = Where::Type::MineWide;
    } else {
      range(s, "radius_m", w.radius_m, 0.1, 1e4);
      range(s, "edge_m", w.edge_m, 0.0, 1e4);
    }
  });
}

FaultDistribution readFault(Reader& r) {
  FaultDistribution f;
  f.line = r.node().Mark().line + 1;
  const std::string kind = r.text("kind", true);
  bool known = false;
  for (const KindInfo& k : kKinds) {
    if (kind == k.name) {
      f.kind = k.kind;
      known = true;
    }
  }
  if (!known) {
    r.failKey(r.node()["kind"], "kind",
              "unknown kind '" + kind +
                  "' (expected dust_cloud, darkness, featureless, sensor_dropout, stream_crash or "
                  "imu_outage)");
  }
  f.probability = r.toNumber(r.require("probability"), "probability", 0.0, 1.0);
  range(r, "start_s", f.start_s, 0.0, kMaxTimeS);
  range(r, "duration_s", f.duration_s, 0.0, kMaxTimeS);
  if (isRegional(f.kind)) readWhere(r, f.where);
  switch (f.kind) {
    case FaultKind::DustCloud:
      range(r, "rise_s", f.rise_s, 0.0, kMaxTimeS);
      range(r, "settle_s", f.settle_s, 0.0, kMaxTimeS);
      range(r, "peak_density", f.peak_density, 0.0, 1.0);
      break;
    case FaultKind::Darkness:
      range(r, "light_scale", f.light_scale, 0.0, 1.0);
      break;
    case FaultKind::Featureless:
      range(r, "texture_scale", f.texture_scale, 0.0, 1.0);
      break;
    case FaultKind::SensorDropout:
      f.sensors = names(r, "sensors", true);
      for (const std::string& s : f.sensors) {
        if (!sim::parseSensorName(s)) {
          r.failKey(r.get("sensors"), "sensors",
                    "unknown sensor '" + s +
                        "' (expected imu, lidar, range_finder, stereo_camera or up_camera)");
        }
      }
      range(r, "rate_factor", f.rate_factor, 0.0, 1.0);
      break;
    case FaultKind::StreamCrash:
      f.streams = names(r, "streams", true);
      break;
    case FaultKind::ImuOutage:
      if (r.get("imus")) f.imus = names(r, "imus", true);
      break;
  }
  return f;
}

}  // namespace

const char* faultKindName(FaultKind kind) {
  for (const KindInfo& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "?";
}

bool isRegional(FaultKind kind) {
  return kind == FaultKind::DustCloud || kind == FaultKind::Darkness ||
         kind == FaultKind::Featureless;
}

CampaignSpec parseCampaign(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw CampaignError(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root || root.IsNull()) throw CampaignError(file + ": empty campaign file");
  Reader r(root, file, "");
  CampaignSpec c;
  c.source = std::filesystem::absolute(file).lexically_normal().string();
  c.name = r.text("name", true);
  std::uint32_t seed = 1;
  r.require("seed");
  r.count("seed", seed, 4294967295u);
  c.seed = seed;

  const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
  const YAML::Node missions = r.require("missions");
  if (!missions.IsSequence() || missions.size() == 0) {
    r.failKey(missions, "missions", "expected a non-empty list of explore mission files");
  }
  std::set<std::string> mission_paths;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const YAML::Node m = missions[i];
    if (!m.IsScalar() || m.Scalar().empty()) r.failKey(m, "missions", "expected a file name");
    const std::filesystem::path p(m.Scalar());
    const std::string path = (p.is_absolute() ? p : dir / p).lexically_normal().string();
    if (!std::filesystem::is_regular_file(path)) {
      r.failKey(m, "missions", "no such file: " + path);
    }
    if (!mission_paths.insert(path).second) r.failKey(m, "missions", "given twice: " + path);
    c.missions.push_back(path);
  }

  r.section("seeds", [&](Reader& s) {
    s.require("count");
    s.count("count", c.seed_count, 100000u);
    if (c.seed_count == 0) s.failKey(s.get("count"), "count", "at least 1");
    std::uint32_t first = 1;
    s.count("first", first, 4294967295u);
    c.first_seed = first;
  });
  if (!r.get("seeds")) r.fail(root, "missing required key 'seeds'");

  std::set<std::string> stack_names;
  r.list("stacks", [&](Reader& s, std::size_t) {
    Stack st;
    st.line = s.node().Mark().line + 1;
    st.name = s.text("name", true);
    for (char ch : st.name) {
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) {
        s.failKey(s.get("name"), "name",
                  "use letters, digits, '_' and '-' only (it names folders)");
      }
    }
    if (!stack_names.insert(st.name).second) {
      s.failKey(s.get("name"), "name", "duplicate stack '" + st.name + "'");
    }
    st.streams = names(s, "streams", true);
    c.stacks.push_back(std::move(st));
  });
  if (c.stacks.empty()) r.fail(root, "missing required key 'stacks' (a non-empty list)");

  r.list("faults", [&](Reader& s, std::size_t) { c.faults.push_back(readFault(s)); });
  r.finish();
  return c;
}

CampaignSpec loadCampaign(const std::string& path) {
  return parseCampaign(readTextFile(path), path);
}

}  // namespace hero::campaign
