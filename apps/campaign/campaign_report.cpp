#include "apps/campaign/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/campaign/text_file.hpp"

namespace hero::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The acceptance figures of issue 11.
constexpr double kHomeToleranceM = 2.0;
constexpr double kGoodPositionToleranceM = 1.0;
constexpr double kMaxFailsafeTouchdownM_S = 0.5;

double r4(double v) {
  return std::round(v * 1e4) / 1e4;
}

json opt(const std::optional<double>& v) {
  return v ? json(r4(*v)) : json(nullptr);
}

struct Stats {
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  std::optional<double> max() const {
    if (values.empty()) return std::nullopt;
    return *std::max_element(values.begin(), values.end());
  }
  std::optional<double> median() const {
    if (values.empty()) return std::nullopt;
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  json toJson() const {
    return {{"count", values.size()}, {"median", opt(median())}, {"max", opt(max())}};
  }
};

// Per stack, over its finished runs.
struct StackFigures {
  int runs = 0, finished = 0, crashed = 0, landed_safely = 0, mission_complete = 0;
  int runs_with_failsafe_landing = 0, resumed_global = 0, recovered_global = 0;
  // Of the runs of seeds with faults that had a fail-safe landing, those whose faults were
  // recoverable (RunOutcome::recoverable) and of those, the ones that recovered Global and
  // finished (a fail-safe landing in a fault-free seed is a false alarm, counted there).
  int failsafe_recoverable = 0, failsafe_recoverable_recovered = 0;
  int success_far_from_home = 0, success_position_off = 0;
  int fault_free_runs = 0, false_alarm_runs = 0, false_alarm_stream_failures = 0,
      false_alarm_failsafe_landings = 0;
  int faults_applied = 0, faults_met = 0, detections_expected = 0, detected = 0;
  int frame_breaks = 0;
  int failsafe_touchdowns_over_limit = 0, failsafe_landings_without_touchdown = 0;
  Stats home_distance_m, max_good_position_error_m, detection_latency_s, failsafe_touchdown_m_s;
};

std::vector<StackFigures> figures(const CampaignPlan& plan, const Outcomes& outcomes) {
  std::vector<StackFigures> out(plan.spec.stacks.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& run = plan.runs[i];
    StackFigures& s = out.at(run.stack);
    ++s.runs;
    if (!outcomes[i]) continue;
    const RunOutcome& o = *outcomes[i];
    ++s.finished;
    s.crashed += o.crashed ? 1 : 0;
    s.landed_safely += o.landed_safely ? 1 : 0;
    s.mission_complete += o.mission_complete ? 1 : 0;
    s.runs_with_failsafe_landing += o.failsafe_landings.empty() ? 0 : 1;
    s.resumed_global += o.resumed_global ? 1 : 0;
    s.recovered_global += o.recovered_global ? 1 : 0;
    if (!o.failsafe_landings.empty() && !run.faults.empty() && o.recoverable) {
      ++s.failsafe_recoverable;
      s.failsafe_recoverable_recovered += o.recovered_global ? 1 : 0;
    }
    if (o.mission_complete && o.home_distance_m > kHomeToleranceM) ++s.success_far_from_home;
    if (o.mission_complete && o.max_good_position_error_m > kGoodPositionToleranceM) {
      ++s.success_position_off;
    }
    s.home_distance_m.add(o.home_distance_m);
    s.max_good_position_error_m.add(o.max_good_position_error_m);
    s.frame_breaks += o.frame_breaks;
    if (run.faults.empty()) {
      ++s.fault_free_runs;
      const int fs = static_cast<int>(o.failsafe_landings.size());
      const int sf = static_cast<int>(o.stream_failures.size());
      s.false_alarm_stream_failures += sf;
      s.false_alarm_failsafe_landings += fs;
      s.false_alarm_runs += (fs + sf) > 0 ? 1 : 0;
    }
    for (const FaultDetection& d : o.detections) {
      ++s.faults_applied;
      if (!d.onset_s) continue;
      ++s.faults_met;
      if (d.up_at_onset.empty()) continue;
      ++s.detections_expected;
      if (!d.detected_s) continue;
      ++s.detected;
      s.detection_latency_s.add(*d.detected_s - *d.onset_s);
    }
    for (const FailsafeLanding& l : o.failsafe_landings) {
      if (!l.touchdown_vertical_speed_m_s) {
        ++s.failsafe_landings_without_touchdown;
        continue;
      }
      s.failsafe_touchdown_m_s.add(*l.touchdown_vertical_speed_m_s);
      if (*l.touchdown_vertical_speed_m_s > kMaxFailsafeTouchdownM_S) {
        ++s.failsafe_touchdowns_over_limit;
      }
    }
  }
  return out;
}

json outcomeJson(const RunOutcome& o) {
  json landings = json::array();
  for (const FailsafeLanding& l : o.failsafe_landings) {
    landings.push_back({{"action", l.action},
                        {"start_s", r4(l.start_s)},
                        {"end_s", r4(l.end_s)},
                        {"touchdown_vertical_speed_m_s", opt(l.touchdown_vertical_speed_m_s)}});
  }
  json failures = json::array();
  for (const auto& [t, s] : o.stream_failures) failures.push_back({{"t_s", r4(t)}, {"stream", s}});
  json detections = json::array();
  for (const FaultDetection& d : o.detections) {
    detections.push_back(
        {{"fault", d.fault},
         {"affected_streams", d.affected},
         {"up_at_onset", d.up_at_onset},
         {"down_at_onset", d.down_at_onset},
         {"onset_s", opt(d.onset_s)},
         {"left_s", opt(d.left_s)},
         {"detected_s", opt(d.detected_s)},
         {"detected_by", d.detected_by.empty() ? json(nullptr) : json(d.detected_by)},
         {"latency_s",
          d.onset_s && d.detected_s ? json(r4(*d.detected_s - *d.onset_s)) : json(nullptr)}});
  }
  return {{"tree_status", o.tree_status},
          {"crashed", o.crashed},
          {"landed", o.landed},
          {"landed_safely", o.landed_safely},
          {"mission_complete", o.mission_complete},
          {"sim_time_s", r4(o.sim_time_s)},
          {"takeoffs", o.takeoffs},
          {"failsafe_landings", landings},
          {"resumed_global", o.resumed_global},
          {"recovered_global", o.recovered_global},
          {"recoverable", o.recoverable},
          {"unrecoverable_because", o.recoverable ? json(nullptr) : json(o.unrecoverable_because)},
          {"home_distance_m", r4(o.home_distance_m)},
          {"max_good_position_error_m", r4(o.max_good_position_error_m)},
          {"summary_max_position_error_m", r4(o.summary_max_position_error_m)},
          {"frame_breaks", o.frame_breaks},
          {"stream_failures", failures},
          {"detections", detections}};
}

json figuresJson(const StackFigures& s) {
  return {{"runs", s.runs},
          {"finished", s.finished},
          {"crashed", s.crashed},
          {"landed_safely", s.landed_safely},
          {"mission_complete", s.mission_complete},
          {"runs_with_failsafe_landing", s.runs_with_failsafe_landing},
          {"resumed_global", s.resumed_global},
          {"recovered_global", s.recovered_global},
          {"failsafe_runs_recoverable", s.failsafe_recoverable},
          {"failsafe_runs_recoverable_recovered", s.failsafe_recoverable_recovered},
          {"success_farther_than_2m_from_home", s.success_far_from_home},
          {"success_with_good_position_off_by_more_than_1m", s.success_position_off},
          {"home_distance_m", s.home_distance_m.toJson()},
          {"max_good_position_error_m", s.max_good_position_error_m.toJson()},
          {"frame_breaks", s.frame_breaks},
          {"fault_free_runs", s.fault_free_runs},
          {"false_alarm_runs", s.false_alarm_runs},
          {"false_alarm_stream_failures", s.false_alarm_stream_failures},
          {"false_alarm_failsafe_landings", s.false_alarm_failsafe_landings},
          {"faults_applied", s.faults_applied},
          {"faults_met", s.faults_met},
          {"detections_expected", s.detections_expected},
          {"detected", s.detected},
          {"detection_latency_s", s.detection_latency_s.toJson()},
          {"failsafe_touchdown_vertical_speed_m_s", s.failsafe_touchdown_m_s.toJson()},
          {"failsafe_touchdowns_over_0_5_m_s", s.failsafe_touchdowns_over_limit},
          {"failsafe_landings_without_touchdown", s.failsafe_landings_without_touchdown}};
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string fmtOpt(const std::optional<double>& v, const char* f) {
  return v ? fmt(f, *v) : std::string("–");
}

std::string ofRuns(int n, int of) {
  return std::to_string(n) + " / " + std::to_string(of);
}

std::string cell(const std::optional<RunOutcome>& o) {
  if (!o) return "not finished";
  std::string s = o->crashed ? "**CRASH**" : o->tree_status;
  s += fmt(", home %.1f m", o->home_distance_m);
  s += fmt(", err %.2f m", o->max_good_position_error_m);
  if (!o->failsafe_landings.empty()) {
    s += ", " + std::to_string(o->failsafe_landings.size()) + " fail-safe";
    s += o->recovered_global ? " (recovered)" : (o->resumed_global ? " (resumed)" : "");
    if (!o->recoverable) s += " (unrecoverable)";
  }
  if (o->frame_breaks > 0) s += ", " + std::to_string(o->frame_breaks) + " frame break(s)";
  return s;
}

}  // namespace

std::string campaignJson(const CampaignPlan& plan, const Outcomes& outcomes) {
  std::size_t finished = 0;
  for (const auto& o : outcomes) finished += o ? 1 : 0;
  json missions = json::array();
  for (const MissionInfo& m : plan.missions) missions.push_back(m.name);
  json stacks = json::array();
  const std::vector<StackFigures> fig = figures(plan, outcomes);
  for (std::size_t i = 0; i < plan.spec.stacks.size(); ++i) {
    stacks.push_back({{"name", plan.spec.stacks[i].name},
                      {"streams", plan.spec.stacks[i].streams},
                      {"figures", figuresJson(fig[i])}});
  }
  json runs = json::array();
  json seeds = json::array();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& r = plan.runs[i];
    json faults = json::array();
    for (std::size_t k = 0; k < r.faults.size(); ++k) {
      faults.push_back({{"name", r.faults[k].name},
                        {"kind", faultKindName(r.faults[k].kind)},
                        {"applied", static_cast<bool>(r.applied[k])},
                        {"description", describeFault(r.faults[k])}});
    }
    json run = {{"id", r.id},
                {"mission", plan.missions.at(r.mission).name},
                {"stack", plan.spec.stacks.at(r.stack).name},
                {"seed", r.seed},
                {"fault_free", r.faults.empty()},
                {"faults", faults},
                {"finished", outcomes[i].has_value()},
                {"outcome", outcomes[i] ? outcomeJson(*outcomes[i]) : json(nullptr)}};
    runs.push_back(run);
    if (r.stack == 0) {
      seeds.push_back({{"mission", run["mission"]},
                       {"seed", r.seed},
                       {"fault_free", r.faults.empty()},
                       {"faults", faults},
                       {"runs", json::object()}});
    }
    seeds.back()["runs"][plan.spec.stacks.at(r.stack).name] = r.id;
  }
  const json j = {{"campaign", plan.spec.name},
                  {"campaign_seed", plan.spec.seed},
                  {"seeds_first", plan.spec.first_seed},
                  {"seeds_count", plan.spec.seed_count},
                  {"missions", missions},
                  {"runs_planned", plan.runs.size()},
                  {"runs_finished", finished},
                  {"complete", finished == plan.runs.size()},
                  {"stacks", stacks},
                  {"seeds", seeds},
                  {"runs", runs}};
  return j.dump(2) + "\n";
}

std::string campaignMarkdown(const CampaignPlan& plan, const Outcomes& outcomes,
                             const std::optional<WallTime>& wall) {
  std::size_t finished = 0;
  for (const auto& o : outcomes) finished += o ? 1 : 0;
  const std::vector<StackFigures> fig = figures(plan, outcomes);
  std::ostringstream md;
  md << "# Campaign `" << plan.spec.name << "`\n\n";
  md << "Campaign seed " << plan.spec.seed << ", seeds " << plan.spec.first_seed << "–"
     << plan.spec.first_seed + plan.spec.seed_count - 1 << ", missions:";
  for (const MissionInfo& m : plan.missions) md << " `" << m.name << "`";
  md << ". " << finished << " of " << plan.runs.size() << " runs finished";
  md << (finished == plan.runs.size() ? ".\n"
                                      : ": **INCOMPLETE** (figures cover the finished runs).\n");
  if (wall) {
    md << "\nWall time " << fmt("%.1f", wall->wall_s) << " s with -j " << wall->jobs << " ("
       << wall->runs_made << " runs made by this invocation"
       << (wall->interrupted ? ", interrupted" : "") << ").\n";
  }
  md << "\nDefinitions: docs/hero_campaign.md (\"Metrics\").\n\n## Per stack\n\n| figure |";
  for (const Stack& s : plan.spec.stacks) md << " `" << s.name << "` |";
  md << "\n|---|";
  for (std::size_t i = 0; i < fig.size(); ++i) md << "---|";
  md << "\n";
  auto row = [&](const std::string& name, auto value) {
    md << "| " << name << " |";
    for (const StackFigures& s : fig) md << " " << value(s) << " |";
    md << "\n";
  };
  row("streams", [&](const StackFigures& s) {
    const Stack& st = plan.spec.stacks.at(static_cast<std::size_t>(&s - fig.data()));
    std::string names;
    for (const std::string& n : st.streams) names += (names.empty() ? "" : ", ") + n;
    return names;
  });
  row("runs finished", [](const StackFigures& s) { return ofRuns(s.finished, s.runs); });
  row("crashed", [](const StackFigures& s) { return ofRuns(s.crashed, s.finished); });
  row("landed safely", [](const StackFigures& s) { return ofRuns(s.landed_safely, s.finished); });
  row("mission complete (SUCCESS)",
      [](const StackFigures& s) { return ofRuns(s.mission_complete, s.finished); });
  row("runs with a fail-safe landing",
      [](const StackFigures& s) { return ofRuns(s.runs_with_failsafe_landing, s.finished); });
  row("… recovered Global and finished", [](const StackFigures& s) {
    return ofRuns(s.recovered_global, s.runs_with_failsafe_landing);
  });
  row("… of those with a recoverable fault: recovered Global and finished",
      [](const StackFigures& s) {
        std::string c = ofRuns(s.failsafe_recoverable_recovered, s.failsafe_recoverable);
        if (s.failsafe_recoverable > 0) {
          c += fmt(" (%.0f %%)", 100.0 * s.failsafe_recoverable_recovered / s.failsafe_recoverable);
        }
        return c;
      });
  row("SUCCESS > 2 m from home",
      [](const StackFigures& s) { return std::to_string(s.success_far_from_home); });
  row("SUCCESS with a Good position off > 1 m",
      [](const StackFigures& s) { return std::to_string(s.success_position_off); });
  row("home distance median / max (m)", [](const StackFigures& s) {
    return fmtOpt(s.home_distance_m.median(), "%.2f") + " / " +
           fmtOpt(s.home_distance_m.max(), "%.2f");
  });
  row("largest Good position error median / max (m)", [](const StackFigures& s) {
    return fmtOpt(s.max_good_position_error_m.median(), "%.2f") + " / " +
           fmtOpt(s.max_good_position_error_m.max(), "%.2f");
  });
  row("frame breaks", [](const StackFigures& s) { return std::to_string(s.frame_breaks); });
  row("false alarms in fault-free runs (runs; stream failures, fail-safe landings)",
      [](const StackFigures& s) {
        return ofRuns(s.false_alarm_runs, s.fault_free_runs) + "; " +
               std::to_string(s.false_alarm_stream_failures) + ", " +
               std::to_string(s.false_alarm_failsafe_landings);
      });
  row("faults applied / met / detectable / detected", [](const StackFigures& s) {
    return std::to_string(s.faults_applied) + " / " + std::to_string(s.faults_met) + " / " +
           std::to_string(s.detections_expected) + " / " + std::to_string(s.detected);
  });
  row("detection latency median / max (s)", [](const StackFigures& s) {
    return fmtOpt(s.detection_latency_s.median(), "%.2f") + " / " +
           fmtOpt(s.detection_latency_s.max(), "%.2f");
  });
  row("fail-safe touchdowns: count, max (m/s), > 0.5 m/s", [](const StackFigures& s) {
    return std::to_string(s.failsafe_touchdown_m_s.values.size()) + ", " +
           fmtOpt(s.failsafe_touchdown_m_s.max(), "%.2f") + ", " +
           std::to_string(s.failsafe_touchdowns_over_limit);
  });

  md << "\n## Side by side\n\n| mission | seed | faults |";
  for (const Stack& s : plan.spec.stacks) md << " `" << s.name << "` |";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < fig.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& r = plan.runs[i];
    if (r.stack == 0) {
      std::string faults;
      for (std::size_t k = 0; k < r.faults.size(); ++k) {
        faults += (faults.empty() ? "" : "; ") + describeFault(r.faults[k]);
      }
      md << "| " << plan.missions.at(r.mission).name << " | " << r.seed << " | "
         << (faults.empty() ? "none" : faults) << " |";
    }
    std::string c = cell(outcomes[i]);
    for (std::size_t k = 0; k < r.faults.size(); ++k) {
      if (!r.applied[k]) c += " (no " + r.faults[k].stream + ": its crash not applied)";
    }
    md << " " << c << " |";
    if (i + 1 == plan.runs.size() || plan.runs[i + 1].stack == 0) md << "\n";
  }
  bool heading = false;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!outcomes[i] || outcomes[i]->recoverable) continue;
    if (!heading) {
      md << "\n## Unrecoverable faults\n\n";
      heading = true;
    }
    md << "- `" << plan.runs[i].id << "`: " << outcomes[i]->unrecoverable_because << "\n";
  }
  return md.str();
}

void writeWallTime(const std::string& dir, const WallTime& wall) {
  const json j = {{"wall_s", wall.wall_s},
                  {"jobs", wall.jobs},
                  {"runs_made", wall.runs_made},
                  {"interrupted", wall.interrupted}};
  writeTextFile(fs::path(dir) / "wall_time.json", j.dump(2) + "\n");
}

std::size_t writeCampaignReport(const std::string& dir) {
  const fs::path d(dir);
  std::ifstream in(d / "plan.json");
  if (!in)
    throw CampaignError((d / "plan.json").string() +
                        ": cannot read (run `hero campaign plan` first)");
  std::stringstream text;
  text << in.rdbuf();
  const CampaignPlan plan = parsePlanJson(text.str(), (d / "plan.json").string());
  Outcomes outcomes;
  std::size_t finished = 0;
  for (const PlannedRun& r : plan.runs) {
    // The folder beside plan.json, so a campaign folder copied elsewhere still reports.
    const fs::path run_dir = d / "runs" / r.id;
    const std::optional<RunFiles> files = readRunFolder(run_dir.string());
    if (!files) {
      outcomes.emplace_back();
      continue;
    }
    outcomes.push_back(evaluateRun(*files, plan, r, run_dir.string()));
    ++finished;
  }
  std::optional<WallTime> wall;
  if (fs::is_regular_file(d / "wall_time.json")) {
    try {
      const json j = json::parse(readTextFile(d / "wall_time.json"));
      wall = WallTime{j.at("wall_s").get<double>(), j.at("jobs").get<int>(),
                      j.at("runs_made").get<int>(), j.at("interrupted").get<bool>()};
    } catch (const json::exception&) {
      wall.reset();
    }
  }
  writeTextFile(d / "campaign.json", campaignJson(plan, outcomes));
  writeTextFile(d / "campaign.md", campaignMarkdown(plan, outcomes, wall));
  return finished;
}

}  // namespace hero::campaign
