// The wall follower's law on given corridor estimates: cruise, centring, left/right wall modes,
// heading alignment, slow-down, obstacle stop and dead end, hover when the walls are lost, the
// height loop, the heading change since the scan; and from a real scan, a stop before a crate.
#include "planners/local/wall_follower.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tests/planners/local/scan_fixture.hpp"

namespace hero::planners {
namespace {

constexpr TimeUs kTickUs = 5'000;

CorridorEstimate corridor(double offset_m = 0.0, double axis_rad = 0.0, double free_m = 30.0) {
  CorridorEstimate c;
  c.valid = true;
  c.reason = "";
  c.left_found = c.right_found = true;
  c.axis_rad = axis_rad;
  c.left_m = 2.0 - offset_m;
  c.right_m = 2.0 + offset_m;
  c.width_m = 4.0;
  c.offset_m = offset_m;
  c.free_ahead_m = free_m;
  c.confidence = 0.9;
  c.stamp_us = 0;
  return c;
}

estimation::HeroState level(double yaw_rad = 0.0, double height_m = 1.5) {
  estimation::HeroState s;
  s.valid = true;
  s.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  s.height_m = height_m;
  s.quality = {false, true, true, true, true};
  return s;
}

// One clock for all the steps of a test binary: a follower never sees time go backwards.
TimeUs g_clock_us = 0;

// Steps the follower for `seconds` on one estimate restamped every tick (a fresh scan); the last
// command.
LocalCommand settle(WallFollower& f, CorridorEstimate c, const estimation::HeroState& s,
                    double seconds = 3.0, TimeUs* now = nullptr) {
  TimeUs t = std::max(g_clock_us, now ? *now : 0);
  LocalCommand cmd;
  for (int i = 0; i < static_cast<int>(seconds * 1e6 / kTickUs); ++i) {
    t += kTickUs;
    c.stamp_us = t;
    cmd = f.update(c, s, t);
  }
  if (now) *now = t;
  g_clock_us = t;
  return cmd;
}

TEST(WallFollower, CruisesAlongACentredAlignedCorridorAtTheSetSpeed) {
  WallFollowParams p;
  p.speed_m_s = 1.2;
  WallFollower f(p);
  const LocalCommand cmd = settle(f, corridor(), level());
  EXPECT_EQ(cmd.setpoint.mode, controllers::ControlMode::Velocity);
  EXPECT_EQ(cmd.status, LocalStatus::Following);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 1.2, 1e-9);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.y(), 0.0, 1e-9);
  EXPECT_NEAR(cmd.setpoint.yaw_rate_rad_s, 0.0, 1e-9);
}

TEST(WallFollower, StartsFromRestWithinTheAccelerationLimit) {
  WallFollowParams p;
  p.max_accel_m_s2 = 0.5;
  WallFollower f(p);
  CorridorEstimate c = corridor();
  c.stamp_us = kTickUs;
  f.update(c, level(), 0);
  const LocalCommand cmd = f.update(c, level(), 200'000);  // 0.2 s later
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 0.1, 1e-9);
}

TEST(WallFollower, CentringSteersTowardsTheCentreLineWithinTheLateralLimit) {
  WallFollowParams p;
  WallFollower f(p);
  // 0.3 m left of centre: move right at gain * offset.
  LocalCommand cmd = settle(f, corridor(0.3), level());
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.y(), -p.lateral_gain_1_s * 0.3, 1e-9);
  // 1.5 m right of centre: move left, clamped.
  cmd = settle(f, corridor(-1.5), level());
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.y(), p.max_lateral_speed_m_s, 1e-9);
}

TEST(WallFollower, LeftAndRightModesHoldTheirWallDistance) {
  WallFollowParams p;
  p.mode = WallMode::Left;
  p.wall_distance_m = 1.2;
  WallFollower left(p);
  // Centred: the left wall is 2 m away, 0.8 m too far: move left.
  EXPECT_NEAR(settle(left, corridor(), level()).setpoint.velocity_m_s.y(), 0.5, 1e-9);
  CorridorEstimate at_target = corridor(0.8);
  EXPECT_NEAR(settle(left, at_target, level()).setpoint.velocity_m_s.y(), 0.0, 1e-9);
  p.mode = WallMode::Right;
  WallFollower right(p);
  EXPECT_NEAR(settle(right, corridor(-0.5), level()).setpoint.velocity_m_s.y(),
              -p.lateral_gain_1_s * 0.3, 1e-9);
  // The right wall not seen: the Right mode hovers.
  CorridorEstimate no_right = corridor();
  no_right.right_found = false;
  const LocalCommand lost = settle(right, no_right, level());
  EXPECT_EQ(lost.status, LocalStatus::NoWalls);
  EXPECT_NEAR(lost.setpoint.velocity_m_s.norm(), 0.0, 1e-9);
}

TEST(WallFollower, YawRateAlignsTheHeadingAndTheVelocityFollowsTheAxis) {
  WallFollowParams p;
  WallFollower f(p);
  const double axis = 0.3;  // the tunnel runs 0.3 rad to the left of the heading
  const LocalCommand cmd = settle(f, corridor(0.0, axis), level());
  EXPECT_NEAR(cmd.setpoint.yaw_rate_rad_s, 0.3 * p.yaw_gain_1_s, 1e-9);
  const Eigen::Vector3d v = cmd.setpoint.velocity_m_s;
  EXPECT_NEAR(std::atan2(v.y(), v.x()), axis, 1e-9);  // along the axis, not the heading
  const double align = std::cos(axis / p.max_heading_error_rad * 3.14159265358979323846 / 2.0);
  EXPECT_NEAR(v.head<2>().norm(), p.speed_m_s * align, 1e-9);
  // Far off the axis: no forward speed at all, turn at the yaw-rate limit.
  const LocalCommand turn = settle(f, corridor(0.0, -1.2), level());
  EXPECT_NEAR(turn.setpoint.velocity_m_s.norm(), 0.0, 1e-9);
  EXPECT_NEAR(turn.setpoint.yaw_rate_rad_s, -p.max_yaw_rate_rad_s, 1e-9);
}

TEST(WallFollower, TheHeadingChangeSinceTheScanIsTakenOff) {
  WallFollower f;
  CorridorEstimate c = corridor(0.0, 0.25);
  c.yaw_rad = 1.0;  // the yaw the scan was taken at (its absolute value does not matter)
  LocalCommand cmd;
  for (int i = 1; i <= 400; ++i) cmd = f.update(c, level(1.25), i * kTickUs);
  (void)cmd;
  // The scan is stale beyond the timeout by now; restamp and check the correction.
  c.stamp_us = 400 * kTickUs;
  cmd = f.update(c, level(1.25), 400 * kTickUs);
  EXPECT_NEAR(cmd.axis_rad, 0.0, 1e-9);  // turned 0.25 rad since the scan: aligned now
}

TEST(WallFollower, SlowsNearAnObstacleAndStopsBlockedOrAtADeadEnd) {
  WallFollowParams p;  // stop 1.5 m, braking at 0.4 m/s^2, hysteresis 0.3 m
  WallFollower f(p);
  // 0.5 m short of the stop distance: sqrt(2 * 0.4 * 0.5) = 0.632 m/s.
  LocalCommand cmd = settle(f, corridor(0.0, 0.0, 2.0), level());
  EXPECT_EQ(cmd.status, LocalStatus::Slowing);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), std::sqrt(0.4), 1e-9);
  cmd = settle(f, corridor(0.0, 0.0, 1.2), level());
  EXPECT_EQ(cmd.status, LocalStatus::Blocked);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 0.0, 1e-9);
  // Stopped, it stays stopped within the hysteresis, and moves on beyond it.
  cmd = settle(f, corridor(0.0, 0.0, 1.7), level());
  EXPECT_EQ(cmd.status, LocalStatus::Blocked);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 0.0, 1e-9);
  cmd = settle(f, corridor(0.0, 0.0, 1.9), level());
  EXPECT_EQ(cmd.status, LocalStatus::Slowing);
  EXPECT_GT(cmd.setpoint.velocity_m_s.x(), 0.1);
  CorridorEstimate end = corridor(0.0, 0.0, 1.4);
  end.end_wall = true;
  cmd = settle(f, end, level());
  EXPECT_EQ(cmd.status, LocalStatus::DeadEnd);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 0.0, 1e-9);
}

TEST(WallFollower, HoversWhenTheCorridorIsLostOrStale) {
  WallFollower f;
  TimeUs t = 0;
  settle(f, corridor(), level(), 3.0, &t);
  CorridorEstimate lost;  // invalid
  LocalCommand cmd;
  for (int i = 0; i < 600; ++i) cmd = f.update(lost, level(), t += kTickUs);
  EXPECT_EQ(cmd.status, LocalStatus::NoWalls);
  EXPECT_EQ(cmd.setpoint.mode, controllers::ControlMode::Velocity);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.norm(), 0.0, 1e-9);
  // A valid estimate older than corridor_timeout_s is not flown on either.
  CorridorEstimate old = corridor();
  old.stamp_us = t - 600'000;
  EXPECT_EQ(f.update(old, level(), t += kTickUs).status, LocalStatus::NoWalls);
}

TEST(WallFollower, HoldsTheHeightWhenItIsKnown) {
  WallFollowParams p;
  p.height_m = 1.5;
  WallFollower f(p);
  EXPECT_NEAR(settle(f, corridor(), level(0.0, 1.2)).setpoint.velocity_m_s.z(),
              p.height_gain_1_s * 0.3, 1e-9);
  EXPECT_NEAR(settle(f, corridor(), level(0.0, std::nan(""))).setpoint.velocity_m_s.z(), 0.0,
              1e-12);
}

TEST(WallFollower, HoverSetpointIsZeroVelocityInVelocityMode) {
  const controllers::ControlSetpoint sp = hoverSetpoint();
  EXPECT_EQ(sp.mode, controllers::ControlMode::Velocity);
  EXPECT_EQ(sp.velocity_m_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(sp.yaw_rate_rad_s, 0.0);
}

TEST(WallFollower, ParametersOutOfRangeAreRejectedByName) {
  WallFollowParams p;
  p.braking_decel_m_s2 = 0.0;
  try {
    WallFollower bad(p);
    FAIL() << "accepted braking_decel_m_s2 = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("braking_decel_m_s2"), std::string::npos);
  }
  p = {};
  p.speed_m_s = 0.0;
  EXPECT_THROW(WallFollower{p}, std::invalid_argument);
  p = {};
  p.height_m = -1.0;
  EXPECT_THROW(WallFollower{p}, std::invalid_argument);
}

// From a real scan: a crate 1.2 m ahead in the test tunnel stops the forward speed.
TEST(WallFollower, ACrateAheadInASimulatedScanGivesBlockedAndZeroForwardSpeed) {
  test::ScanRig rig(test::world("test_tunnel"));
  CorridorEstimator est;
  const test::Crate crate{{12.0, -0.5, 0.0}, {12.5, 0.5, 2.2}};
  const Eigen::Isometry3d T = test::bodyPose({10.8, -0.2, 1.5}, 0.0);
  const CorridorEstimate c =
      est.estimate(rig.scan(T, 0.0, &crate), rig.extrinsic(), test::stateAt(T));
  ASSERT_TRUE(c.valid) << c.reason;
  WallFollower f;
  const LocalCommand cmd = settle(f, c, level());
  EXPECT_EQ(cmd.status, LocalStatus::Blocked);
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.x(), 0.0, 0.05);
}

TEST(WallFollower, CentringBesideASideOpeningKeepsTheHalfWidthFromTheNearWall) {
  WallFollowParams p;
  WallFollower f(p);
  settle(f, corridor(), level());  // a 4 m tunnel, centred
  // An alcove on the left: the "left wall" jumps to its back, 5 m away; the right wall is 2.2 m.
  CorridorEstimate alcove = corridor();
  alcove.left_m = 5.0;
  alcove.right_m = 2.2;
  alcove.width_m = 7.2;
  alcove.offset_m = 0.5 * (alcove.right_m - alcove.left_m);
  const LocalCommand cmd = settle(f, alcove, level());
  // 2.0 m from the right wall, not into the alcove: 0.2 m to the right.
  EXPECT_NEAR(cmd.setpoint.velocity_m_s.y(), -p.lateral_gain_1_s * 0.2, 1e-9);
  // Only the right wall seen: the same.
  CorridorEstimate one = alcove;
  one.left_found = false;
  EXPECT_NEAR(settle(f, one, level()).setpoint.velocity_m_s.y(), -p.lateral_gain_1_s * 0.2, 1e-9);
}

}  // namespace
}  // namespace hero::planners
