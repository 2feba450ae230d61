// The stack's control period, driven tick by tick: two pose streams at rest at 20 Hz, one control
// period every 5 ms, and small mission trees written to a temporary file.
#include <gtest/gtest.h>

#include <pcl/point_cloud.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimation/odometry_sample.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "estimation/sensor_checks/lidar_checks.hpp"
#include "executive/bt/tree.hpp"
#include "runtime/stack_step.hpp"
#include "tests/runtime/tree_file.hpp"

using namespace hero;
using hero::runtime::ActInputs;
using hero::runtime::Command;
using hero::runtime::StackConfig;
using hero::runtime::StackStep;

namespace {

constexpr TimeUs kControlUs = 5'000;
constexpr TimeUs kOdometryUs = 50'000;

StackConfig config(const std::optional<std::string>& tree_path) {
  StackConfig c;
  for (int i = 0; i < 2; ++i) {
    estimation::StreamConfig s;
    s.name = "s" + std::to_string(i);
    s.rank = i;
    s.reinit.probation_s = 1.0;
    c.resiliency.streams.push_back(s);
  }
  c.controller.nominal_dt_s = 1e-6 * static_cast<double>(kControlUs);
  if (tree_path) {
    runtime::MissionConfig mission;
    mission.tree_path = *tree_path;
    mission.tick_rate_hz = 10.0;
    c.mission = mission;
  }
  return c;
}

// Drives a StackStep: the streams' samples when due, then estimate() and act() every period.
struct Rig {
  explicit Rig(const std::optional<std::string>& tree_path) : stack(config(tree_path)) {}

  Command period(const controllers::ControlSetpoint* scripted = nullptr) {
    t += kControlUs;
    if (t % kOdometryUs == 0) {
      for (int i = 0; i < 2; ++i) {
        estimation::OdometrySample s;
        s.stamp_us = t;
        s.fields = estimation::kPosition | estimation::kAttitude;
        // At rest on the floor, with a millimetre of jitter.
        s.p_world = Eigen::Vector3d(1e-3 * std::sin(1e-5 * static_cast<double>(t) + i), 0.0, 0.0);
        stack.addOdometry(stack.streamIndex("s" + std::to_string(i)), s);
      }
    }
    const runtime::Estimate& estimate = stack.estimate(t);
    last_events.assign(estimate.events.begin(), estimate.events.end());
    last_requests.assign(estimate.reinit_requests.begin(), estimate.reinit_requests.end());
    ActInputs inputs;
    inputs.scripted = scripted;
    inputs.outside = outside;
    return stack.act(t, inputs);
  }
  // Periods until HeRO's estimate is valid with a Good position (scripted Idle meanwhile).
  void untilPositionGood() {
    const controllers::ControlSetpoint idle;
    for (int i = 0; i < 1000 && !(stack.state().valid && stack.state().quality.p); ++i) {
      period(&idle);
    }
    ASSERT_TRUE(stack.state().valid && stack.state().quality.p);
  }
  bool reported(const std::string& stream) const {
    for (const auto& r : last_requests) {
      if (r.stream == stream) return true;
    }
    return false;
  }

  StackStep stack;
  bt::domain::OutsideInputs outside;  // what the vehicle and the operator say, every period
  TimeUs t = 0;
  std::vector<estimation::ResiliencyEvent> last_events;
  std::vector<estimation::ReinitRequest> last_requests;
};

pcl::PointCloud<estimation::LidarPoint> wallAhead() {
  pcl::PointCloud<estimation::LidarPoint> cloud;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -5; j <= 5; ++j) {
      estimation::LidarPoint p;
      p.x = 3.0F;
      p.y = 0.1F * static_cast<float>(i);
      p.z = 0.1F * static_cast<float>(j);
      cloud.push_back(p);
    }
  }
  return cloud;
}

TEST(StackStep, TheTreeIsTickedInTheFirstPeriodAndThenAtItsRate) {
  Rig rig(hero::test::writeMainTree("rate", "<Hover/>"));
  std::vector<TimeUs> ticked_at;
  for (int i = 0; i < 200; ++i) {
    if (rig.period().ticked) ticked_at.push_back(rig.t);
  }
  // The cadence counts from t = 0: the first period (5 ms), then every 100 ms up to 1 s.
  ASSERT_EQ(ticked_at.size(), 11U);
  EXPECT_EQ(ticked_at[0], kControlUs);
  for (std::size_t k = 1; k < ticked_at.size(); ++k) {
    EXPECT_EQ(ticked_at[k], static_cast<TimeUs>(k) * 100'000) << k;
  }
  EXPECT_EQ(rig.stack.executive().ticks(), 11U);
  EXPECT_EQ(rig.stack.executive().treeStatus(), bt::NodeStatus::Running);
  EXPECT_FALSE(rig.stack.executive().treeEndUs());
}

TEST(StackStep, ATreesReinitRequestReachesTheLogicAndIsReportedByTheNextEstimateOnly) {
  Rig rig(hero::test::writeMainTree(
      "reinit", "<Sequence><RequestReinit streams=\"s1\"/><Hover/></Sequence>"));
  ASSERT_TRUE(rig.period().ticked);  // the tree asks here, after this period's estimate
  EXPECT_FALSE(rig.reported("s1"));
  EXPECT_EQ(rig.stack.executive().treeReinitRequests(), 1);
  rig.period();
  EXPECT_TRUE(rig.reported("s1"));
  bool logged = false;
  for (const auto& e : rig.last_events) logged = logged || e.stream == "s1";
  EXPECT_TRUE(logged) << "the logic's event of the tree's request";
  rig.period();
  EXPECT_FALSE(rig.reported("s1")) << "reported once";
}

TEST(StackStep, AScriptedSetpointIsFlownInsteadOfTheTreesAndTheTreeIsNotTicked) {
  Rig rig(hero::test::writeMainTree("scripted", "<Takeoff height_m=\"1.5\"/>"));
  rig.untilPositionGood();
  EXPECT_EQ(rig.stack.executive().ticks(), 0U);
  controllers::ControlSetpoint hover;
  hover.mode = controllers::ControlMode::Position;
  const Command scripted = rig.period(&hover);
  EXPECT_FALSE(scripted.ticked);
  EXPECT_EQ(scripted.setpoint.mode, controllers::ControlMode::Position);
  const Command tree = rig.period();
  EXPECT_TRUE(tree.ticked);
  EXPECT_EQ(tree.setpoint.mode, controllers::ControlMode::Takeoff);
  EXPECT_TRUE(tree.output.motors_armed);
}

TEST(StackStep, WithoutAMissionEverySetpointIsTheCallers) {
  Rig rig(std::nullopt);
  EXPECT_FALSE(rig.stack.executive().hasMission());
  EXPECT_EQ(rig.stack.executive().tree(), nullptr);
  EXPECT_EQ(rig.stack.executive().mobility(), nullptr);
  rig.stack.addScan(wallAhead(), rig.t);  // ignored
  const Command idle = rig.period();
  EXPECT_FALSE(idle.ticked);
  EXPECT_EQ(idle.setpoint.mode, controllers::ControlMode::Idle);
  EXPECT_FALSE(idle.output.motors_armed);
}

TEST(StackStep, TheAutopilotsAidIsGivenOnlyWhileTheAttitudeIsGood) {
  Rig rig(std::nullopt);
  const controllers::ControlSetpoint idle;
  EXPECT_FALSE(rig.period(&idle).aid) << "no estimate yet";
  rig.untilPositionGood();
  const Command command = rig.period(&idle);
  ASSERT_TRUE(rig.stack.state().quality.att);
  ASSERT_TRUE(command.aid);
  EXPECT_TRUE(command.aid->q_world_body.isApprox(rig.stack.state().q_world_body));
  // HeRO differentiates the streams' poses: the velocity is Good too.
  EXPECT_EQ(command.aid->has_velocity,
            rig.stack.state().quality.vxy && rig.stack.state().quality.vz);
  EXPECT_TRUE(command.aid->has_velocity);
  EXPECT_TRUE(command.aid->has_specific_force);
}

TEST(StackStep, ATickErrorStopsTheTreeAndTheStackGoesOn) {
  Rig rig(hero::test::writeMainTree("error", "<RequestReinit streams=\"no_such_stream\"/>"));
  const Command first = rig.period();
  EXPECT_TRUE(first.ticked);
  EXPECT_TRUE(rig.stack.executive().tickFailed());
  EXPECT_NE(rig.stack.executive().tickError().find("no_such_stream"), std::string::npos)
      << rig.stack.executive().tickError();
  ASSERT_TRUE(rig.stack.executive().treeEndUs());
  EXPECT_EQ(*rig.stack.executive().treeEndUs(), rig.t);
  EXPECT_EQ(rig.stack.executive().ticks(), 0U);
  for (int i = 0; i < 40; ++i) EXPECT_FALSE(rig.period().ticked);
}

TEST(StackStep, ScansAreMappedAtHerosPoseOnlyWhileThePositionIsGood) {
  Rig rig(hero::test::writeMainTree("scans", "<Hover/>"));
  rig.period();
  rig.stack.addScan(wallAhead(), rig.t);
  EXPECT_EQ(rig.stack.executive().mobility()->stats().scans_inserted, 0U);
  EXPECT_EQ(rig.stack.executive().mobility()->stats().scans_not_mapped, 1U);
  rig.untilPositionGood();
  rig.stack.addScan(wallAhead(), rig.t);
  EXPECT_EQ(rig.stack.executive().mobility()->stats().scans_inserted, 1U);
}

}  // namespace

namespace {

const bt::Entry& entry(StackStep& stack, const char* key) {
  const bt::Entry* e = stack.executive().tree()->rootBlackboard().get(key);
  if (e == nullptr) throw std::runtime_error(std::string("no entry ") + key);
  return *e;
}

TEST(StackStep, TheTreeReadsTheBatteryTheArmedStateAndTheOperatorsCommand) {
  Rig rig(hero::test::writeMainTree(
      "outside",
      "<ReactiveSequence><Script code=\"low := battery_fraction &lt; 0.3; home := "
      "operator_command == OperatorReturnHome\"/><Hover/></ReactiveSequence>"));
  rig.period();  // NaN battery (unknown): no comparison holds
  EXPECT_FALSE(entry(rig.stack, "low").value.b);
  EXPECT_FALSE(entry(rig.stack, "home").value.b);
  EXPECT_TRUE(std::isnan(entry(rig.stack, "battery_fraction").value.d));
  rig.outside.battery_fraction = 0.25;
  rig.outside.vehicle_armed = true;
  rig.outside.operator_command = bt::domain::OperatorCommand::ReturnHome;
  rig.outside.operator_command_us = 42;
  for (int i = 0; i < 20; ++i) rig.period();  // the next tick, 100 ms on
  EXPECT_TRUE(entry(rig.stack, "low").value.b);
  EXPECT_TRUE(entry(rig.stack, "home").value.b);
  EXPECT_TRUE(entry(rig.stack, "vehicle_armed").value.b);
  EXPECT_EQ(entry(rig.stack, "operator_command_us").value.i, 42);
}

}  // namespace
