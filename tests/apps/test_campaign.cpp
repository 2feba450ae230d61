// hero campaign, without running a simulation: campaign files are read strictly (file:line:
// key), the expansion and the fault draws are deterministic and shared by the stacks of a seed,
// the generated missions are valid explore missions with the stack's streams and the drawn faults,
// and the report computes its figures from hand-made run folders.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hero_lcm/hero_state_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "apps/campaign/campaign_plan.hpp"
#include "apps/campaign/campaign_report.hpp"
#include "apps/campaign/campaign_spec.hpp"
#include "apps/campaign/fault_draw.hpp"
#include "apps/campaign/run_outcome.hpp"
#include "apps/explore/explore_mission.hpp"
#include "apps/fly/fly_mission.hpp"

namespace hero::campaign {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSource = HERO_SOURCE_DIR;
const std::string kFile = kSource + "/missions/campaigns/test.yaml";  // labels messages only

const std::string kCampaign = R"(name: unit
seed: 11
missions: [../explore/mine_entrance_short.yaml]
seeds: {count: 40, first: 3}
stacks:
  - {name: hero, streams: [vio, lio, flow]}
  - {name: vio_only, streams: [vio]}
faults:
  - kind: dust_cloud
    probability: 0.5
    where: {drifts: {segments: [adit], along_m: [40, 85], height_m: 1.5}, radius_m: [4, 10]}
    start_s: [20, 70]
    duration_s: [5, 20]
    peak_density: [0.5, 0.95]
  - kind: stream_crash
    probability: 0.5
    streams: [lio]
    start_s: [20, 30]
    duration_s: 2
  - kind: darkness
    probability: 0.3
    where: {box: {min: [50, -2, -1], max: [70, 2, 1]}, radius_m: 3}
    start_s: 10
    duration_s: [10, 20]
)";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kCampaign;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string errorOf(const std::string& text) {
  try {
    parseCampaign(text, kFile);
  } catch (const CampaignError& e) {
    return e.what();
  }
  return "";
}

// A mission as the plan sees it, without loading one: two drifts along x, three streams.
MissionInfo handMadeMission() {
  MissionInfo m;
  m.file = kSource + "/missions/explore/mine_entrance_short.yaml";
  m.name = "mine_entrance_short";
  m.world = kSource + "/missions/worlds/mine_entrance.yaml";
  m.tree = kSource + "/trees/mine_exploration.xml";
  m.start_world = {60.0, 2.5, -1.42};
  for (const auto& [name, kind] : {std::pair{"vio", sim::EmulatedKind::Vio},
                                   {"lio", sim::EmulatedKind::Lio},
                                   {"flow", sim::EmulatedKind::Flow}}) {
    m.streams.push_back(
        {name, sim::emulatedKindName(kind), sim::defaultSpec(kind, name).failure, ""});
  }
  m.drifts = {{"adit", {{0, 0, 0}, {120, 0, -3}}}, {"north", {{120, 0, -3}, {120, 50, -3}}}};
  return m;
}

CampaignPlan handMadePlan(const std::string& text = kCampaign) {
  return expandCampaign(parseCampaign(text, kFile), {handMadeMission()}, "/tmp/unit_campaign",
                        "/opt/hero/bin/hero");
}

TEST(CampaignFile, TheShippedCampaignLoads) {
  const CampaignSpec c = loadCampaign(kSource + "/missions/campaigns/mine_entrance_compound.yaml");
  EXPECT_EQ(c.name, "mine_entrance_compound");
  EXPECT_EQ(c.seed_count, 100u);
  ASSERT_EQ(c.stacks.size(), 4u);
  EXPECT_EQ(c.stacks[0].streams, (std::vector<std::string>{"vio", "lio", "flow"}));
  EXPECT_EQ(c.stacks[3].streams, (std::vector<std::string>{"flow"}));
  ASSERT_EQ(c.faults.size(), 8u);
  EXPECT_EQ(c.faults[0].kind, FaultKind::DustCloud);
  EXPECT_EQ(c.faults[0].where.type, Where::Type::Drifts);
  EXPECT_DOUBLE_EQ(c.faults[0].peak_density.hi, 0.95);
  EXPECT_EQ(c.faults[1].where.type, Where::Type::MineWide);
  EXPECT_EQ(c.faults[6].kind, FaultKind::ImuOutage);
  EXPECT_EQ(c.faults[6].imus, (std::vector<std::string>{"hero_a"}));
  EXPECT_EQ(c.faults[7].imus, (std::vector<std::string>{"hero_a", "hero_b"}));
  ASSERT_EQ(c.missions.size(), 1u);
  // Its base mission flies all three streams, without faults of its own.
  const explore::ExploreMission m = explore::loadExploreMission(c.missions[0]);
  EXPECT_EQ(m.sim.name, "mine_entrance_campaign");
  ASSERT_EQ(m.sim.emulated_streams.size(), 3u);
  EXPECT_EQ(m.sim.emulated_streams[1].kind, sim::EmulatedKind::Lio);
  EXPECT_TRUE(m.sim.environment.dust_clouds.empty());
  EXPECT_TRUE(m.sim.environment.sensor_faults.empty());
}

TEST(CampaignFile, MistakesNameFileLineAndKey) {
  EXPECT_THAT(errorOf(kCampaign + "colour: red\n"),
              HasSubstr("test.yaml:25: (root): unknown key 'colour'"));
  EXPECT_THAT(errorOf(with("    peak_density: [0.5, 0.95]", "    light_scale: 0.1")),
              HasSubstr("test.yaml:14: faults[0]: unknown key 'light_scale'"));
  EXPECT_THAT(errorOf(with("probability: 0.5", "probability: 1.5")),
              HasSubstr("test.yaml:10: faults[0].probability: value 1.5 out of range [0, 1]"));
  EXPECT_THAT(errorOf(with("kind: darkness", "kind: smoke")),
              HasSubstr("faults[2].kind: unknown kind 'smoke'"));
  EXPECT_THAT(errorOf(with("duration_s: [5, 20]", "duration_s: [20, 5]")),
              HasSubstr("test.yaml:13: faults[0].duration_s: hi is below lo"));
  EXPECT_THAT(errorOf(with("radius_m: 3}", "radius_m: 3, drifts: {}}")),
              HasSubstr("faults[2].where: give exactly one of 'mine_wide', 'box' or 'drifts'"));
  EXPECT_THAT(errorOf(with("streams: [lio]", "sensors: [lio]")),
              HasSubstr("faults[1]: missing required key 'streams'"));
  EXPECT_THAT(
      errorOf(with("  - kind: stream_crash", "  - kind: sensor_dropout\n    sensors: [sonar]")),
      HasSubstr("unknown sensor 'sonar'"));
  EXPECT_THAT(errorOf(with("[../explore/mine_entrance_short.yaml]", "[nowhere.yaml]")),
              HasSubstr("test.yaml:3: missions: no such file"));
  EXPECT_THAT(errorOf(with("{name: vio_only, streams: [vio]}", "{name: hero, streams: [vio]}")),
              HasSubstr("test.yaml:7: stacks[1].name: duplicate stack 'hero'"));
  EXPECT_THAT(errorOf(with("seeds: {count: 40, first: 3}\n", "")),
              HasSubstr("missing required key 'seeds'"));
  EXPECT_THAT(errorOf("name: x\nseed: [1\n"), HasSubstr("test.yaml:"));
}

TEST(CampaignPlan, StacksMustKeepStreamsTheMissionHas) {
  try {
    handMadePlan(with("{name: vio_only, streams: [vio]}", "{name: vio_only, streams: [vins]}"));
    ADD_FAILURE() << "no error";
  } catch (const CampaignError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("test.yaml:7: stacks: stack 'vio_only' keeps "
                                                 "stream 'vins'"));
  }
  try {
    handMadePlan(with("streams: [lio]", "streams: [slam]"));
    ADD_FAILURE() << "no error";
  } catch (const CampaignError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("test.yaml:15: faults: stream_crash names "
                                                 "stream 'slam'"));
  }
}

TEST(CampaignPlan, MissionNamesMustBeUniqueAndFitForFolderNames) {
  const CampaignSpec spec = parseCampaign(kCampaign, kFile);
  MissionInfo odd = handMadeMission();
  odd.name = "mine entrance";
  EXPECT_THROW(expandCampaign(spec, {odd}, "/tmp/x", "hero"), CampaignError);
  EXPECT_THROW(expandCampaign(spec, {handMadeMission(), handMadeMission()}, "/tmp/x", "hero"),
               CampaignError);
}

TEST(CampaignPlan, ExpandsMissionSeedStackWithTheSameFaultsForEveryStackOfASeed) {
  const CampaignPlan plan = handMadePlan();
  ASSERT_EQ(plan.runs.size(), 80u);
  EXPECT_EQ(plan.runs[0].id, "mine_entrance_short_s3_hero");
  EXPECT_EQ(plan.runs[1].id, "mine_entrance_short_s3_vio_only");
  EXPECT_EQ(plan.runs[79].id, "mine_entrance_short_s42_vio_only");
  EXPECT_EQ(plan.runs[0].run_dir, "/tmp/unit_campaign/runs/mine_entrance_short_s3_hero");
  int fault_free = 0, crashes = 0;
  for (std::size_t i = 0; i < plan.runs.size(); i += 2) {
    const PlannedRun& hero = plan.runs[i];
    const PlannedRun& vio = plan.runs[i + 1];
    ASSERT_EQ(hero.seed, vio.seed);
    ASSERT_EQ(hero.faults.size(), vio.faults.size());
    for (std::size_t k = 0; k < hero.faults.size(); ++k) {
      EXPECT_EQ(describeFault(hero.faults[k]), describeFault(vio.faults[k]));
      const DrawnFault& f = hero.faults[k];
      if (f.kind == FaultKind::StreamCrash) {
        ++crashes;
        EXPECT_TRUE(hero.applied[k]);
        EXPECT_FALSE(vio.applied[k]) << "vio_only has no lio to crash";
        EXPECT_GE(f.start_s, 20.0);
        EXPECT_LE(f.start_s, 30.0);
        EXPECT_DOUBLE_EQ(f.duration_s, 2.0);
      }
      if (f.kind == FaultKind::DustCloud) {
        EXPECT_FALSE(f.mine_wide);
        // On the adit (y = 0), 40-85 m from its first point, 1.5 m above the floor centre line.
        EXPECT_NEAR(f.center_m.y(), 0.0, 1e-9);
        EXPECT_GE(f.center_m.x(), 40.0 - 0.06);
        EXPECT_LE(f.center_m.x(), 85.0 + 0.06);
        EXPECT_NEAR(f.center_m.z(), -3.0 * f.center_m.x() / 120.0 + 1.5, 0.06);
        EXPECT_GE(f.radius_m, 4.0);
        EXPECT_LE(f.radius_m, 10.0);
        EXPECT_GE(f.peak_density, 0.5);
        EXPECT_LE(f.peak_density, 0.95);
        EXPECT_NEAR(f.peak_density * 100.0, std::round(f.peak_density * 100.0), 1e-6);
      }
      if (f.kind == FaultKind::Darkness) {
        EXPECT_GE(f.center_m.x(), 50.0);
        EXPECT_LE(f.center_m.x(), 70.0);
        EXPECT_DOUBLE_EQ(f.radius_m, 3.0);
        EXPECT_DOUBLE_EQ(f.start_s, 10.0);
      }
    }
    fault_free += hero.faults.empty() ? 1 : 0;
  }
  // 40 seeds at 0.5 x 0.5 x 0.7 = 17.5 % fault-free and half with a crash: both happen.
  EXPECT_GT(fault_free, 0);
  EXPECT_LT(fault_free, 20);
  EXPECT_GT(crashes, 5);
  EXPECT_LT(crashes, 35);
}

TEST(CampaignPlan, DrawsDependOnlyOnTheCampaignSeedTheRunSeedAndTheDistribution) {
  const CampaignSpec spec = parseCampaign(kCampaign, kFile);
  const std::vector<DriftPolyline> drifts = handMadeMission().drifts;
  auto described = [](const std::vector<DrawnFault>& faults) {
    std::vector<std::string> out;
    for (const DrawnFault& f : faults) out.push_back(f.name + ": " + describeFault(f));
    return out;
  };
  EXPECT_EQ(described(drawFaults(spec, drifts, 5)), described(drawFaults(spec, drifts, 5)));
  // Other seeds, another campaign seed: other faults.
  int differ = 0;
  for (std::uint64_t s = 1; s < 20; ++s) {
    differ += described(drawFaults(spec, drifts, s)) != described(drawFaults(spec, drifts, s + 1));
  }
  EXPECT_GT(differ, 15);
  CampaignSpec other = spec;
  other.seed = 12;
  differ = 0;
  for (std::uint64_t s = 1; s < 20; ++s) {
    differ += described(drawFaults(spec, drifts, s)) != described(drawFaults(other, drifts, s));
  }
  EXPECT_GT(differ, 15);
  // A distribution added at the end leaves the draws of the others as they were.
  CampaignSpec more = spec;
  FaultDistribution imu;
  imu.kind = FaultKind::ImuOutage;
  imu.probability = 1.0;
  more.faults.push_back(imu);
  for (std::uint64_t s = 1; s < 20; ++s) {
    std::vector<std::string> a = described(drawFaults(more, drifts, s));
    ASSERT_FALSE(a.empty());
    EXPECT_THAT(a.back(), HasSubstr("imu_outage"));
    a.pop_back();
    EXPECT_EQ(a, described(drawFaults(spec, drifts, s)));
  }
  // Probability 0: never; 1: always.
  CampaignSpec none = spec;
  for (FaultDistribution& d : none.faults) d.probability = 0.0;
  EXPECT_TRUE(drawFaults(none, drifts, 3).empty());
  CampaignSpec all = spec;
  for (FaultDistribution& d : all.faults) d.probability = 1.0;
  EXPECT_EQ(drawFaults(all, drifts, 3).size(), 3u);
  // A drift the world does not have, or no length left on it, is an error at the fault's line.
  CampaignSpec wrong = all;
  wrong.faults[0].where.segments = {"south"};
  EXPECT_THROW(drawFaults(wrong, drifts, 3), CampaignError);
  wrong.faults[0].where.segments = {"north"};
  wrong.faults[0].where.along_m = {60.0, 80.0};
  try {
    drawFaults(wrong, drifts, 3);
    ADD_FAILURE() << "no error";
  } catch (const CampaignError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("test.yaml:9: faults[0].where.drifts: no drift"));
  }
}

TEST(CampaignFile, TheDeepMineCampaignPlansItsFourHundredRuns) {
  const CampaignSpec c = loadCampaign(kSource + "/missions/campaigns/deep_mine_compound.yaml");
  EXPECT_EQ(c.name, "deep_mine_compound");
  const MissionInfo info = describeMission(c.missions[0]);
  EXPECT_EQ(info.name, "deep_mine_campaign");
  // Every regional fault finds its drifts in deep_mine.
  const CampaignPlan plan = expandCampaign(c, {info}, "/tmp/unit_deep", "/opt/hero/bin/hero");
  EXPECT_EQ(plan.runs.size(), 400u);
  std::size_t faults = 0;
  for (const PlannedRun& r : plan.runs) faults += r.faults.size();
  EXPECT_GT(faults, 300u);
}

TEST(CampaignPlan, AnImuOutageStopsTheIMUsItNamesTogetherAndThePlanKeepsWhichEachStreamUses) {
  const std::string text = std::string(R"(name: imus
seed: 5
missions: [../explore/mine_entrance_campaign.yaml]
seeds: {count: 2, first: 1}
stacks:
  - {name: hero, streams: [vio, lio, flow]}
faults:
  - {kind: imu_outage, probability: 1.0, imus: [hero_a, hero_b], start_s: 30, duration_s: 4}
)");
  const std::string file = kSource + "/missions/campaigns/imus.yaml";
  const CampaignSpec spec = parseCampaign(text, file);
  const MissionInfo info = describeMission(spec.missions[0]);
  ASSERT_EQ(info.streams.size(), 3u);
  EXPECT_EQ(info.streams[0].imu, "hero_a");
  EXPECT_EQ(info.streams[1].imu, "hero_b");
  EXPECT_EQ(info.hero_imus, (std::vector<std::string>{"hero_a", "hero_b"}));
  const CampaignPlan plan = expandCampaign(spec, {info}, "/tmp/unit_imus", "/opt/hero/bin/hero");
  ASSERT_EQ(plan.runs.size(), 2u);
  ASSERT_EQ(plan.runs[0].faults.size(), 1u);
  EXPECT_EQ(plan.runs[0].faults[0].imus, (std::vector<std::string>{"hero_a", "hero_b"}));
  const explore::ExploreMission m = explore::parseExploreMission(
      runMissionYaml(fly::readMissionFile(info.file), plan, plan.runs[0]), "/nowhere/mission.yaml");
  ASSERT_EQ(m.sim.environment.sensor_faults.size(), 1u);
  EXPECT_EQ(m.sim.environment.sensor_faults[0].imus,
            (std::vector<std::string>{"hero_a", "hero_b"}));
  EXPECT_EQ(m.sim.autopilot_imu, "fcu") << "the vehicle keeps its autopilot";
  // plan.json keeps both.
  const CampaignPlan back = parsePlanJson(planJson(plan), "plan.json");
  EXPECT_EQ(back.runs[0].faults[0].imus, plan.runs[0].faults[0].imus);
  EXPECT_EQ(back.missions[0].streams[1].imu, "hero_b");
  EXPECT_EQ(back.missions[0].hero_imus, info.hero_imus);
  // imus belongs to imu_outage only.
  EXPECT_THAT(errorOf(with("streams: [lio]", "streams: [lio]\n    imus: [hero_a]")),
              HasSubstr("unknown key 'imus'"));
}

TEST(CampaignPlan, TheGeneratedMissionIsTheBaseWithTheStacksStreamsAndTheDrawnFaults) {
  CampaignPlan plan = handMadePlan(with("probability: 0.3", "probability: 1.0"));
  const std::string base = fly::readMissionFile(plan.missions[0].file);
  const PlannedRun* hero = nullptr;
  const PlannedRun* vio = nullptr;
  for (std::size_t i = 0; i + 1 < plan.runs.size(); i += 2) {
    bool crash = false;
    for (const DrawnFault& f : plan.runs[i].faults) crash |= f.kind == FaultKind::StreamCrash;
    if (crash && plan.runs[i].faults.size() == 3) {
      hero = &plan.runs[i];
      vio = &plan.runs[i + 1];
      break;
    }
  }
  ASSERT_NE(hero, nullptr) << "a seed with all three faults";
  // Where the campaign folder is does not matter to the parser: the paths in it are absolute.
  const explore::ExploreMission h =
      explore::parseExploreMission(runMissionYaml(base, plan, *hero), "/nowhere/mission.yaml");
  EXPECT_EQ(h.sim.name, hero->id);
  EXPECT_EQ(h.sim.seed, hero->seed);
  EXPECT_EQ(h.sim.world_path, plan.missions[0].world);
  EXPECT_EQ(h.tree_path, plan.missions[0].tree);
  ASSERT_EQ(h.sim.emulated_streams.size(), 3u);
  ASSERT_EQ(h.sim.environment.dust_clouds.size(), 1u);
  ASSERT_EQ(h.sim.environment.darkness.size(), 1u);
  ASSERT_EQ(h.sim.environment.sensor_faults.size(), 1u);
  // The LIO's crash takes its LiDAR away for the drawn time.
  EXPECT_EQ(h.sim.environment.sensor_faults[0].sensor, sim::SensorId::Lidar);
  EXPECT_DOUBLE_EQ(h.sim.environment.sensor_faults[0].rate_factor, 0.0);
  EXPECT_EQ(h.sim.environment.sensor_faults[0].window.duration_us, 2'000'000);
  for (const DrawnFault& f : hero->faults) {
    if (f.kind != FaultKind::DustCloud) continue;
    const sim::DustCloud& c = h.sim.environment.dust_clouds[0];
    EXPECT_EQ(c.name, f.name);
    EXPECT_DOUBLE_EQ(c.peak_density, f.peak_density);
    EXPECT_DOUBLE_EQ(c.hold_s, f.duration_s);
    EXPECT_EQ(c.start_us, static_cast<TimeUs>(std::llround(f.start_s * 1e6)));
  }
  const explore::ExploreMission v =
      explore::parseExploreMission(runMissionYaml(base, plan, *vio), "/nowhere/mission.yaml");
  ASSERT_EQ(v.sim.emulated_streams.size(), 1u);
  EXPECT_EQ(v.sim.emulated_streams[0].name, "vio");
  EXPECT_EQ(v.sim.resiliency.streams.size(), 1u);
  EXPECT_EQ(v.sim.environment.dust_clouds.size(), 1u);
  EXPECT_TRUE(v.sim.environment.sensor_faults.empty()) << "no LIO, no crash of it";
}

TEST(CampaignPlan, CommandsAreOneShellLineWithQuotedPathsAndThePlanReadsBack) {
  const CampaignPlan plan = handMadePlan();
  EXPECT_EQ(commandLine(runArgv(plan, plan.runs[0])),
            "/opt/hero/bin/hero explore "
            "/tmp/unit_campaign/runs/mine_entrance_short_s3_hero/mission.yaml --out "
            "/tmp/unit_campaign/runs/mine_entrance_short_s3_hero --quiet --seed 3");
  EXPECT_EQ(commandLine({"a b", "it's", "plain"}), "'a b' 'it'\\''s' plain");
  const CampaignPlan back = parsePlanJson(planJson(plan), "plan.json");
  ASSERT_EQ(back.runs.size(), plan.runs.size());
  EXPECT_EQ(planJson(back), planJson(plan));
}

// --- the report, on hand-made run folders -------------------------------------------------

std::string stateCsv(const std::vector<std::array<double, 10>>& rows) {
  std::string s =
      "t_s,x_true,y_true,z_true,x_est,y_est,z_est,yaw_true,yaw_est,est_valid,q_p,q_gpz,q_vxy,"
      "q_vz,q_att,selected,best_service,action,dust,on_floor,control_mode\n";
  for (const auto& r : rows) {
    char line[256];
    std::snprintf(
        line, sizeof line,
        "%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,1,%d,1,1,1,1,vio,Global,,0.000,0,Position\n",
        r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], static_cast<int>(r[9]));
    s += line;
  }
  return s;
}

nlohmann::json summary(const std::string& status) {
  return {{"tree_status", status},
          {"crashed", false},
          {"landed", true},
          {"sim_time_s", 40.0},
          {"takeoffs", 2},
          {"max_position_error_m", 5.1},
          {"touchdowns",
           {{{"t_s", 20.1}, {"vertical_speed_m_s", 0.31}, {"p_world", {0, 0, 0}}},
            {{"t_s", 38.0}, {"vertical_speed_m_s", 0.29}, {"p_world", {0, 0, 0}}}}},
          {"actions",
           {{{"action", "Takeoff"},
             {"name", "Takeoff"},
             {"start_s", 5.0},
             {"end_s", 8.0},
             {"status", "SUCCESS"}},
            {{"action", "ExploreGlobal"},
             {"name", "ExploreGlobal"},
             {"start_s", 8.0},
             {"end_s", 16.0},
             {"status", "IDLE"}},
            {{"action", "AttitudeLand"},
             {"name", "AttitudeLand"},
             {"start_s", 16.0},
             {"end_s", 20.0},
             {"status", "SUCCESS"}},
            {{"action", "Takeoff"},
             {"name", "Takeoff"},
             {"start_s", 25.0},
             {"end_s", 28.0},
             {"status", "SUCCESS"}},
            {{"action", "ExploreGlobal"},
             {"name", "ExploreGlobal"},
             {"start_s", 28.0},
             {"end_s", 33.0},
             {"status", "SUCCESS"}},
            {{"action", "AttitudeLand"},
             {"name", "LandAtHome"},
             {"start_s", 34.0},
             {"end_s", 38.0},
             {"status", "SUCCESS"}}}}};
}

// A run that loses its position at 16 s (the VIO fails at 16.2 s), lands, and gets it back in a
// new frame at 24 s: shifted by (5, 1, 0) and turned by 0.3 rad against the truth.
RunFiles brokenFrameRun() {
  std::vector<std::array<double, 10>> rows;
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    const Eigen::Vector3d p_true(0.05 * t, 0.5, 1.0);
    Eigen::Vector3d p_est = p_true + Eigen::Vector3d(0.1, 0.0, 0.0);  // 0.1 m off in frame 0
    double yaw_est = 0.0;
    int good = t < 16.0 ? 1 : 0;
    if (t >= 24.0) {
      good = 1;
      const double a = 0.3;
      const Eigen::Vector3d d = p_true - Eigen::Vector3d(1.2, 0.5, 1.0);
      // The estimate of the new frame, 0.05 m off along x after 30 s of it.
      p_est = Eigen::Vector3d(5, 1, 0) + Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitZ()) *
                                             (d + Eigen::Vector3d(0.05 * (t - 24.0) / 16.0, 0, 0));
      yaw_est = -a;
    }
    rows.push_back({t, p_true.x(), p_true.y(), p_true.z(), p_est.x(), p_est.y(), p_est.z(), 0.0,
                    yaw_est, static_cast<double>(good)});
  }
  rows.back()[1] = 3.0;  // the vehicle ends 3 m along x and 4 m along y from its start (0, 0.5)
  rows.back()[2] = 4.5;
  rows.back()[9] = 0.0;
  RunFiles f;
  f.summary_json = summary("SUCCESS").dump();
  f.state_csv = stateCsv(rows);
  f.events_csv =
      "t_s,kind,subject,from,to,reason\n"
      "3.000,transition,vio,Probation,Healthy,\"checks passed, all of them\"\n"
      "16.200,transition,vio,Healthy,Failed,\"rate: gap\"\n"
      "16.200,bt,AttitudeLand,IDLE,RUNNING,\"AttitudeLand a/b\"\n";
  f.frame_break_s = {24.2};  // the counter trails the return of the position by two rows
  return f;
}

// A mine-wide darkness from 15 s for 5 s at 5 % of the light: the VIO and the flow lose tracking,
// the LIO does not care.
DrawnFault mineWideDarkness() {
  DrawnFault dark;
  dark.kind = FaultKind::Darkness;
  dark.name = "campaign_darkness_2";
  dark.start_s = 15.0;
  dark.duration_s = 5.0;
  dark.scale = 0.05;
  return dark;
}

TEST(CampaignReport, OutcomesOfAHandMadeRun) {
  CampaignPlan plan =
      handMadePlan(with("probability: 0.5\n    streams", "probability: 0.0\n    streams"));
  PlannedRun run = plan.runs[0];
  // A mine-wide darkness from 15 s for 5 s: the VIO and the flow can see it, the LIO cannot.
  const DrawnFault dark = mineWideDarkness();
  // A dust cloud the vehicle never meets.
  DrawnFault dust;
  dust.kind = FaultKind::DustCloud;
  dust.name = "campaign_dust_cloud_0";
  dust.mine_wide = false;
  dust.center_m = {100.0, 0.0, 0.0};
  dust.radius_m = 5.0;
  dust.start_s = 10.0;
  dust.duration_s = 10.0;
  dust.peak_density = 0.9;
  // A mild featureless stretch everywhere: more drift, no loss of tracking expected.
  DrawnFault plain;
  plain.kind = FaultKind::Featureless;
  plain.name = "campaign_featureless_3";
  plain.start_s = 5.0;
  plain.duration_s = 30.0;
  plain.scale = 0.3;
  run.faults = {dust, dark, plain};
  run.applied = {true, true, true};
  const RunOutcome o = evaluateRun(brokenFrameRun(), plan, run, "hand-made");
  EXPECT_EQ(o.tree_status, "SUCCESS");
  EXPECT_TRUE(o.mission_complete);
  EXPECT_TRUE(o.landed_safely);
  ASSERT_EQ(o.failsafe_landings.size(), 1u) << "LandAtHome is the mission's own landing";
  EXPECT_EQ(o.failsafe_landings[0].action, "AttitudeLand");
  EXPECT_DOUBLE_EQ(*o.failsafe_landings[0].touchdown_vertical_speed_m_s, 0.31);
  EXPECT_TRUE(o.resumed_global);
  EXPECT_TRUE(o.recovered_global);
  EXPECT_NEAR(o.home_distance_m, 5.0, 1e-9);
  // Frame 0 is 0.1 m off; the new frame, aligned by its first Good sample (24.0 s, before the
  // counter went up), drifts 0.05 m. Against the mission frame it would be metres off.
  EXPECT_EQ(o.frame_breaks, 1);
  EXPECT_NEAR(o.max_good_position_error_m, 0.1, 2e-3);
  EXPECT_DOUBLE_EQ(o.summary_max_position_error_m, 5.1);
  ASSERT_EQ(o.stream_failures.size(), 1u);
  ASSERT_EQ(o.detections.size(), 3u);
  EXPECT_TRUE(o.detections[2].affected.empty());
  EXPECT_FALSE(o.detections[2].detected_s) << "the VIO failure at 16.2 s is not this one's";
  EXPECT_FALSE(o.detections[0].onset_s) << "never inside the dust cloud";
  // Darkness at 5 % of the light: the visual streams lose tracking, the LIO does not care. The
  // flow had not come up yet (no transition), so only the VIO can detect it.
  EXPECT_EQ(o.detections[1].affected, (std::vector<std::string>{"vio", "flow"}));
  EXPECT_EQ(o.detections[1].up_at_onset, (std::vector<std::string>{"vio"}));
  EXPECT_EQ(o.detections[1].down_at_onset, (std::vector<std::string>{"flow"}));
  EXPECT_DOUBLE_EQ(*o.detections[1].onset_s, 15.0);
  EXPECT_DOUBLE_EQ(*o.detections[1].detected_s, 16.2);
  EXPECT_EQ(o.detections[1].detected_by, "vio");

  // Without the frame break the same rows are metres off while Good.
  RunFiles unbroken = brokenFrameRun();
  unbroken.frame_break_s.clear();
  EXPECT_GT(evaluateRun(unbroken, plan, run, "hand-made").max_good_position_error_m, 3.0);
}

TEST(CampaignReport, AFailsafeLandingsTouchdownIsItsHardestContact) {
  // Touched down at 0.31 m/s sliding, hopped off a bump in the spin-down, hit again at 1.07 m/s.
  const CampaignPlan plan = handMadePlan();
  RunFiles files = brokenFrameRun();
  nlohmann::json s = nlohmann::json::parse(files.summary_json);
  s["touchdowns"].insert(
      s["touchdowns"].begin() + 1,
      nlohmann::json{{"t_s", 20.4}, {"vertical_speed_m_s", 1.07}, {"p_world", {0, 0, 0}}});
  files.summary_json = s.dump();
  const RunOutcome o = evaluateRun(files, plan, plan.runs[0], "hop");
  ASSERT_EQ(o.failsafe_landings.size(), 1u);
  EXPECT_DOUBLE_EQ(*o.failsafe_landings[0].touchdown_vertical_speed_m_s, 1.07);
}

TEST(CampaignReport, AFaultIsUnrecoverableWhenEveryStreamOfTheStackIsBlindTogetherTooLong) {
  CampaignPlan plan =
      handMadePlan(with("probability: 0.5\n    streams", "probability: 0.0\n    streams"));
  // Mine-wide darkness 15-20 s blinds the VIO and the flow; the LIO still sees: recoverable.
  const DrawnFault dark = mineWideDarkness();
  PlannedRun hero = plan.runs[0];
  ASSERT_EQ(plan.spec.stacks.at(hero.stack).name, "hero");
  hero.faults = {dark};
  hero.applied = {true};
  RunOutcome o = evaluateRun(brokenFrameRun(), plan, hero, "dark");
  EXPECT_TRUE(o.recoverable) << o.unrecoverable_because;
  // The LIO's process dies at 17 s and is back at 20 s: 17-20 s nothing sees, longer than HeRO
  // may dead-reckon.
  DrawnFault crash;
  crash.kind = FaultKind::StreamCrash;
  crash.name = "campaign_stream_crash_1";
  crash.stream = "lio";
  crash.start_s = 17.0;
  crash.duration_s = 3.0;
  hero.faults = {crash, dark};
  hero.applied = {true, true};
  o = evaluateRun(brokenFrameRun(), plan, hero, "dark and a crash");
  EXPECT_FALSE(o.recoverable);
  EXPECT_THAT(o.unrecoverable_because, HasSubstr("blind at once for 3.0 s (17.0-20.0 s)"));
  // Overlapping by 1 s only (the darkness ends at 18 s): within the limit.
  hero.faults[1].duration_s = 3.0;
  EXPECT_TRUE(evaluateRun(brokenFrameRun(), plan, hero, "short overlap").recoverable);
  // Two darknesses back to back (15-17.6 s, 17.6-20 s) and a LIO crash across their seam
  // (16.9-18.3 s): 1.4 s blind together, although each darkness overlaps the crash by 0.7 s only.
  DrawnFault first = dark, second = dark;
  first.duration_s = 2.6;
  second.name = "campaign_darkness_4";
  second.start_s = 17.6;
  second.duration_s = 2.4;
  DrawnFault seam = crash;
  seam.start_s = 16.9;
  seam.duration_s = 1.4;
  hero.faults = {first, seam, second};
  hero.applied = {true, true, true};
  const RunOutcome seamed = evaluateRun(brokenFrameRun(), plan, hero, "seam");
  EXPECT_FALSE(seamed.recoverable);
  EXPECT_THAT(seamed.unrecoverable_because, HasSubstr("for 1.4 s (16.9-18.3 s)"));
  // The VIO alone is blind in the darkness: for that stack nothing tracks for 5 s.
  PlannedRun vio = plan.runs[1];
  ASSERT_EQ(plan.spec.stacks.at(vio.stack).name, "vio_only");
  vio.faults = {dark};
  vio.applied = {true};
  EXPECT_FALSE(evaluateRun(brokenFrameRun(), plan, vio, "vio dark").recoverable);
  // The report counts the recoverable fail-safe runs and lists the others with the reason.
  Outcomes outcomes(plan.runs.size());
  outcomes[0] = o;
  outcomes[1] = evaluateRun(brokenFrameRun(), plan, vio, "vio dark");
  const nlohmann::json j = nlohmann::json::parse(campaignJson(plan, outcomes));
  EXPECT_EQ(j["stacks"][0]["figures"]["failsafe_runs_recoverable"], 0);
  EXPECT_EQ(j["stacks"][1]["figures"]["failsafe_runs_recoverable"], 0);
  // The hero run of a seed whose only fault is the darkness: recoverable, and it recovered.
  plan.runs[0].faults = {dark};
  plan.runs[0].applied = {true};
  outcomes[0] = evaluateRun(brokenFrameRun(), plan, plan.runs[0], "dark only");
  const nlohmann::json k = nlohmann::json::parse(campaignJson(plan, outcomes));
  EXPECT_EQ(k["stacks"][0]["figures"]["failsafe_runs_recoverable"], 1);
  EXPECT_EQ(k["stacks"][0]["figures"]["failsafe_runs_recoverable_recovered"], 1);
  const std::string md = campaignMarkdown(plan, outcomes, std::nullopt);
  EXPECT_THAT(md, HasSubstr("recoverable fault: recovered Global and finished | 1 / 1 (100 %) |"));
  EXPECT_THAT(md, HasSubstr("## Unrecoverable faults"));
  EXPECT_THAT(md, HasSubstr("- `" + plan.runs[1].id + "`: every stream of the stack blind"));
}

TEST(CampaignReport, AnOutageOfEveryImuHerosVoteReadsBlindsTheFlowToo) {
  CampaignPlan plan =
      handMadePlan(with("probability: 0.5\n    streams", "probability: 0.0\n    streams"));
  MissionInfo& m = plan.missions.at(0);
  m.hero_imus = {"hero_a", "hero_b"};
  m.streams.at(0).imu = "hero_a";
  m.streams.at(1).imu = "hero_b";
  DrawnFault outage;
  outage.kind = FaultKind::ImuOutage;
  outage.name = "campaign_imu_outage_7";
  outage.sensor = "imu";
  outage.start_s = 17.0;
  outage.duration_s = 3.0;
  outage.imus = {"hero_a"};
  PlannedRun hero = plan.runs[0];
  ASSERT_EQ(plan.spec.stacks.at(hero.stack).name, "hero");
  hero.faults = {outage};
  hero.applied = {true};
  // One IMU stops: the VIO on it is blind, the LIO on the other and the flow are not.
  RunOutcome o = evaluateRun(brokenFrameRun(), plan, hero, "one imu");
  ASSERT_EQ(o.detections.size(), 1u);
  EXPECT_EQ(o.detections[0].affected, (std::vector<std::string>{"vio"}));
  EXPECT_TRUE(o.recoverable) << o.unrecoverable_because;
  // Both stop: HeRO has no attitude, so the flow's velocity cannot be integrated either.
  hero.faults[0].imus = {"hero_a", "hero_b"};
  o = evaluateRun(brokenFrameRun(), plan, hero, "both imus");
  EXPECT_EQ(o.detections[0].affected, (std::vector<std::string>{"vio", "lio", "flow"}));
  EXPECT_FALSE(o.recoverable);
  EXPECT_THAT(o.unrecoverable_because, HasSubstr("for 3.0 s (17.0-20.0 s)"));
  // The same for the flow alone; with one IMU left it still flies.
  plan.spec.stacks.push_back({"flow_only", {"flow"}, 0});
  PlannedRun flow = hero;
  flow.stack = plan.spec.stacks.size() - 1;
  EXPECT_FALSE(evaluateRun(brokenFrameRun(), plan, flow, "flow, both imus").recoverable);
  flow.faults[0].imus = {"hero_b"};
  EXPECT_TRUE(evaluateRun(brokenFrameRun(), plan, flow, "flow, one imu").recoverable);
}

TEST(CampaignReport, FiguresPerStackFalseAlarmsAndADeterministicJson) {
  const CampaignPlan plan = handMadePlan();
  Outcomes outcomes(plan.runs.size());
  std::size_t fault_free = plan.runs.size();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (plan.runs[i].faults.empty() && fault_free == plan.runs.size()) fault_free = i;
  }
  ASSERT_LT(fault_free, plan.runs.size());
  // The fault-free seed's HeRO run had a stream failure and a fail-safe landing: false alarms.
  outcomes[fault_free] = evaluateRun(brokenFrameRun(), plan, plan.runs[fault_free], "a");
  outcomes[fault_free + 1] = evaluateRun(brokenFrameRun(), plan, plan.runs[fault_free + 1], "b");
  const std::string json_text = campaignJson(plan, outcomes);
  EXPECT_EQ(json_text, campaignJson(plan, outcomes));
  EXPECT_THAT(json_text, Not(HasSubstr("/tmp/unit_campaign"))) << "no paths in campaign.json";
  const nlohmann::json j = nlohmann::json::parse(json_text);
  EXPECT_EQ(j["runs_planned"], 80);
  EXPECT_EQ(j["runs_finished"], 2);
  EXPECT_FALSE(j["complete"]);
  const nlohmann::json& hero = j["stacks"][0]["figures"];
  EXPECT_EQ(hero["finished"], 1);
  EXPECT_EQ(hero["fault_free_runs"], 1);
  EXPECT_EQ(hero["false_alarm_runs"], 1);
  EXPECT_EQ(hero["false_alarm_stream_failures"], 1);
  EXPECT_EQ(hero["false_alarm_failsafe_landings"], 1);
  EXPECT_EQ(hero["recovered_global"], 1);
  EXPECT_EQ(hero["success_farther_than_2m_from_home"], 1);
  EXPECT_EQ(hero["success_with_good_position_off_by_more_than_1m"], 0);
  EXPECT_DOUBLE_EQ(hero["failsafe_touchdown_vertical_speed_m_s"]["max"].get<double>(), 0.31);
  EXPECT_EQ(j["seeds"].size(), 40u);
  EXPECT_EQ(j["seeds"][0]["runs"]["vio_only"], "mine_entrance_short_s3_vio_only");
  const std::string md = campaignMarkdown(plan, outcomes, WallTime{12.5, 2, 2, true});
  EXPECT_THAT(md, HasSubstr("2 of 80 runs finished: **INCOMPLETE**"));
  EXPECT_THAT(md, HasSubstr("Wall time 12.5 s with -j 2"));
  EXPECT_THAT(md, HasSubstr("| SUCCESS > 2 m from home | 1 | 1 |"));
}

TEST(CampaignReport, RunFoldersAreFinishedWhenTheMapIsWrittenAndFrameBreaksComeFromTheLcmLog) {
  const fs::path dir = fs::temp_directory_path() / "hero_test_campaign_folder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const RunFiles made = brokenFrameRun();
  std::ofstream(dir / "summary.json") << made.summary_json;
  std::ofstream(dir / "state.csv") << made.state_csv;
  std::ofstream(dir / "events.csv") << made.events_csv;
  {
    lcm::LogFile log((dir / "run.lcmlog").string(), "w");
    ASSERT_TRUE(log.good());
    const std::int64_t counts[] = {0, 0, 1, 1, 1, 2};
    for (int i = 0; i < 6; ++i) {
      hero_lcm::hero_state_t s{};
      s.utime = 1000 * i;
      s.frame_breaks = counts[i];
      s.num_streams = 0;
      std::vector<std::uint8_t> buf(static_cast<std::size_t>(s.getEncodedSize()));
      s.encode(buf.data(), 0, static_cast<int>(buf.size()));
      lcm::LogEvent e{};
      e.eventnum = i;
      e.timestamp = 500'000 * i;
      e.channel = i == 3 ? "HERO_IMU" : "HERO_STATE";
      e.datalen = static_cast<std::int32_t>(buf.size());
      e.data = buf.data();
      ASSERT_EQ(log.writeEvent(&e), 0);
    }
  }
  EXPECT_EQ(frameBreakTimes((dir / "run.lcmlog").string()), (std::vector<double>{1.0, 2.5}));
  EXPECT_FALSE(readRunFolder(dir.string())) << "no map.bt yet: the run is still being written";
  std::ofstream(dir / "map.bt") << "map";
  const std::optional<RunFiles> files = readRunFolder(dir.string());
  ASSERT_TRUE(files);
  EXPECT_EQ(files->state_csv, made.state_csv);
  EXPECT_EQ(files->frame_break_s.size(), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hero::campaign
