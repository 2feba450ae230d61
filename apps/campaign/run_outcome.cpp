#include "apps/campaign/run_outcome.hpp"

#include <hero_lcm/hero_state_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/campaign/text_file.hpp"
#include "estimation/lcm_edge/edge_channels.hpp"

namespace hero::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The mission's own landings at the end of the Explore subtree (trees/mine_exploration.xml);
// every other landing is a fail-safe's.
constexpr const char* kPlannedLandings[] = {"LandAtHome", "LandAwayFromHome"};
// A touchdown belongs to a landing that ended at most this long before it was listed.
constexpr double kTouchdownSlackS = 0.5;
// How far a frame break's date may move back to the start of its Good stretch.
constexpr double kBreakLeadS = 0.5;
// A stream failure this long after a fault ends still counts as its detection.
constexpr double kDetectionSlackS = 5.0;

std::vector<std::string> split(const std::string& line, std::size_t max_fields) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (out.size() + 1 < max_fields) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos) break;
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  out.push_back(line.substr(start));
  return out;
}

double toDouble(const std::string& s, const std::string& label) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) throw CampaignError(label + ": '" + s + "' is not a number");
  return v;
}

struct StateRow {
  double t_s = 0.0;
  Eigen::Vector3d p_true = Eigen::Vector3d::Zero(), p_est = Eigen::Vector3d::Zero();
  double yaw_true = 0.0, yaw_est = 0.0;
  bool good = false;  // est_valid and q_p
};

std::vector<StateRow> parseState(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw CampaignError(label + ": state.csv is empty");
  const std::vector<std::string> header = split(line, 1000);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw CampaignError(label + ": state.csv has no column '" + std::string(name) + "'");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t = column("t_s"), xt = column("x_true"), xe = column("x_est"),
                    yt = column("yaw_true"), ye = column("yaw_est"), valid = column("est_valid"),
                    qp = column("q_p");
  std::vector<StateRow> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, 1000);
    if (f.size() != header.size()) {
      throw CampaignError(label + ": state.csv line " + std::to_string(n) + " has " +
                          std::to_string(f.size()) + " fields, the header " +
                          std::to_string(header.size()));
    }
    const std::string at = label + ": state.csv line " + std::to_string(n);
    StateRow r;
    r.t_s = toDouble(f[t], at);
    for (int k = 0; k < 3; ++k) {
      r.p_true[k] = toDouble(f[xt + static_cast<std::size_t>(k)], at);
      r.p_est[k] = toDouble(f[xe + static_cast<std::size_t>(k)], at);
    }
    r.yaw_true = toDouble(f[yt], at);
    r.yaw_est = toDouble(f[ye], at);
    r.good = f[valid] == "1" && f[qp] == "1";
    rows.push_back(r);
  }
  return rows;
}

struct EventRow {
  double t_s = 0.0;
  std::string kind, subject, from, to;
};

std::vector<EventRow> parseEvents(const std::string& text, const std::string& label) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  std::vector<EventRow> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, 6);
    if (f.size() < 5) {
      throw CampaignError(label + ": events.csv line " + std::to_string(n) + " is too short");
    }
    rows.push_back(
        {toDouble(f[0], label + ": events.csv line " + std::to_string(n)), f[1], f[2], f[3], f[4]});
  }
  return rows;
}

double wrapAngle(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// A frame break dates from the first sample of the Good stretch in which the counter went up, if
// that stretch began at most kBreakLeadS before: the counter can trail the return of the position
// (the re-anchored estimate) by a few samples.
std::vector<double> breakStarts(const std::vector<StateRow>& rows,
                                const std::vector<double>& breaks) {
  std::vector<double> out;
  for (double b : breaks) {
    std::size_t i = 0;
    while (i < rows.size() && rows[i].t_s < b - 1e-4) ++i;
    if (i == rows.size()) {
      out.push_back(b);
      continue;
    }
    const std::size_t at = i;
    while (i > 0 && rows[i].good && rows[i - 1].good &&
           rows[at].t_s - rows[i - 1].t_s <= kBreakLeadS) {
      --i;
    }
    out.push_back(std::max(rows[i].t_s, out.empty() ? rows[i].t_s : out.back()));
  }
  return out;
}

// Per frame segment: the first segment is the mission frame; each later one (after a frame
// break) is aligned by its first Good sample, position and yaw.
double maxGoodErrorPerFrame(const std::vector<StateRow>& rows,
                            const std::vector<double>& frame_breaks) {
  const std::vector<double> breaks = breakStarts(rows, frame_breaks);
  double worst = 0.0;
  std::size_t segment = 0;
  bool aligned = true;  // segment 0 needs no alignment
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_est0 = Eigen::Vector3d::Zero(), p_true0 = Eigen::Vector3d::Zero();
  for (const StateRow& r : rows) {
    std::size_t s = 0;
    while (s < breaks.size() && breaks[s] <= r.t_s + 1e-4) ++s;
    if (s != segment) {
      segment = s;
      aligned = false;
    }
    if (!r.good) continue;
    if (!aligned) {
      R = Eigen::AngleAxisd(wrapAngle(r.yaw_true - r.yaw_est), Eigen::Vector3d::UnitZ())
              .toRotationMatrix();
      p_est0 = r.p_est;
      p_true0 = r.p_true;
      aligned = true;
    }
    const Eigen::Vector3d p =
        segment == 0 ? r.p_est : Eigen::Vector3d(R * (r.p_est - p_est0) + p_true0);
    worst = std::max(worst, (p - r.p_true).norm());
  }
  return worst;
}

const StreamInfo* streamInfo(const MissionInfo& m, const std::string& name) {
  for (const StreamInfo& s : m.streams) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

double ramp(double v, double zero_at, double one_at) {
  return std::clamp((v - zero_at) / (one_at - zero_at), 0.0, 1.0);
}

// Whether the fault, at its full strength, makes the stream lose tracking (docs/sim_odometry.md,
// "Models"): its quality factor below lost_quality, or one of its sensors gone for longer than
// max_sensor_gap_s. A fault that only degrades the stream (more drift) is not expected to fail it.
// A velocity-only stream (flow) gives HeRO nothing it can integrate once every IMU HeRO's vote
// reads is stopped (no attitude to rotate the velocity with), so such an outage blinds it as well.
bool expectedToFail(const DrawnFault& f, const StreamInfo& s,
                    const std::vector<std::string>& hero_imus) {
  const sim::EmulatedFailure& x = s.failure;
  const bool inertial = s.kind == "vio" || s.kind == "lio";
  const bool gone_long = f.duration_s > x.max_sensor_gap_s;
  switch (f.kind) {
    case FaultKind::DustCloud:
      return ramp(f.peak_density, x.dust_opaque, x.dust_clear) < x.lost_quality;
    case FaultKind::Darkness:
      return x.light_full > 0.0 && ramp(f.scale, x.light_min, x.light_full) < x.lost_quality;
    case FaultKind::Featureless:
      return x.texture_full > 0.0 && ramp(f.scale, x.texture_min, x.texture_full) < x.lost_quality;
    case FaultKind::SensorDropout:
      return (f.sensor == crashSensor(s.kind) || (f.sensor == "imu" && inertial)) &&
             f.scale <= 0.0 && gone_long;
    case FaultKind::StreamCrash:
      return f.stream == s.name && gone_long;
    case FaultKind::ImuOutage: {
      const auto stopped = [&f](const std::string& imu) {
        return f.imus.empty() || std::find(f.imus.begin(), f.imus.end(), imu) != f.imus.end();
      };
      if (!gone_long) return false;
      if (inertial) return stopped(s.imu);
      return !hero_imus.empty() && std::all_of(hero_imus.begin(), hero_imus.end(), stopped);
    }
  }
  return false;
}

// Whether the stream was tracking at t: its last transition up to t went to Healthy or Probation
// (none yet: still initialising).
bool upAt(const std::vector<EventRow>& events, const std::string& stream, double t) {
  bool up = false;
  for (const EventRow& e : events) {
    if (e.t_s > t) break;
    if (e.kind == "transition" && e.subject == stream)
      up = e.to == "Healthy" || e.to == "Probation";
  }
  return up;
}

using Interval = std::pair<double, double>;  // [from, to], s

// The union of intervals, as disjoint intervals in time order (touching ones joined).
std::vector<Interval> merged(std::vector<Interval> v) {
  std::sort(v.begin(), v.end());
  std::vector<Interval> out;
  for (const Interval& i : v) {
    if (!out.empty() && i.first <= out.back().second) {
      out.back().second = std::max(out.back().second, i.second);
    } else {
      out.push_back(i);
    }
  }
  return out;
}

// The intervals in which every stream of the stack was expected blind at once, from the applied
// faults the vehicle met (onset to the fault's end, or to its leaving a regional fault's region):
// longer than kMaxUntrackedS, the run is not recoverable.
void judgeRecoverable(RunOutcome& o, const PlannedRun& run, const Stack& stack) {
  std::vector<Interval> all_blind = {{-1e300, 1e300}};
  for (const std::string& s : stack.streams) {
    std::vector<Interval> blind;
    std::size_t k = 0;
    for (std::size_t i = 0; i < run.faults.size(); ++i) {
      if (!run.applied[i]) continue;
      const FaultDetection& d = o.detections.at(k++);
      if (!d.onset_s || std::find(d.affected.begin(), d.affected.end(), s) == d.affected.end()) {
        continue;
      }
      blind.emplace_back(*d.onset_s, d.left_s.value_or(faultEndS(run.faults[i])));
    }
    blind = merged(std::move(blind));
    std::vector<Interval> next;
    for (const Interval& a : all_blind) {
      for (const Interval& b : blind) {
        const double from = std::max(a.first, b.first), to = std::min(a.second, b.second);
        if (to > from) next.emplace_back(from, to);
      }
    }
    all_blind = merged(std::move(next));
  }
  if (stack.streams.empty()) all_blind.clear();
  for (const Interval& i : all_blind) {
    if (i.second - i.first <= kMaxUntrackedS) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "every stream of the stack blind at once for %.1f s (%.1f-%.1f s), longer than "
                  "HeRO may dead-reckon (%.0f s): the position frame breaks",
                  i.second - i.first, i.first, i.second, kMaxUntrackedS);
    o.recoverable = false;
    o.unrecoverable_because = buf;
    return;
  }
}

}  // namespace

bool runFinished(const std::string& run_dir) {
  const fs::path dir(run_dir);
  std::error_code ec;
  for (const char* f : {"map.bt", "summary.json", "state.csv", "events.csv", "run.lcmlog"}) {
    if (!fs::is_regular_file(dir / f, ec)) return false;
  }
  // A run stopped by a signal wrote its whole folder, but it did not finish: made again on resume.
  // A summary that does not parse counts as finished, so reading it reports the error.
  const json summary = json::parse(readTextFile(dir / "summary.json"), nullptr, false);
  return summary.is_discarded() || !summary.contains("interrupted");
}

std::optional<RunFiles> readRunFolder(const std::string& run_dir) {
  if (!runFinished(run_dir)) return std::nullopt;
  const fs::path dir(run_dir);
  RunFiles files;
  files.summary_json = readTextFile(dir / "summary.json");
  files.state_csv = readTextFile(dir / "state.csv");
  files.events_csv = readTextFile(dir / "events.csv");
  files.frame_break_s = frameBreakTimes((dir / "run.lcmlog").string());
  return files;
}

std::vector<double> frameBreakTimes(const std::string& lcm_log) {
  std::vector<double> out;
  lcm::LogFile log(lcm_log, "r");
  if (!log.good()) throw CampaignError(lcm_log + ": cannot read the LCM log");
  const std::string channel = estimation::EdgeChannels{}.state;
  std::int64_t breaks = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e != nullptr; e = log.readNextEvent()) {
    if (e->channel != channel) continue;
    hero_lcm::hero_state_t s;
    if (s.decode(e->data, 0, static_cast<int>(e->datalen)) < 0) {
      throw CampaignError(lcm_log + ": a HERO_STATE message does not decode");
    }
    if (s.frame_breaks > breaks) {
      out.push_back(static_cast<double>(e->timestamp) * 1e-6);
      breaks = s.frame_breaks;
    }
  }
  return out;
}

RunOutcome evaluateRun(const RunFiles& files, const CampaignPlan& plan, const PlannedRun& run,
                       const std::string& label) {
  RunOutcome o;
  json summary;
  try {
    summary = json::parse(files.summary_json);
    o.tree_status = summary.at("tree_status").get<std::string>();
    o.crashed = summary.at("crashed").get<bool>();
    o.landed = summary.at("landed").get<bool>();
    o.sim_time_s = summary.at("sim_time_s").get<double>();
    o.takeoffs = summary.at("takeoffs").get<int>();
    o.summary_max_position_error_m = summary.at("max_position_error_m").get<double>();
  } catch (const json::exception& e) {
    throw CampaignError(label + ": summary.json: " + e.what());
  }
  o.landed_safely = o.landed && !o.crashed;
  o.mission_complete = o.tree_status == "SUCCESS";

  struct Action {
    std::string action, name, status;
    double start_s, end_s;
  };
  std::vector<Action> actions;
  std::vector<std::pair<double, double>> touchdowns;  // t_s, vertical speed
  try {
    for (const json& a : summary.at("actions")) {
      actions.push_back({a.at("action").get<std::string>(), a.at("name").get<std::string>(),
                         a.at("status").get<std::string>(), a.at("start_s").get<double>(),
                         a.at("end_s").get<double>()});
    }
    for (const json& t : summary.at("touchdowns")) {
      touchdowns.emplace_back(t.at("t_s").get<double>(), t.at("vertical_speed_m_s").get<double>());
    }
  } catch (const json::exception& e) {
    throw CampaignError(label + ": summary.json: " + e.what());
  }
  for (const Action& a : actions) {
    const bool landing = a.action == "OpenLoopLand" || a.action == "AttitudeLand";
    const bool planned = std::find(std::begin(kPlannedLandings), std::end(kPlannedLandings),
                                   a.name) != std::end(kPlannedLandings);
    if (!landing || planned) continue;
    // The hardest contact of the landing: a vehicle that touches down sliding may hop off a
    // bump in its spin-down and hit the floor again, harder.
    FailsafeLanding l{a.action, a.start_s, a.end_s, std::nullopt};
    for (const auto& [t, v] : touchdowns) {
      if (t >= a.start_s && t <= a.end_s + kTouchdownSlackS) {
        l.touchdown_vertical_speed_m_s = std::max(l.touchdown_vertical_speed_m_s.value_or(v), v);
      }
    }
    o.failsafe_landings.push_back(l);
  }
  if (!o.failsafe_landings.empty()) {
    const double landed_s = o.failsafe_landings.front().end_s;
    for (const Action& t : actions) {
      if (t.action != "Takeoff" || t.status != "SUCCESS" || t.start_s < landed_s) continue;
      for (const Action& g : actions) {
        if ((g.action == "ExploreGlobal" || g.action == "ReturnHome") && g.start_s >= t.end_s) {
          o.resumed_global = true;
        }
      }
    }
  }
  o.recovered_global = o.resumed_global && o.mission_complete;

  const std::vector<StateRow> rows = parseState(files.state_csv, label);
  if (rows.empty()) throw CampaignError(label + ": state.csv has no rows");
  o.home_distance_m = (rows.back().p_true - rows.front().p_true).norm();
  o.frame_breaks = static_cast<int>(files.frame_break_s.size());
  o.max_good_position_error_m = maxGoodErrorPerFrame(rows, files.frame_break_s);

  const std::vector<EventRow> events = parseEvents(files.events_csv, label);
  for (const EventRow& e : events) {
    if (e.kind == "transition" && e.to == "Failed")
      o.stream_failures.emplace_back(e.t_s, e.subject);
  }

  const MissionInfo& m = plan.missions.at(run.mission);
  const Stack& stack = plan.spec.stacks.at(run.stack);
  const Eigen::Matrix3d R0 =
      Eigen::AngleAxisd(m.start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (std::size_t i = 0; i < run.faults.size(); ++i) {
    if (!run.applied[i]) continue;
    const DrawnFault& f = run.faults[i];
    FaultDetection d;
    d.fault = f.name;
    for (const std::string& s : stack.streams) {
      const StreamInfo* info = streamInfo(m, s);
      if (info != nullptr && expectedToFail(f, *info, m.hero_imus)) d.affected.push_back(s);
    }
    const double end_s = faultEndS(f);
    if (f.mine_wide) {
      if (o.sim_time_s >= f.start_s) d.onset_s = f.start_s;
    } else {
      for (const StateRow& r : rows) {
        if (r.t_s < f.start_s || r.t_s >= end_s) continue;
        const bool inside = insideFault(f, m.start_world + R0 * r.p_true);
        if (!d.onset_s && inside) d.onset_s = r.t_s;
        if (d.onset_s && !inside) {
          d.left_s = r.t_s;
          break;
        }
      }
    }
    if (d.onset_s) {
      for (const std::string& s : d.affected) {
        (upAt(events, s, *d.onset_s) ? d.up_at_onset : d.down_at_onset).push_back(s);
      }
      for (const auto& [t, s] : o.stream_failures) {
        if (t < *d.onset_s || t > end_s + kDetectionSlackS) continue;
        if (std::find(d.up_at_onset.begin(), d.up_at_onset.end(), s) == d.up_at_onset.end()) {
          continue;
        }
        d.detected_s = t;
        d.detected_by = s;
        break;
      }
    }
    o.detections.push_back(d);
  }
  judgeRecoverable(o, run, stack);
  return o;
}

}  // namespace hero::campaign
