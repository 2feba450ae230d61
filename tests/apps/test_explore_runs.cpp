// hero explore end to end: the mission tree flies the simulated vehicle on the real mobility
// services, with emulated odometry and the resiliency logic in the loop. One run per test (each
// test is its own process under ctest), every figure of that run asserted in it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "apps/explore/explore_mission.hpp"
#include "apps/explore/explore_runner.hpp"
#include "apps/fly/fly_mission.hpp"

namespace hero::explore {
namespace {

const std::string kDir = std::string(HERO_SOURCE_DIR) + "/missions/explore";

const sim::MineWorld& mineEntrance() {
  static const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_SOURCE_DIR) + "/missions/worlds/mine_entrance.yaml");
  return world;
}

std::vector<const ActionSpan*> spansOf(const ExploreResult& r, const std::string& action) {
  std::vector<const ActionSpan*> out;
  for (const ActionSpan& a : r.actions) {
    if (a.action == action) out.push_back(&a);
  }
  return out;
}

// The first row at or after t_s where the best service is not Global while airborne.
std::optional<double> firstGlobalLossAfter(const ExploreResult& r, double t_s) {
  for (const ExploreRow& row : r.rows) {
    if (row.t_s >= t_s && !row.on_floor && row.best_service != "Global") return row.t_s;
  }
  return std::nullopt;
}

// The distance between the last touchdown and where the vehicle started (world frame, m).
double lastTouchdownFromStart(const ExploreMission& m, const ExploreResult& r) {
  const sim::Touchdown& t = r.touchdowns.back();
  return std::hypot(t.p_world.x() - m.sim.start_x_m, t.p_world.y() - m.sim.start_y_m);
}

// The run of `m` to its end, checked to have ended on the floor without a crash.
ExploreResult flownWithoutACrash(const ExploreMission& m) {
  ExploreRun run(m, mineEntrance());
  run.runToEnd();
  ExploreResult r = run.result();
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  return r;
}

// Clean air: explore until the budget says home, fly home, land there; the tree ends in SUCCESS.
TEST(ExploreCalm, ExploresTheAditFliesHomeAndLandsThere) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_calm.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  EXPECT_EQ(r.takeoffs, 1);
  EXPECT_EQ(r.recoveries, 0);
  EXPECT_EQ(r.tree_reinit_requests, 0);
  // Explored for about the budget (120 s less the flight home and the reserve), on its own.
  ASSERT_EQ(spansOf(r, "ExploreGlobal").size(), 1u);
  EXPECT_GT(r.action_seconds.at("ExploreGlobal"), 60.0);
  EXPECT_EQ(spansOf(r, "ExploreGlobal")[0]->status, "SUCCESS");
  EXPECT_GE(r.stack.decisions, 2u);
  EXPECT_GT(r.max_distance_from_start_m, 20.0);
  // The map: a good part of the adit, and what it calls free is free.
  EXPECT_GT(r.map_free_m3, 1000.0);
  EXPECT_GT(r.map_free_true_fraction, 0.85);
  EXPECT_LT(r.max_position_error_m, 0.6);
  // Home is where it took off: the landing there is gentle.
  ASSERT_FALSE(r.touchdowns.empty());
  EXPECT_LT(lastTouchdownFromStart(m, r), 1.5);
  EXPECT_LT(r.touchdowns.back().vertical_speed_m_s, 0.5);
}

// A blast fills the adit with dust: VIO (the only position source) is lost, the tree dead-reckons
// on Local with a re-init request, lands 3 s after losing Global, recovers on the floor, takes off
// again and resumes exploring on the map it kept.
TEST(ExploreDust, LandsThreeSecondsAfterLosingGlobalRecoversAndResumesOnTheKeptMap) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_dust.yaml");
  ExploreRun run(m, mineEntrance());
  // To the first touchdown after the blast (it starts at 30 s), then to the second take-off.
  while (!run.finished() && !(run.now() > 31'000'000 && run.truth().on_floor)) {
    run.advance(100'000);
  }
  const std::size_t free_at_landing = run.stack().map().counts().free_voxels;
  while (!run.finished() && run.runningAction() != "Takeoff") run.advance(100'000);
  const std::size_t free_at_relaunch = run.stack().map().counts().free_voxels;
  run.runToEnd();
  const ExploreResult r = run.result();

  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  // Global is lost in the blast; Local takes over at once (the next tick) with a re-init request.
  const std::optional<double> loss = firstGlobalLossAfter(r, 30.0);
  ASSERT_TRUE(loss.has_value());
  const auto local = spansOf(r, "WallFollow");
  ASSERT_FALSE(local.empty());
  EXPECT_NEAR(local[0]->start_s, *loss, 0.15);
  // The attitude landing starts 3 s after Global was lost (one tick of 0.1 s, rows every 20 ms).
  const auto landings = spansOf(r, "AttitudeLand");
  ASSERT_GE(landings.size(), 2u);  // the fail-safe landing, then the one at home
  EXPECT_NEAR(landings[0]->start_s - *loss, 3.0, 0.15);
  EXPECT_EQ(landings[0]->status, "SUCCESS");
  // On the floor: one recovery, a second re-init request, the dust let settle, Global held.
  EXPECT_EQ(r.recoveries, 1);
  EXPECT_EQ(r.tree_reinit_requests, 2);
  ASSERT_EQ(spansOf(r, "Sleep").size(), 1u);
  EXPECT_NEAR(spansOf(r, "Sleep")[0]->end_s - spansOf(r, "Sleep")[0]->start_s, 10.0, 0.15);
  EXPECT_EQ(r.takeoffs, 2);
  // Dead reckoning on the flow's velocity held the position while VIO was lost and the vehicle
  // stood on the floor, so the re-initialised VIO, anchored there, agrees with the kept map (the
  // IMU-only dead reckoning drifted about 7 m in those 20 s).
  EXPECT_LT(r.max_position_error_m, 0.6);
  // Resumed with the map and frontiers kept, and explored further on it (about 10 % more free
  // space in the 21 s of the second sortie).
  EXPECT_GE(free_at_relaunch, free_at_landing);
  EXPECT_GT(r.map_free_voxels, free_at_relaunch + free_at_relaunch / 20);
  const auto explores = spansOf(r, "ExploreGlobal");
  ASSERT_EQ(explores.size(), 2u);
  EXPECT_GT(explores[1]->end_s - explores[1]->start_s, 15.0);
  EXPECT_EQ(explores[1]->status, "SUCCESS");
  ASSERT_FALSE(r.touchdowns.empty());
  EXPECT_LT(lastTouchdownFromStart(m, r), 2.0);
}

// Blast after blast: every sortie ends in a fail-safe landing; after max_recoveries (3) the tree
// lands for good and fails, and never takes off a fifth time.
// The lamps fail mine-wide for 40 s (missions/explore/mine_entrance_darkness.yaml): the VIO and
// the flow go blind together, only the IMU is left, and the tree lands on attitude at once. On the
// floor the estimate stays where it landed (motors stopped: zero-velocity updates, no dead
// reckoning away). The blind descent broke the position frame: when the light is back the vehicle
// takes off on a new map, cannot know where home is, lands where it is and reports FAILURE — never
// SUCCESS away from home.
TEST(ExploreDarkness, LandsAtOnceStaysPutAndNeverCallsAnywhereHome) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_darkness.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  EXPECT_EQ(r.tree_status, "FAILURE");
  EXPECT_EQ(r.frame_breaks, 1u);
  ASSERT_FALSE(r.actions.empty());
  EXPECT_EQ(r.actions.back().name, "LandAwayFromHome");
  EXPECT_TRUE(spansOf(r, "ReturnHome").size() >= 3u) << "three attempts";
  for (const sim::Touchdown& t : r.touchdowns) EXPECT_LT(t.vertical_speed_m_s, 0.5);
  // The fail-safe landing began within half a second of the lamps going out (30 s).
  const auto landings = spansOf(r, "AttitudeLand");
  ASSERT_GE(landings.size(), 2u);
  EXPECT_NEAR(landings[0]->start_s, 30.0, 0.5);
  // On the floor in the dark, the estimate did not move.
  std::optional<Eigen::Vector3d> landed_at;
  double moved = 0.0;
  for (const ExploreRow& row : r.rows) {
    if (row.t_s < landings[0]->end_s + 1.0 || row.t_s > 70.0 || !row.on_floor) continue;
    if (!landed_at) landed_at = row.p_est;
    moved = std::max(moved, (row.p_est - *landed_at).norm());
  }
  ASSERT_TRUE(landed_at.has_value());
  EXPECT_LT(moved, 0.05);
}

// The first events.csv row of `kind` about `subject` at or after t_s: its time, or none. `subject`
// may go on with the from and to columns ("vio,Healthy,Failed").
std::optional<double> firstEvent(const ExploreResult& r, const std::string& kind,
                                 const std::string& subject, double t_s = 0.0) {
  for (const std::string& row : r.event_log) {
    const std::size_t c1 = row.find(',');
    const double t = std::stod(row.substr(0, c1));
    if (t >= t_s &&
        row.compare(c1 + 1, kind.size() + subject.size() + 2, kind + "," + subject + ",") == 0)
      return t;
  }
  return std::nullopt;
}

TEST(ExploreImuOutage, ASpareImuCarriesOnAndTheAutopilotLandsFromCruiseWhenAllAreLost) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_imu_outage.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  // hero_a dies at 25 s: HeRO integrates hero_b at once, follows the LIO, and keeps exploring.
  const auto switched = firstEvent(r, "imu_switch", "hero_b");
  ASSERT_TRUE(switched.has_value());
  EXPECT_NEAR(*switched, 25.0, 0.1);
  for (const ExploreRow& row : r.rows) {
    if (row.t_s > 25.0 && row.t_s < 44.9) {
      ASSERT_TRUE(row.quality.att) << row.t_s;
      ASSERT_EQ(row.best_service, "Global") << row.t_s;
    }
  }
  const auto explore = spansOf(r, "ExploreGlobal");
  ASSERT_FALSE(explore.empty());
  EXPECT_GT(explore[0]->end_s, 44.9) << "exploring on through the first outage";
  // hero_b out at 45 s too: no IMU left, the tree lands open loop from cruise, on the autopilot.
  const auto open_loop = spansOf(r, "OpenLoopLand");
  ASSERT_EQ(open_loop.size(), 1u);
  EXPECT_NEAR(open_loop[0]->start_s, 45.0, 0.3);
  EXPECT_EQ(open_loop[0]->status, "SUCCESS");
  ASSERT_FALSE(r.touchdowns.empty());
  for (const sim::Touchdown& t : r.touchdowns) EXPECT_LT(t.vertical_speed_m_s, 0.5);
  // After 20 s untracked the frame broke: no "home" in the new frame, so no SUCCESS.
  EXPECT_EQ(r.frame_breaks, 1u);
  EXPECT_NE(r.tree_status, "SUCCESS");
  EXPECT_LT(r.max_position_error_m, 1.0) << "Good positions, each frame measured in itself";
}

TEST(ExploreDenseDust, AllButTheFlowBlindedLandsOnAttitudeKeepsTheFrameAndFinishesAtHome) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_dense_dust.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  // The VIO and the LIO both fail within 2 s of the blast (60 s); Global is lost.
  const auto vio_failed = firstEvent(r, "transition", "vio,Healthy,Failed", 59.0);
  const auto lio_failed = firstEvent(r, "transition", "lio,Healthy,Failed", 59.0);
  ASSERT_TRUE(vio_failed && lio_failed);
  EXPECT_LT(std::max(*vio_failed, *lio_failed), 63.0);
  const auto lost = firstGlobalLossAfter(r, 59.0);
  ASSERT_TRUE(lost.has_value());
  // The fail-safe landing on attitude, soft; one recovery; back in the air on Global.
  const auto landings = spansOf(r, "AttitudeLand");
  ASSERT_GE(landings.size(), 2u);
  EXPECT_NEAR(landings[0]->start_s, *lost + 3.0, 0.5);
  EXPECT_EQ(r.recoveries, 1);
  EXPECT_EQ(r.takeoffs, 2);
  for (const sim::Touchdown& t : r.touchdowns) EXPECT_LT(t.vertical_speed_m_s, 0.5);
  // The flow tracked the motion all along: no frame break, the map and home kept.
  EXPECT_EQ(r.frame_breaks, 0u);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  EXPECT_LT(lastTouchdownFromStart(m, r), 2.0);
  EXPECT_LT(r.max_position_error_m, 1.5);
}

TEST(ExploreFeatureless, TwoStreamsLostInAShotcreteStretchTheLioCarriesGlobalThrough) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_featureless.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  const auto vio_failed = firstEvent(r, "transition", "vio,Healthy,Failed");
  const auto flow_failed = firstEvent(r, "transition", "flow,Healthy,Failed");
  ASSERT_TRUE(vio_failed && flow_failed);
  EXPECT_LT(std::abs(*vio_failed - *flow_failed), 1.0) << "together, entering the stretch";
  ASSERT_TRUE(firstEvent(r, "switch", "lio").has_value());
  // Global never dropped in the air: no fail-safe landing, one landing, at home.
  for (const ExploreRow& row : r.rows) {
    if (!row.on_floor && row.t_s > 15.0 && row.action == "ExploreGlobal") {
      ASSERT_EQ(row.best_service, "Global") << row.t_s;
    }
  }
  EXPECT_TRUE(spansOf(r, "WallFollow").empty());
  ASSERT_EQ(r.touchdowns.size(), 1u);
  EXPECT_LT(r.touchdowns[0].vertical_speed_m_s, 0.5);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  EXPECT_LT(lastTouchdownFromStart(m, r), 1.0);
  EXPECT_LT(r.max_position_error_m, 0.5);
}

TEST(ExploreRepeatedDust, RetriesAreBoundedAndTheTreeLandsForGood) {
  std::string text = fly::readMissionFile(kDir + "/mine_entrance_dust.yaml");
  const std::string blast = "    - name: blast";
  const std::size_t at = text.find(blast);
  ASSERT_NE(at, std::string::npos);
  text = text.substr(0, at);
  // A budget that outlasts the four sorties (it counts from the first exploration, floor time too).
  const std::string budget = "exploration: {max_duration_s: 90";
  ASSERT_NE(text.find(budget), std::string::npos);
  text.replace(text.find(budget), budget.size(), "exploration: {max_duration_s: 1000");
  for (int k = 0; k < 4; ++k) {
    text += "    - {name: blast" + std::to_string(k) + ", start_s: " + std::to_string(30 + 45 * k) +
            ", rise_s: 2, hold_s: 10, settle_s: 4, peak_density: 0.6}\n";
  }
  const ExploreResult r =
      flownWithoutACrash(parseExploreMission(text, kDir + "/repeated_dust.yaml"));
  EXPECT_EQ(r.tree_status, "FAILURE");
  EXPECT_EQ(r.recoveries, 3);
  EXPECT_EQ(r.takeoffs, 4);
  EXPECT_EQ(spansOf(r, "Sleep").size(), 3u);
  // Every sortie's fail-safe landing began about 3 s after Global was lost.
  const auto landings = spansOf(r, "AttitudeLand");
  ASSERT_EQ(landings.size(), 4u);
  for (std::size_t k = 0; k < landings.size(); ++k) {
    const std::optional<double> loss =
        firstGlobalLossAfter(r, 30.0 + 45.0 * static_cast<double>(k));
    ASSERT_TRUE(loss.has_value()) << k;
    EXPECT_NEAR(landings[k]->start_s - *loss, 3.0, 0.15) << k;
  }
}

// The larger mine (missions/worlds/deep_mine.yaml, three levels, about 1 km of drifts) in clean
// air: from the adit 20 m before the level-1 hub the 300 s budget takes the vehicle across the
// hub and up the ring's west crosscut towards l1_nw; it flies home and lands there.
TEST(ExploreDeepMine, ExploresTheLevelOneHubAndTheRingFliesHomeAndLandsThere) {
  const ExploreMission m = loadExploreMission(kDir + "/deep_mine_calm.yaml");
  const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_SOURCE_DIR) + "/missions/worlds/deep_mine.yaml");
  ExploreRun run(m, world);
  run.runToEnd();
  const ExploreResult r = run.result();
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  EXPECT_EQ(r.takeoffs, 1);
  EXPECT_EQ(r.recoveries, 0);
  EXPECT_EQ(r.frame_breaks, 0u);
  ASSERT_EQ(spansOf(r, "ExploreGlobal").size(), 1u);
  EXPECT_GT(r.action_seconds.at("ExploreGlobal"), 200.0);
  // Past the hub (20 m in) and 50 m up the west crosscut: 68 m from the start, 190 m flown, 4,460
  // m^3 mapped (seed 1).
  EXPECT_GT(r.max_distance_from_start_m, 50.0);
  EXPECT_GT(r.path_length_m, 120.0);
  EXPECT_GT(r.map_free_m3, 3000.0);
  EXPECT_GT(r.map_free_true_fraction, 0.85);
  EXPECT_LT(r.max_position_error_m, 1.0);
  ASSERT_FALSE(r.touchdowns.empty());
  const sim::Touchdown& t = r.touchdowns.back();
  EXPECT_LT(std::hypot(t.p_world.x() - m.sim.start_x_m, t.p_world.y() - m.sim.start_y_m), 1.5);
  EXPECT_LT(t.vertical_speed_m_s, 0.5);
}

}  // namespace
}  // namespace hero::explore

namespace hero::explore {
namespace {

// A tree that explores until the battery falls below 60 %, then flies home and lands there.
const char* kBatteryTree = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <WaitForQuality service="Global" hold_msec="5000" timeout_msec="60000"/>
      <Takeoff height_m="1.5"/>
      <ReactiveFallback name="ExploreUntilLow">
        <ScriptCondition name="BatteryLow" code="battery_fraction &lt; 0.6"/>
        <ExploreGlobal/>
      </ReactiveFallback>
      <ReturnHome/>
      <AttitudeLand name="LandAtHome"/>
    </Sequence>
  </BehaviorTree>
</root>
)";

}  // namespace

// The battery reaches the tree: with 3 Wh (about 68 s of hover) and an exploration budget that
// would last 200 s, the exploration is cut when the charge falls below 60 % (about 27 s after
// take-off), and the vehicle flies home and lands there with charge left.
TEST(ExploreBattery, ALowBatteryTurnsTheExplorationHome) {
  const std::filesystem::path tree =
      std::filesystem::temp_directory_path() / "hero_test_battery_tree.xml";
  std::ofstream(tree) << kBatteryTree;
  std::string text = fly::readMissionFile(kDir + "/mine_entrance_short.yaml");
  const std::string shipped_tree = "tree: ../../trees/mine_exploration.xml";
  const std::string budget = "exploration: {max_duration_s: 25";
  ASSERT_NE(text.find(shipped_tree), std::string::npos);
  ASSERT_NE(text.find(budget), std::string::npos);
  text.replace(text.find(shipped_tree), shipped_tree.size(), "tree: " + tree.string());
  text.replace(text.find(budget), budget.size(), "exploration: {max_duration_s: 200");
  text += "battery: {capacity_wh: 3}\n";
  const ExploreMission m = parseExploreMission(text, kDir + "/battery.yaml");
  const ExploreResult r = flownWithoutACrash(m);
  EXPECT_EQ(r.tree_status, "SUCCESS");
  const auto explore = spansOf(r, "ExploreGlobal");
  ASSERT_EQ(explore.size(), 1u);
  EXPECT_EQ(explore[0]->status, "IDLE") << "halted by the low battery, not finished";
  EXPECT_LT(explore[0]->end_s, 60.0);
  const auto home = spansOf(r, "ReturnHome");
  ASSERT_EQ(home.size(), 1u);
  EXPECT_EQ(home[0]->status, "SUCCESS");
  EXPECT_NEAR(home[0]->start_s, explore[0]->end_s, 0.11);
  EXPECT_LT(lastTouchdownFromStart(m, r), 2.0);
  EXPECT_GT(r.battery_fraction, 0.1) << "home with charge left";
  EXPECT_LT(r.battery_fraction, 0.6);
  std::printf("battery: exploration halted at %.1f s, home at %.1f s, %.3f left at %.1f s\n",
              explore[0]->end_s, home[0]->end_s, r.battery_fraction, r.sim_time_s);
}

}  // namespace hero::explore
