// The MobilityStack stepped tick by tick (10 Hz) with a kinematic stand-in for the vehicle in the
// simulated test tunnel (walls y = +-2, floor z = 0, ceiling z = 3, closed at x = 0, straight to
// x = 30, then 15 m at 30 degrees, closed): every tick the simulated LiDAR scans from the
// stand-in's pose, the stack maps it and returns a setpoint, and the stand-in follows that setpoint
// (Position: towards the reference at up to 2 m/s; Velocity: integrated in the heading frame;
// Takeoff and AltitudeHold: the height). The flight controller's status is scripted.
#include "planners/services/mobility_stack.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "tests/planners/local/scan_fixture.hpp"

namespace hero::planners {
namespace {

using controllers::ControllerStatus;
using controllers::ControlMode;
using controllers::ControlSetpoint;
using Eigen::Vector3d;
using mobility::CommandId;
using mobility::CommandStatus;
using ::testing::HasSubstr;

constexpr TimeUs kTickUs = 100'000;
constexpr double kTickS = 0.1;

const sim::MineWorld& tunnel() {
  return test::world("test_tunnel");
}

// Distance from p to an axis-aligned box (0 inside).
double distanceToBox(const Vector3d& p, const test::Crate& c) {
  return (p.cwiseMax(c.min_world).cwiseMin(c.max_world) - p).norm();
}

MobilityStackParams fastParams() {
  MobilityStackParams p;
  p.cruise_speed_m_s = 1.0;
  return p;
}

// The kinematic stand-in and the loop around the stack.
class Flight {
 public:
  explicit Flight(const MobilityStackParams& params, const Vector3d& start, double yaw_rad = 0.0)
      : stack(params), rig(tunnel()), p(start), yaw(yaw_rad) {
    controller.motors_armed = true;
    controller.airborne = true;
  }

  estimation::HeroState state() const {
    estimation::HeroState s;
    s.stamp_us = now_us;
    s.valid = true;
    s.p_world = p;
    s.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(roll, Vector3d::UnitX()));
    s.v_body = s.q_world_body.conjugate() * v_world;
    s.height_m = p.z();  // the tunnel's floor is at z = 0
    s.height_measured = height_measured;
    s.quality = {position_good, true, true, true, attitude_good};
    s.frame_breaks = frame_breaks;
    return s;
  }

  // A scan from a pose without flying there (a survey of the tunnel, as by an earlier flight).
  void scanFrom(const Vector3d& at, double at_yaw = 0.0) {
    now_us += kTickUs;
    const auto& cloud =
        rig.scan(test::bodyPose(at, at_yaw), 0.0, crate ? &*crate : nullptr, now_us);
    stack.onScan(cloud, test::bodyPose(at, at_yaw) * rig.extrinsic(), now_us, true);
  }

  // One tick: scan at the stand-in's pose (unless scanning is off), step, follow the setpoint.
  const ControlSetpoint& tick() {
    now_us += kTickUs;
    if (scanning) {
      const Eigen::Isometry3d T = test::bodyPose(p, yaw);
      const auto& cloud = rig.scan(T, 0.0, crate ? &*crate : nullptr, now_us);
      stack.onScan(cloud, T * rig.extrinsic(), now_us, position_good);
    }
    sp = stack.step(now_us, state(), controller);
    follow(sp);
    ++ticks;
    return sp;
  }

  // Ticks until done() or max_ticks; calls each(sp) after every tick. Returns the ticks run.
  int run(int max_ticks, const std::function<bool()>& done,
          const std::function<void(const ControlSetpoint&)>& each = {}) {
    int n = 0;
    while (n < max_ticks && !done()) {
      tick();
      ++n;
      if (each) each(sp);
    }
    return n;
  }

  void follow(const ControlSetpoint& s) {
    const Vector3d before = p;
    switch (s.mode) {
      case ControlMode::Position: {
        const Vector3d d = s.position_m - p;
        const double max_step = 2.0 * kTickS;
        p += d.norm() > max_step ? Vector3d(d.normalized() * max_step) : d;
        yaw = s.yaw_rad;
        break;
      }
      case ControlMode::Velocity:
        p += Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * s.velocity_m_s * kTickS;
        yaw += s.yaw_rate_rad_s * kTickS;
        break;
      case ControlMode::Takeoff:
      case ControlMode::AltitudeHold:
        p.z() += std::clamp(s.height_m - p.z(), -0.5 * kTickS, 0.5 * kTickS);
        break;
      default:
        break;
    }
    v_world = (p - before) / kTickS;
  }

  MobilityStack stack;
  test::ScanRig rig;
  Vector3d p;
  double yaw = 0.0;
  double roll = 0.0;  // the stand-in's attitude is level unless this is set
  Vector3d v_world = Vector3d::Zero();
  TimeUs now_us = 1'000'000;
  bool position_good = true;
  bool height_measured = true;  // as a range finder would: height_m above the floor
  bool attitude_good = true;
  bool scanning = true;
  std::uint32_t frame_breaks = 0;  // HeroState::frame_breaks the stand-in reports
  std::optional<test::Crate> crate;
  ControllerStatus controller;
  ControlSetpoint sp;
  int ticks = 0;
};

// Scans along the tunnel's centre line at 1.4 m, every 2 m, into the bend.
void survey(Flight& f, double to_x_straight, double into_bend_m = 0.0) {
  for (double x = 2.0; x <= to_x_straight + 1e-9; x += 2.0) f.scanFrom({x, 0.0, 1.4});
  const Vector3d bend_dir(std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6), 0.0);
  for (double s = 2.0; s <= into_bend_m + 1e-9; s += 2.0) {
    f.scanFrom(Vector3d(30.0, 0.0, 1.4) + s * bend_dir, std::numbers::pi / 6);
  }
}

// Takes off with the stack's Lander from the floor at the stand-in's x, y: the climb's scans sweep
// the LiDAR's +-15 deg fan over the space around the vehicle (a single scan leaves the cones above
// and below it unknown, which the planner treats as rock). The controller reports the take-off
// complete within 5 cm of the height.
void takeOff(Flight& f, double height_m) {
  const CommandId id = f.stack.lander().takeoff(height_m);
  f.run(200, [&] {
    f.controller.mode = f.controller.active = ControlMode::Takeoff;
    f.controller.takeoff_complete = std::abs(f.p.z() - height_m) < 0.05;
    return f.stack.lander().status(id) != CommandStatus::Running;
  });
  ASSERT_EQ(f.stack.lander().status(id), CommandStatus::Succeeded);
  f.controller.takeoff_complete = false;
  f.controller.mode = f.controller.active = ControlMode::Position;
}

TEST(MobilityStack, NavigateToThroughTheBendSucceedsWithEveryReferenceInFreeSpace) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 30.0, 12.0);
  const Vector3d goal =
      Vector3d(30.0, 0.0, 1.4) +
      9.0 * Vector3d(std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6), 0.0);
  const CommandId id = f.stack.global().navigateTo(goal);
  EXPECT_NE(id, 0u);
  EXPECT_EQ(f.stack.global().status(id), CommandStatus::Running);
  double min_clearance = std::numeric_limits<double>::infinity();
  f.run(
      1500, [&] { return f.stack.global().status(id) != CommandStatus::Running; },
      [&](const ControlSetpoint& sp) {
        ASSERT_EQ(sp.mode, ControlMode::Position);
        min_clearance = std::min(min_clearance, tunnel().signedDistance(sp.position_m));
      });
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Succeeded) << f.stack.stats().last_reason;
  EXPECT_LE((f.p - goal).norm(), f.stack.params().acceptance_radius_m);
  EXPECT_GT(min_clearance, 0.4);  // the collision world's 0.6 m reach, less a voxel
  EXPECT_GE(f.stack.stats().plans, 1u);
  EXPECT_GE(f.stack.stats().rechecks, 10u);  // ~1 Hz over a ~37 m flight at 1 m/s
  std::printf("navigateTo through the bend: %d ticks, %zu plans, %zu re-checks, plan %.3f s\n",
              f.ticks, f.stack.stats().plans, f.stack.stats().rechecks,
              f.stack.stats().last_plan_time_s);
  // Arrived: the hold stays at the goal.
  for (int i = 0; i < 10; ++i) f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Position);
  EXPECT_LE((f.sp.position_m - goal).norm(), 1e-9);
  EXPECT_EQ(f.sp.velocity_m_s.norm(), 0.0);
}

TEST(MobilityStack, AnObstacleOnThePathTriggersAReplanAroundIt) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 20.0);
  const Vector3d goal(17.0, 0.0, 1.4);
  const CommandId id = f.stack.global().navigateTo(goal);
  f.tick();  // plans through the empty tunnel: straight down the centre line
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Running) << f.stack.stats().last_reason;
  ASSERT_FALSE(f.stack.path().empty());
  for (const Vector3d& w : f.stack.path()) EXPECT_LT(std::abs(w.y()), 0.5) << w.transpose();
  // A crate across the right 2.3 m of the tunnel at x = 9.5 .. 10.5 appears in the scans.
  const test::Crate crate{{9.5, -2.5, -0.5}, {10.5, 0.3, 3.5}};
  f.crate = crate;
  double min_crate = std::numeric_limits<double>::infinity();
  double min_wall = std::numeric_limits<double>::infinity();
  f.run(
      800, [&] { return f.stack.global().status(id) != CommandStatus::Running; },
      [&](const ControlSetpoint& sp) {
        min_crate = std::min(min_crate, distanceToBox(sp.position_m, crate));
        min_wall = std::min(min_wall, tunnel().signedDistance(sp.position_m));
      });
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Succeeded) << f.stack.stats().last_reason;
  EXPECT_GE(f.stack.stats().replans, 1u);
  std::printf("crate: %zu replans, %d ticks, min distance to the crate %.2f m\n",
              f.stack.stats().replans, f.ticks, min_crate);
  EXPECT_GT(min_crate, 0.4);
  EXPECT_GT(min_wall, 0.4);
}

TEST(MobilityStack, ExploreFromTheClosedEndGoesDownTheTunnelUntilDone) {
  Flight f(fastParams(), {2.0, 0.0, 0.0});
  takeOff(f, 1.4);
  const CommandId id = f.stack.global().explore();
  double max_x = f.p.x();
  double min_wall = std::numeric_limits<double>::infinity();
  const int ticks = f.run(
      4000, [&] { return f.stack.global().status(id) != CommandStatus::Running; },
      [&](const ControlSetpoint& sp) {
        max_x = std::max(max_x, f.p.x());
        if (sp.mode == ControlMode::Position) {
          min_wall = std::min(min_wall, tunnel().signedDistance(sp.position_m));
        }
      });
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Succeeded)
      << f.stack.stats().last_reason << " after " << ticks << " ticks";
  EXPECT_TRUE(f.stack.global().explorationDone());
  EXPECT_GT(max_x, 25.0);  // most of the way down the straight (31 m in the run measured)
  EXPECT_GT(min_wall, 0.4);
  EXPECT_GE(f.stack.stats().decisions, 2u);
  std::printf("explore: %d ticks (%.1f s flown), %zu decisions, %zu unreachable, max x %.1f m\n",
              ticks, ticks * kTickS, f.stack.stats().decisions, f.stack.stats().unreachable_marked,
              max_x);
  // Done stays done: a new explore succeeds at once, the map is kept.
  const CommandId again = f.stack.global().explore();
  f.tick();
  EXPECT_EQ(f.stack.global().status(again), CommandStatus::Succeeded);
  EXPECT_TRUE(f.stack.global().explorationDone());
}

TEST(MobilityStack, ExploreTurnsHomeWhenItsTimeBudgetIsSpent) {
  MobilityStackParams params = fastParams();
  params.exploration.max_duration_s = 40.0;
  params.exploration.nominal_speed_m_s = 1.0;
  params.exploration.home_reserve_s = 10.0;
  Flight f(params, {2.0, 0.0, 0.0});
  takeOff(f, 1.4);
  const CommandId id = f.stack.global().explore();
  double max_x = f.p.x();
  f.run(
      2000, [&] { return f.stack.global().status(id) != CommandStatus::Running; },
      [&](const ControlSetpoint&) { max_x = std::max(max_x, f.p.x()); });
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Succeeded) << f.stack.stats().last_reason;
  EXPECT_TRUE(f.stack.global().explorationDone());
  EXPECT_GT(max_x, 8.0);  // it went somewhere first
  ASSERT_TRUE(f.stack.home().has_value());
  EXPECT_LE((f.p - *f.stack.home()).norm(), f.stack.params().acceptance_radius_m);
}

TEST(MobilityStack, ReturnHomeFliesBackToWhereTheFirstNavigationStarted) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 16.0);
  // No navigation has started yet: no home.
  const CommandId early = f.stack.global().returnHome();
  f.tick();
  EXPECT_EQ(f.stack.global().status(early), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("no home"));

  const CommandId out = f.stack.global().navigateTo({12.0, 0.0, 1.4});
  f.run(400, [&] { return f.stack.global().status(out) != CommandStatus::Running; });
  ASSERT_EQ(f.stack.global().status(out), CommandStatus::Succeeded) << f.stack.stats().last_reason;
  ASSERT_TRUE(f.stack.home().has_value());
  EXPECT_LE((*f.stack.home() - Vector3d(2.0, 0.0, 1.4)).norm(), 1e-9);

  const CommandId back = f.stack.global().returnHome();
  f.run(400, [&] { return f.stack.global().status(back) != CommandStatus::Running; });
  ASSERT_EQ(f.stack.global().status(back), CommandStatus::Succeeded) << f.stack.stats().last_reason;
  EXPECT_LE((f.p - Vector3d(2.0, 0.0, 1.4)).norm(), f.stack.params().acceptance_radius_m);
  EXPECT_EQ(f.stack.global().status(out), CommandStatus::Idle);  // replaced
}

TEST(MobilityStack, StopHoldsWhereTheVehicleIsAndAStaleIdDoesNothing) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 20.0);
  const CommandId id = f.stack.global().navigateTo({15.0, 0.0, 1.4});
  for (int i = 0; i < 30; ++i) f.tick();
  ASSERT_EQ(f.stack.global().status(id), CommandStatus::Running);
  f.stack.global().stop(id + 1);  // never given out
  f.stack.global().stop(0);
  EXPECT_EQ(f.stack.global().status(id), CommandStatus::Running);
  EXPECT_EQ(f.stack.global().status(id + 1), CommandStatus::Idle);
  EXPECT_GT(f.p.x(), 3.5);  // it was flying

  f.stack.global().stop(id);
  EXPECT_EQ(f.stack.global().status(id), CommandStatus::Idle);
  const Vector3d at_stop = f.p;
  for (int i = 0; i < 30; ++i) {
    f.tick();
    ASSERT_EQ(f.sp.mode, ControlMode::Position);
    EXPECT_LE((f.sp.position_m - at_stop).norm(), 1e-9);
    EXPECT_EQ(f.sp.velocity_m_s.norm(), 0.0);
  }
  EXPECT_LE((f.p - at_stop).norm(), 1e-9);

  // A later command of the same service is not stopped by a node halting with the old id.
  const CommandId next = f.stack.global().navigateTo({12.0, 0.0, 1.4});
  EXPECT_GT(next, id);
  f.stack.global().stop(id);
  for (int i = 0; i < 5; ++i) f.tick();
  EXPECT_EQ(f.stack.global().status(next), CommandStatus::Running);
  EXPECT_GT(f.p.x(), at_stop.x());  // flying again
}

TEST(MobilityStack, TheMostRecentlyStartedCommandAcrossServicesFlies) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 20.0);
  const CommandId nav = f.stack.global().navigateTo({15.0, 0.0, 1.4});
  for (int i = 0; i < 10; ++i) f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Position);
  const CommandId hover = f.stack.local().hover();
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Velocity);
  EXPECT_EQ(f.sp.velocity_m_s.norm(), 0.0);
  EXPECT_EQ(f.stack.local().status(hover), CommandStatus::Running);
  // The tree stops the navigation after starting the hover: the hover keeps flying.
  f.stack.global().stop(nav);
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Velocity);
  // Stopping the hover holds zero velocity, and a later navigation flies again.
  f.stack.local().stop(hover);
  EXPECT_EQ(f.stack.local().status(hover), CommandStatus::Idle);
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Velocity);
  EXPECT_EQ(f.sp.velocity_m_s.norm(), 0.0);
  const CommandId nav2 = f.stack.global().navigateTo({15.0, 0.0, 1.4});
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Position);
  EXPECT_EQ(f.stack.global().status(nav2), CommandStatus::Running);
  // AltitudeHold with NaN holds the height it started at.
  const CommandId hold = f.stack.local().altitudeHold(std::nan(""));
  const double z = f.p.z();
  f.tick();
  EXPECT_EQ(f.stack.local().status(hold), CommandStatus::Running);
  EXPECT_EQ(f.sp.mode, ControlMode::AltitudeHold);
  EXPECT_DOUBLE_EQ(f.sp.height_m, z);
}

TEST(MobilityStack, WallFollowFailsAtTheDeadEnd) {
  // 6 m from the closed end, facing it.
  Flight f(fastParams(), {6.0, 0.0, 1.4}, std::numbers::pi);
  const CommandId id = f.stack.local().wallFollow(0.5, mobility::WallSide::Centre);
  bool moved = false;
  const int ticks = f.run(
      600, [&] { return f.stack.local().status(id) != CommandStatus::Running; },
      [&](const ControlSetpoint& sp) {
        if (sp.mode == ControlMode::Velocity && sp.velocity_m_s.x() > 0.2) moved = true;
      });
  ASSERT_EQ(f.stack.local().status(id), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("DeadEnd"));
  EXPECT_TRUE(moved);              // it followed the tunnel first
  EXPECT_GT(f.p.x(), 1.0);         // and stopped short of the end wall
  EXPECT_GE(ticks * kTickS, 2.0);  // not before the grace time
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Velocity);  // holds zero velocity
  EXPECT_EQ(f.sp.velocity_m_s.norm(), 0.0);
}

TEST(MobilityStack, WallFollowFailsWhenNoScanComes) {
  Flight f(fastParams(), {10.0, 0.0, 1.4});
  f.scanning = false;
  const CommandId id = f.stack.local().wallFollow(0.5, mobility::WallSide::Left);
  for (int i = 0; i < 15; ++i) f.tick();
  EXPECT_EQ(f.stack.local().status(id), CommandStatus::Running);  // within the 2 s grace
  for (int i = 0; i < 10; ++i) f.tick();
  EXPECT_EQ(f.stack.local().status(id), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("NoWalls"));
  EXPECT_THROW(f.stack.local().wallFollow(0.0, mobility::WallSide::Centre), std::invalid_argument);
}

TEST(MobilityStack, TakeoffAndLandingsFollowTheControllerStatus) {
  Flight f(fastParams(), {3.0, 0.5, 0.0});
  f.scanning = false;
  f.controller = ControllerStatus{};  // on the floor, motors off
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Idle);  // nothing commanded
  EXPECT_TRUE(f.stack.lander().landed());

  const CommandId up = f.stack.lander().takeoff(1.5);
  f.controller.motors_armed = true;
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Takeoff);
  EXPECT_EQ(f.sp.takeoff_lateral, controllers::TakeoffLateral::Position);
  EXPECT_DOUBLE_EQ(f.sp.height_m, 1.5);
  EXPECT_DOUBLE_EQ(f.sp.position_m.x(), 3.0);
  EXPECT_DOUBLE_EQ(f.sp.position_m.y(), 0.5);
  EXPECT_FALSE(f.stack.lander().landed());  // armed
  f.controller.mode = f.controller.active = ControlMode::Takeoff;
  f.controller.airborne = true;
  for (int i = 0; i < 5; ++i) f.tick();
  EXPECT_EQ(f.stack.lander().status(up), CommandStatus::Running);
  f.controller.takeoff_complete = true;
  f.tick();
  EXPECT_EQ(f.stack.lander().status(up), CommandStatus::Succeeded);
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Takeoff);  // holds the height

  const CommandId land = f.stack.lander().attitudeLand();
  f.controller.takeoff_complete = false;
  f.controller.mode = f.controller.active = ControlMode::AttitudeLand;
  for (int i = 0; i < 5; ++i) f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::AttitudeLand);  // at rest: no braking phase
  EXPECT_EQ(f.stack.lander().status(land), CommandStatus::Running);
  f.controller.landed = true;
  f.controller.motors_armed = false;
  f.tick();
  EXPECT_EQ(f.stack.lander().status(land), CommandStatus::Succeeded);
  EXPECT_TRUE(f.stack.lander().landed());
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Idle);

  // Without a Good position the take-off stays level.
  f.controller = ControllerStatus{};
  f.position_good = false;
  const CommandId up2 = f.stack.lander().takeoff(1.2);
  f.tick();
  EXPECT_GT(up2, up);
  EXPECT_EQ(f.sp.mode, ControlMode::Takeoff);
  EXPECT_EQ(f.sp.takeoff_lateral, controllers::TakeoffLateral::Level);

  const CommandId open = f.stack.lander().openLoopLand();
  f.controller.motors_armed = true;
  f.controller.airborne = true;
  f.controller.mode = f.controller.active = ControlMode::OpenLoopLand;
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::OpenLoopLand);
  EXPECT_FALSE(f.stack.lander().landed());
  f.controller.landed = true;
  f.controller.motors_armed = false;
  f.tick();
  EXPECT_EQ(f.stack.lander().status(open), CommandStatus::Succeeded);
  EXPECT_TRUE(f.stack.lander().landed());
  EXPECT_EQ(f.stack.lander().status(up2), CommandStatus::Idle);  // replaced

  // A stopped take-off holds the height it reached, level.
  f.controller = ControllerStatus{};
  f.controller.motors_armed = f.controller.airborne = true;
  const CommandId up3 = f.stack.lander().takeoff(1.5);
  for (int i = 0; i < 10; ++i) f.tick();
  const double z = f.p.z();
  EXPECT_GT(z, 0.3);
  f.stack.lander().stop(up3);
  EXPECT_EQ(f.stack.lander().status(up3), CommandStatus::Idle);
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::AltitudeHold);
  EXPECT_DOUBLE_EQ(f.sp.height_m, z);

  // The attitude landing fails when the attitude goes Bad, and says so.
  const CommandId land2 = f.stack.lander().attitudeLand();
  f.tick();
  f.attitude_good = false;
  f.tick();
  EXPECT_EQ(f.stack.lander().status(land2), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("attitude Bad"));

  EXPECT_THROW(f.stack.lander().takeoff(-1.0), std::invalid_argument);
  EXPECT_THROW(f.stack.lander().takeoff(std::nan("")), std::invalid_argument);
}

// Without a height source HeRO's height is its position's z, and a frame (after a frame break, or
// on another level) need not have its floor at z = 0: the take-off climbs h above where it began.
// A take-off that never reaches its height fails instead of hovering for ever (a campaign run sat
// 326 s in one).
TEST(MobilityStack, TakeoffWithoutAHeightSourceClimbsAboveWhereItBeganAndTimesOut) {
  Flight f(fastParams(), {3.0, 0.5, 2.7});
  f.scanning = false;
  f.height_measured = false;
  f.controller = ControllerStatus{};
  f.tick();
  const CommandId up = f.stack.lander().takeoff(1.5);
  f.controller.motors_armed = true;
  f.tick();
  EXPECT_EQ(f.sp.mode, ControlMode::Takeoff);
  EXPECT_DOUBLE_EQ(f.sp.height_m, 2.7 + 1.5);
  // Never complete: it fails after 1.5 / climb rate + takeoff_timeout_margin_s.
  const double limit_s =
      1.5 / f.stack.params().takeoff_climb_rate_m_s + f.stack.params().takeoff_timeout_margin_s;
  f.controller.mode = f.controller.active = ControlMode::Takeoff;
  double failed_at_s = -1.0;
  const TimeUs t0 = f.now_us;
  for (int i = 0; i < 20'000 && failed_at_s < 0.0; ++i) {
    f.tick();
    if (f.stack.lander().status(up) == CommandStatus::Failed)
      failed_at_s = toSeconds(f.now_us - t0);
  }
  EXPECT_NEAR(failed_at_s, limit_s, 0.1);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("did not reach its height"));
}

// HeRO's position lost its tie to the frame the map was built in (HeroState::frame_breaks grew):
// the map, the frontiers and home go, a running navigation fails, and a new map begins.
TEST(MobilityStack, AFrameBreakDropsTheMapAndHomeAndFailsTheRunningNavigation) {
  Flight f(fastParams(), {2.0, 0.0, 1.4});
  survey(f, 16.0);
  const CommandId out = f.stack.global().navigateTo({12.0, 0.0, 1.4});
  f.run(20, [] { return false; });
  ASSERT_EQ(f.stack.global().status(out), CommandStatus::Running) << f.stack.stats().last_reason;
  ASSERT_TRUE(f.stack.home().has_value());
  ASSERT_GT(f.stack.map().counts().free_voxels, 0u);
  ASSERT_FALSE(f.stack.path().empty());

  f.frame_breaks = 1;
  f.scanning = false;
  f.tick();
  EXPECT_EQ(f.stack.global().status(out), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("frame"));
  EXPECT_EQ(f.stack.stats().map_restarts, 1u);
  EXPECT_EQ(f.stack.map().counts().free_voxels, 0u);
  EXPECT_EQ(f.stack.map().counts().occupied_voxels, 0u);
  EXPECT_FALSE(f.stack.home().has_value());
  EXPECT_TRUE(f.stack.path().empty());
  EXPECT_FALSE(f.stack.global().explorationDone());

  // The same count again is the same frame: nothing more is dropped; scans build the new map.
  f.scanning = true;
  f.run(5, [] { return false; });
  EXPECT_EQ(f.stack.stats().map_restarts, 1u);
  EXPECT_GT(f.stack.map().counts().free_voxels, 0u);

  // Where the next navigation starts is not home: a return home fails and says why (the tree then
  // lands where it is and reports the mission failed), instead of "returning" to that point.
  const CommandId again = f.stack.global().navigateTo({8.0, 0.0, 1.4});
  f.run(5, [] { return false; });
  EXPECT_FALSE(f.stack.home().has_value());
  f.stack.global().stop(again);
  const CommandId home = f.stack.global().returnHome();
  f.tick();
  EXPECT_EQ(f.stack.global().status(home), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("home was lost"));
}

// On its side after a hard landing: spinning up would skid it along the floor, not lift it.
TEST(MobilityStack, ATakeoffFromAVehicleLyingTiltedIsRefused) {
  Flight f(fastParams(), {5.0, 0.0, 0.1});
  f.controller.motors_armed = false;
  f.controller.airborne = false;
  f.controller.landed = true;
  f.scanning = false;
  f.roll = 1.4;  // 80 deg
  f.tick();      // the stack learns it is on the floor
  const CommandId tilted = f.stack.lander().takeoff(1.5);
  const ControlSetpoint sp = f.tick();
  EXPECT_EQ(f.stack.lander().status(tilted), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("tilted"));
  EXPECT_EQ(sp.mode, ControlMode::Idle);
  // Level (within max_takeoff_tilt_rad, 20 deg) it goes.
  f.roll = 0.2;
  const CommandId level = f.stack.lander().takeoff(1.5);
  EXPECT_EQ(f.tick().mode, ControlMode::Takeoff);
  EXPECT_EQ(f.stack.lander().status(level), CommandStatus::Running);
}

TEST(MobilityStack, ScansWithoutAGoodPositionAreNotMapped) {
  Flight f(fastParams(), {5.0, 0.0, 1.4});
  f.position_good = false;
  f.tick();
  EXPECT_EQ(f.stack.stats().scans_not_mapped, 1u);
  EXPECT_EQ(f.stack.map().counts().free_voxels, 0u);
  f.position_good = true;
  f.tick();
  EXPECT_EQ(f.stack.stats().scans_inserted, 1u);
  EXPECT_GT(f.stack.map().counts().free_voxels, 0u);
  survey(f, 12.0);
  const CommandId id = f.stack.global().navigateTo({8.0, 0.0, 1.4});
  f.tick();
  EXPECT_EQ(f.stack.global().status(id), CommandStatus::Running) << f.stack.stats().last_reason;
  // A goal inside the rock has no path.
  const CommandId bad = f.stack.global().navigateTo({8.0, 5.0, 1.4});
  f.tick();
  EXPECT_EQ(f.stack.global().status(bad), CommandStatus::Failed);
  EXPECT_THAT(f.stack.stats().last_reason, HasSubstr("no path"));
}

TEST(MobilityStack, InvalidParametersAreRejectedByName) {
  MobilityStackParams p;
  p.cruise_speed_m_s = 0.0;
  try {
    MobilityStack s(p);
    FAIL() << "accepted cruise_speed_m_s = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("cruise_speed_m_s"));
  }
  p = MobilityStackParams{};
  p.recheck_period_s = -1.0;
  EXPECT_THROW(MobilityStack{p}, std::invalid_argument);
  p = MobilityStackParams{};
  p.global.time_budget_s = 0.0;
  EXPECT_THROW(MobilityStack{p}, std::invalid_argument);
  p = MobilityStackParams{};
  p.max_takeoff_tilt_rad = 2.0;
  try {
    MobilityStack s(p);
    FAIL() << "accepted max_takeoff_tilt_rad = 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_takeoff_tilt_rad"));
  }
}

}  // namespace
}  // namespace hero::planners
