// The flight controller flying the simulated quadrotor, one test per mode the mobility services
// use, plus saturation, bumpless mode switches and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "controllers/thrust_vector.hpp"
#include "tests/controllers/closed_loop.hpp"

namespace hero::controllers {
namespace {

using test::Bench;

TEST(FlightModes, TakeoffClimbsTo2mDetectsAirborneAndCompletes) {
  Bench b;
  ControlSetpoint sp;
  sp.mode = ControlMode::Takeoff;
  sp.height_m = 2.0;
  sp.position_m = {0.0, 0.0, 2.0};
  double max_z = 0.0;
  double max_climb = 0.0;
  double airborne_z = -1.0;
  double t_complete = -1.0;
  int ticks = 0;
  b.run(sp, 10.0, [&] {
    ++ticks;
    max_z = std::max(max_z, b.s.p_world.z());
    max_climb = std::max(max_climb, b.s.v_world.z());
    if (airborne_z < 0.0 && b.fc.status().airborne) airborne_z = b.s.p_world.z();
    if (t_complete < 0.0 && b.fc.status().takeoff_complete) t_complete = ticks * 0.004;
  });
  ASSERT_FALSE(b.s.crash.has_value());
  std::printf("takeoff: airborne at z=%.3f, complete at %.2f s, max z %.3f, max climb %.3f m/s\n",
              airborne_z, t_complete, max_z, max_climb);
  EXPECT_GT(airborne_z, 0.15);
  EXPECT_LT(airborne_z, 0.3);
  EXPECT_GT(t_complete, 0.0);
  EXPECT_LT(max_z, 2.1) << "overshoot";
  EXPECT_LT(max_climb, 0.5 * 1.25) << "climb rate";
  EXPECT_NEAR(b.s.p_world.z(), 2.0, 0.05);
  EXPECT_LT(b.s.p_world.head<2>().norm(), 0.05);
}

// Holds `at` in Position mode for `seconds`; the largest distance from it.
double maxHoverError(Bench& b, const Eigen::Vector3d& at, double seconds) {
  ControlSetpoint hold;
  hold.mode = ControlMode::Position;
  hold.position_m = at;
  double max_err = 0.0;
  b.run(hold, seconds, [&] { max_err = std::max(max_err, (b.s.p_world - at).norm()); });
  return max_err;
}

TEST(FlightModes, HoverHoldsWithin10cmAfterSettling) {
  Bench b;
  b.takeOffAndHover(2.0);
  const double max_err = maxHoverError(b, {0.0, 0.0, 2.0}, 10.0);
  std::printf("hover: max error %.4f m over 10 s\n", max_err);
  EXPECT_LT(max_err, 0.1);
}

TEST(FlightModes, HoverWithNoisyDelayedStateStaysWithin10cm) {
  Bench b;
  // An estimator's output: white noise on every field (fixed seed) and one controller period old.
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto noise = [&](double sigma) {
    return Eigen::Vector3d(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng));
  };
  estimation::HeroState previous = test::heroStateOf(b.s);
  b.perceive = [&](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world += noise(0.01);
    h.v_body += noise(0.02);
    h.omega_body += noise(0.01);
    h.a_body += noise(0.1);
    const Eigen::Vector3d tilt = noise(0.002);
    h.q_world_body =
        (h.q_world_body * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized())))
            .normalized();
    h.height_m = h.p_world.z();
    std::swap(h, previous);
    return h;
  };
  b.takeOffAndHover(2.0);
  const double max_err = maxHoverError(b, {0.0, 0.0, 2.0}, 10.0);
  std::printf("hover, noisy state one tick late: max error %.4f m over 10 s\n", max_err);
  EXPECT_LT(max_err, 0.1);
}

TEST(FlightModes, A2mStepWith20msStateLatencySettlesWithoutRinging) {
  Bench b;
  // The state arrives 5 controller periods (20 ms) late, as from a slow estimator or a bus.
  std::deque<estimation::HeroState> queue(5, test::heroStateOf(b.s));
  b.perceive = [&](const sim::QuadrotorState& q) {
    queue.push_back(test::heroStateOf(q));
    estimation::HeroState h = queue.front();
    queue.pop_front();
    return h;
  };
  b.takeOffAndHover(2.0);
  ControlSetpoint sp;
  sp.mode = ControlMode::Position;
  sp.position_m = {2.0, 0.0, 2.0};
  double max_x = 0.0;
  b.run(sp, 8.0, [&] { max_x = std::max(max_x, b.s.p_world.x()); });
  const double settled_err = maxHoverError(b, sp.position_m, 4.0);
  std::printf("20 ms state latency, 2 m step: overshoot %.3f m, then max error %.4f m\n",
              max_x - 2.0, settled_err);
  EXPECT_LT(max_x - 2.0, 0.15);
  EXPECT_LT(settled_err, 0.05);
}

TEST(FlightModes, AHalfTurnOfYawIsFlownAtTheYawRateLimitInPlace) {
  Bench b;
  b.takeOffAndHover(2.0);
  ControlSetpoint sp;
  sp.mode = ControlMode::Position;
  sp.position_m = {0.0, 0.0, 2.0};
  sp.yaw_rad = std::numbers::pi;  // exactly behind: where the SO(3) error alone gives no torque
  double max_err = 0.0;
  double max_rate = 0.0;
  b.run(sp, 5.0, [&] {
    max_err = std::max(max_err, (b.s.p_world - sp.position_m).norm());
    max_rate = std::max(max_rate, std::abs(b.s.omega_body.z()));
  });
  const Eigen::Matrix3d R = b.s.q_world_body.toRotationMatrix();
  const double yaw_err = wrapAngle(std::atan2(R(1, 0), R(0, 0)) - std::numbers::pi);
  std::printf(
      "yaw half turn: final error %.4f rad, max yaw rate %.3f rad/s, max position error "
      "%.4f m\n",
      yaw_err, max_rate, max_err);
  EXPECT_LT(std::abs(yaw_err), 0.02);
  EXPECT_LT(max_rate, b.fc.params().limits.max_body_rate_rad_s.z() + 0.1);
  EXPECT_LT(max_err, 0.1);
}

// Distance from p to the closed polyline through `corners` (horizontal).
double crossTrack(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& corners) {
  double best = 1e9;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d a = corners[i];
    const Eigen::Vector2d b = corners[(i + 1) % corners.size()];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * (b - a))).norm());
  }
  return best;
}

// Along-track distance, speed and acceleration of a rest-to-rest trapezoidal profile over
// `length` (cruise `v`, acceleration `a`), at time t.
struct Profile {
  double s, v, a;
};
Profile trapezoid(double length, double v, double a, double t) {
  const double t_acc = v / a;
  const double t_cruise = (length - v * t_acc) / v;
  const double t_end = 2.0 * t_acc + t_cruise;
  if (t <= 0.0) return {0.0, 0.0, 0.0};
  if (t < t_acc) return {0.5 * a * t * t, a * t, a};
  if (t < t_acc + t_cruise) return {0.5 * v * t_acc + v * (t - t_acc), v, 0.0};
  if (t < t_end) {
    const double r = t_end - t;
    return {length - 0.5 * a * r * r, a * r, -a};
  }
  return {length, 0.0, 0.0};
}

TEST(FlightModes, SquareOfWaypointsIsTrackedWithBoundedCrossTrackError) {
  Bench b;
  b.takeOffAndHover(2.0);
  // A 4 m square at 2 m height, corner to corner as a planner would hand it over: rest to rest
  // at 1 m/s cruise and 1 m/s^2, with velocity and acceleration fed forward.
  const std::vector<Eigen::Vector2d> corners{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const double cruise = 1.0;
  const double accel = 1.0;
  double max_cross = 0.0;
  double max_along = 0.0;
  double max_z = 0.0;
  for (std::size_t edge = 0; edge < corners.size(); ++edge) {
    const Eigen::Vector2d a = corners[edge];
    const Eigen::Vector2d c = corners[(edge + 1) % corners.size()];
    const Eigen::Vector2d dir = (c - a).normalized();
    const double length = (c - a).norm();
    const int ticks = static_cast<int>((length / cruise + cruise / accel + 0.5) / 0.004);
    for (int i = 0; i < ticks; ++i) {
      const Profile pr = trapezoid(length, cruise, accel, i * 0.004);
      ControlSetpoint sp;
      sp.mode = ControlMode::Position;
      const Eigen::Vector2d ref = a + dir * pr.s;
      sp.position_m = {ref.x(), ref.y(), 2.0};
      sp.velocity_m_s = {pr.v * dir.x(), pr.v * dir.y(), 0.0};
      sp.acceleration_m_s2 = {pr.a * dir.x(), pr.a * dir.y(), 0.0};
      b.tick(sp);
      max_cross = std::max(max_cross, crossTrack(b.s.p_world.head<2>(), corners));
      max_along = std::max(max_along, (b.s.p_world.head<2>() - ref).norm());
      max_z = std::max(max_z, std::abs(b.s.p_world.z() - 2.0));
    }
  }
  ASSERT_FALSE(b.s.crash.has_value());
  std::printf(
      "square 4 m, 1 m/s, 1 m/s^2: max cross-track %.3f m, max tracking %.3f m, max dz "
      "%.3f m\n",
      max_cross, max_along, max_z);
  EXPECT_LT(max_cross, 0.1);
  EXPECT_LT(max_along, 0.15);
  EXPECT_LT(max_z, 0.05);
}

TEST(FlightModes, VelocityInTheHeadingFrameWithYawRateIsTracked) {
  Bench b;
  b.takeOffAndHover(2.0);
  ControlSetpoint sp;
  sp.mode = ControlMode::Velocity;
  sp.velocity_m_s = {1.0, 0.0, 0.0};  // forward
  sp.yaw_rate_rad_s = 0.3;            // a left turn: a circle of 3.3 m radius
  b.run(sp, 4.0);
  double max_err = 0.0;
  double max_yaw_rate_err = 0.0;
  double max_dz = 0.0;
  b.run(sp, 10.0, [&] {
    const Eigen::Matrix3d R = b.s.q_world_body.toRotationMatrix();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector3d want(std::cos(yaw), std::sin(yaw), 0.0);
    max_err = std::max(max_err, (b.s.v_world - want).norm());
    max_yaw_rate_err = std::max(max_yaw_rate_err, std::abs((R * b.s.omega_body).z() - 0.3));
    max_dz = std::max(max_dz, std::abs(b.s.p_world.z() - 2.0));
  });
  std::printf(
      "velocity 1 m/s forward, 0.3 rad/s: max velocity error %.3f m/s, yaw rate %.3f "
      "rad/s, dz %.3f m\n",
      max_err, max_yaw_rate_err, max_dz);
  EXPECT_LT(max_err, 0.15);
  EXPECT_LT(max_yaw_rate_err, 0.05);
  EXPECT_LT(max_dz, 0.3) << "no height loop in Velocity mode, but the vertical velocity loop";
}

TEST(FlightModes, HoverInVelocityModeNeedsNoPositionAndBarelyDrifts) {
  Bench b;
  b.takeOffAndHover(2.0);
  // The Local service's hover: position Bad (NaN here), velocities Good.
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
    h.height_m = std::numeric_limits<double>::quiet_NaN();
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::Velocity;
  const Eigen::Vector3d start = b.s.p_world;
  double max_speed = 0.0;
  b.run(sp, 10.0, [&] { max_speed = std::max(max_speed, b.s.v_world.norm()); });
  const double drift = (b.s.p_world - start).norm();
  std::printf("velocity-mode hover without position: drift %.4f m in 10 s, max speed %.4f m/s\n",
              drift, max_speed);
  EXPECT_EQ(b.fc.status().input_fault, InputFault::None);
  EXPECT_LT(drift, 0.05);
  EXPECT_LT(max_speed, 0.05);
}

// Only the attitude, rates and accelerations (the IMU group) and, optionally, the height.
estimation::HeroState imuOnly(const sim::QuadrotorState& q, bool with_height) {
  estimation::HeroState h = test::heroStateOf(q);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  h.p_world.setConstant(nan);
  if (!with_height) {
    h.height_m = nan;
    h.v_body.setConstant(nan);
  } else {
    // Case 4 of the table: a good vertical velocity, the horizontal one blanked.
    h.v_body.x() = nan;
    h.v_body.y() = nan;
  }
  return h;
}

TEST(FlightModes, AltitudeHoldKeepsHeightWithoutPosition) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::AltitudeHold;
  sp.height_m = 2.5;
  b.run(sp, 5.0);
  double max_dz = 0.0;
  const Eigen::Vector2d start_xy = b.s.p_world.head<2>();
  b.run(sp, 10.0, [&] { max_dz = std::max(max_dz, std::abs(b.s.p_world.z() - 2.5)); });
  const double drift = (b.s.p_world.head<2>() - start_xy).norm();
  std::printf("altitude hold at 2.5 m: max dz %.4f m, horizontal drift %.3f m in 10 s\n", max_dz,
              drift);
  EXPECT_LT(max_dz, 0.05);
  EXPECT_LT(drift, 1.0) << "level attitude: no horizontal loop, but no push either";
  EXPECT_FALSE(b.fc.status().saturation.any());
  EXPECT_EQ(b.fc.status().input_fault, InputFault::None);

  // A commanded tilt: 0.5 m/s^2 forward, the height still held.
  sp.acceleration_m_s2 = {0.5, 0.0, 0.0};
  max_dz = 0.0;
  b.run(sp, 2.0, [&] { max_dz = std::max(max_dz, std::abs(b.s.p_world.z() - 2.5)); });
  EXPECT_GT(b.s.v_world.x(), 0.7);
  EXPECT_LT(max_dz, 0.05);
}

TEST(FlightModes, AltitudeHoldNeedsOnlyHeightAndVerticalVelocity) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, true); };
  ControlSetpoint sp;
  sp.mode = ControlMode::AltitudeHold;
  sp.height_m = 2.0;
  b.run(sp, 8.0);
  EXPECT_NEAR(b.s.p_world.z(), 2.0, 0.05);
  EXPECT_LT(b.s.v_world.head<2>().norm(), 0.2);
  EXPECT_EQ(b.fc.status().input_fault, InputFault::None);
}

TEST(FlightModes, AttitudeLandingFrom2mTouchesDownSoftlyAndSwitchesOff) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, false); };
  ControlSetpoint sp;
  sp.mode = ControlMode::AttitudeLand;
  TimeUs detected_us = -1;
  b.run(sp, 15.0, [&] {
    if (detected_us < 0 && b.fc.status().touchdown_detected) detected_us = b.s.stamp_us;
  });
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  const double speed = b.s.last_touchdown->vertical_speed_m_s;
  const double delay_s = toSeconds(detected_us - b.s.last_touchdown->stamp_us);
  std::printf("attitude landing from 2 m: touchdown at %.3f m/s, detected %.3f s later\n", speed,
              delay_s);
  EXPECT_LT(speed, 0.5);
  EXPECT_GT(speed, 0.1) << "it should not hover above the floor either";
  EXPECT_TRUE(b.fc.status().touchdown_detected);
  EXPECT_GE(delay_s, 0.0);
  EXPECT_LT(delay_s, 0.1);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_FALSE(b.last.motors_armed);
  EXPECT_TRUE(b.s.landed);
}

// A take-off cut short within a second or so (the position lost as it climbs): the attitude
// landing starts just above the floor while climbing. It must brake the climb — started from 0
// m/s (the untrusted velocity), it only slowed it and climbed to 3.5 m — and then find that it is
// down and stop the motors, not sit for ever below hover thrust, sliding (in a campaign run it
// crept 60 s along the floor into the wall).
TEST(FlightModes, AttitudeLandingBegunOnTheFloorFindsItIsDownAndStops) {
  for (const double takeoff_s : {0.9, 1.1, 1.4}) {
    Bench b;
    b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, true); };
    ControlSetpoint to;
    to.mode = ControlMode::Takeoff;
    to.height_m = 1.5;
    to.takeoff_lateral = TakeoffLateral::Level;
    b.run(to, takeoff_s);
    const double height_at_loss = b.s.p_world.z();
    b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, false); };
    ControlSetpoint land;
    land.mode = ControlMode::AttitudeLand;
    double landed_after_s = -1.0, max_height = 0.0;
    b.run(land, 10.0, [&] {
      max_height = std::max(max_height, b.s.p_world.z());
      if (landed_after_s < 0.0 && b.fc.status().landed)
        landed_after_s = toSeconds(b.s.stamp_us) - takeoff_s;
    });
    std::printf(
        "landing after a %.1f s take-off (at %.3f m, airborne %d): landed %.2f s later, "
        "highest %.3f m\n",
        takeoff_s, height_at_loss, b.fc.status().airborne, landed_after_s, max_height);
    ASSERT_FALSE(b.s.crash.has_value());
    EXPECT_TRUE(b.fc.status().landed) << takeoff_s;
    EXPECT_FALSE(b.last.motors_armed) << takeoff_s;
    EXPECT_GT(landed_after_s, 0.0);
    EXPECT_LT(landed_after_s, 6.0) << takeoff_s;
    // The climb it was in is braked (from the commanded climb rate), not carried on to the roof.
    EXPECT_LT(max_height, height_at_loss + 0.5) << takeoff_s;
  }
}

// A vertical-velocity source that is failing reports -0.58 m/s while the vehicle holds its
// height; then it is found out and the attitude landing takes over on the IMU alone. Started from
// that -0.58 m/s, the landing "braked" into a 0.5 m/s climb up to the ceiling; it must not climb at
// all, and still touch down softly.
TEST(FlightModes, AttitudeLandingNeverClimbsOnAFailingStreamsLastVerticalVelocity) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
    h.v_body = q.q_world_body.conjugate() * (q.v_world + Eigen::Vector3d(0.0, 0.0, -0.58));
    return h;
  };
  ControlSetpoint hold;
  hold.mode = ControlMode::AltitudeHold;
  hold.height_m = 2.0;
  b.run(hold, 0.2);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = imuOnly(q, false);
    h.quality = {false, false, false, false, true};
    return h;
  };
  // The hold has already started the vehicle upwards (it believed it was sinking); from here on
  // the landing may only slow that, never add to it.
  const double entry_z = b.s.p_world.z();
  const double entry_vz = b.s.v_world.z();
  double highest = entry_z;
  double fastest_up = entry_vz;
  ControlSetpoint land;
  land.mode = ControlMode::AttitudeLand;
  b.run(land, 20.0, [&] {
    highest = std::max(highest, b.s.p_world.z());
    fastest_up = std::max(fastest_up, b.s.v_world.z());
  });
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf(
      "landing after a failing stream's -0.58 m/s: %.3f m/s up at entry, at most %.3f m/s "
      "after, rose %.3f m, touchdown at %.3f m/s\n",
      entry_vz, fastest_up, highest - entry_z, b.s.last_touchdown->vertical_speed_m_s);
  // (what the motors' spin-down lag adds before the thrust is down to hover)
  EXPECT_LT(fastest_up, std::max(entry_vz, 0.0) + 0.05);
  EXPECT_LT(highest - entry_z, 0.15);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_TRUE(b.fc.status().landed);
}

TEST(FlightModes,
     AttitudeLandingOnABiasedAccelerometerHoldsItsDescentSpeedToTheGoodVerticalVelocity) {
  // HeRO's accelerometer (bias-corrected by its filter) reads 0.4 m/s^2 too much upward: integrated
  // alone, the descent looks ever slower than it is and the landing speeds it up into the floor.
  // While the quality vector vouches for the vertical velocity, the landing follows that instead.
  const auto land = [](double blend_s) {
    Bench b;
    ControllerParams p = b.fc.params();
    p.attitude_land.measured_vz_blend_s = blend_s;
    b.fc = FlightController(p);
    b.takeOffAndHover(2.0);
    b.perceive = [](const sim::QuadrotorState& q) {
      estimation::HeroState h = test::heroStateOf(q);
      h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
      h.quality = {false, true, true, true, true};  // no position; height and velocities Good
      h.a_body = q.q_world_body.conjugate() * (q.a_world + Eigen::Vector3d(0.0, 0.0, 0.4));
      return h;
    };
    ControlSetpoint sp;
    sp.mode = ControlMode::AttitudeLand;
    b.run(sp, 20.0);
    EXPECT_FALSE(b.s.crash.has_value()) << "blend " << blend_s;
    return b.s.last_touchdown ? b.s.last_touchdown->vertical_speed_m_s : 99.0;
  };
  const double accelerometer_only = land(0.0);
  const double blended = land(0.5);
  std::printf("touchdown on a +0.4 m/s^2 accelerometer bias: %.3f m/s alone, %.3f m/s blended\n",
              accelerometer_only, blended);
  EXPECT_GT(accelerometer_only, 0.55);
  EXPECT_LT(blended, 0.4);
}

TEST(FlightModes,
     AttitudeLandingWithoutAVerticalVelocityIntegratesAnAccelerometerCalibratedInFlight) {
  // HeRO's accelerometer reads a vertical bias its filter did not remove. The vehicle hovers 10 s
  // with a Good vertical velocity, then loses it (attitude alone is left) and lands. Integrated
  // raw, a bias of -0.15 m/s^2 makes the 0.3 m/s descent look ever faster: within 2 s the landing
  // is braking a descent the vehicle no longer flies, hovers on its learned hover thrust and
  // never touches down; +0.15 m/s^2 speeds the descent up into the floor. Learned in flight (and
  // taken from before the loss), the bias is subtracted and the landing keeps its 0.3 m/s.
  const auto land = [](double bias_m_s2, double tau_s) {
    Bench b;
    ControllerParams p = b.fc.params();
    p.attitude_land.flight_bias_tau_s = tau_s;
    b.fc = FlightController(p);
    b.perceive = [bias_m_s2](const sim::QuadrotorState& q) {
      estimation::HeroState h = test::heroStateOf(q);
      h.a_body = q.q_world_body.conjugate() * (q.a_world + Eigen::Vector3d(0.0, 0.0, bias_m_s2));
      return h;
    };
    b.takeOffAndHover(2.0, 10.0);
    b.perceive = [bias_m_s2](const sim::QuadrotorState& q) {
      estimation::HeroState h = imuOnly(q, false);
      h.quality = {false, false, false, false, true};
      h.a_body = q.q_world_body.conjugate() * (q.a_world + Eigen::Vector3d(0.0, 0.0, bias_m_s2));
      return h;
    };
    const double start_s = toSeconds(b.s.stamp_us);
    ControlSetpoint sp;
    sp.mode = ControlMode::AttitudeLand;
    b.run(sp, 20.0);
    EXPECT_FALSE(b.s.crash.has_value()) << "bias " << bias_m_s2 << ", tau " << tau_s;
    struct Landing {
      bool touched = false;
      double speed_m_s = 0.0, after_s = 0.0;
    };
    if (!b.s.last_touchdown || toSeconds(b.s.last_touchdown->stamp_us) < start_s) return Landing{};
    return Landing{true, b.s.last_touchdown->vertical_speed_m_s,
                   toSeconds(b.s.last_touchdown->stamp_us) - start_s};
  };
  for (const double bias : {-0.15, 0.15}) {
    const auto raw = land(bias, 0.0);
    const auto calibrated = land(bias, 2.0);
    std::printf(
        "landing without v_z on a %+.2f m/s^2 accelerometer bias: raw %s %.3f m/s after %.1f s, "
        "calibrated in flight %.3f m/s after %.1f s\n",
        bias, raw.touched ? "touched down at" : "never touched down,", raw.speed_m_s, raw.after_s,
        calibrated.speed_m_s, calibrated.after_s);
    if (bias < 0.0) {
      EXPECT_FALSE(raw.touched);
    } else {
      EXPECT_GT(raw.speed_m_s, 0.5);
    }
    ASSERT_TRUE(calibrated.touched) << bias;
    EXPECT_LT(calibrated.speed_m_s, 0.4) << bias;
    EXPECT_LT(calibrated.after_s, 2.0 / 0.3 + 3.0) << bias;
  }
}

TEST(FlightModes, AttitudeLandingAfterAPositionJumpStartsFromTheVelocityBeforeIt) {
  // Climbing to 2.5 m, the stream's last window puts the position 1.5 m higher than it is and its
  // velocity 1 m/s lower: the position loop commands a fast descent for 0.1 s, then the stream is
  // failed and the landing starts with no vouched velocity. Taken from that command, the vehicle
  // "is descending fast", the landing brakes, and the vehicle, truly still climbing, climbs on into
  // the roof. From the last vouched vertical velocity (0.5 s before), carried forward with the
  // accelerometer, it stops the climb.
  Bench b;
  b.takeOffAndHover(1.0);
  ControlSetpoint climb;
  climb.mode = ControlMode::Position;
  climb.position_m = {0.0, 0.0, 2.5};
  b.run(climb, 0.8);
  ASSERT_GT(b.s.v_world.z(), 0.3);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world.z() += 1.5;
    h.v_body = q.q_world_body.conjugate() * (q.v_world - Eigen::Vector3d(0.0, 0.0, 1.0));
    return h;
  };
  b.run(climb, 0.1);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = imuOnly(q, false);
    h.quality = {false, false, false, false, true};
    return h;
  };
  const double entry_z = b.s.p_world.z();
  const double climb_vz = b.s.v_world.z();
  double highest = entry_z;
  ControlSetpoint land;
  land.mode = ControlMode::AttitudeLand;
  b.run(land, 20.0, [&] { highest = std::max(highest, b.s.p_world.z()); });
  std::printf("landing begun climbing at %.2f m/s after a 1.5 m position jump: rose %.3f m\n",
              climb_vz, highest - entry_z);
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  // No more than the descent-speed reference's ramp from the true climb allows
  // (v^2 / (2 descent_accel_m_s2)); from the command or the failing window it climbs on.
  const double ramp = b.fc.params().attitude_land.descent_accel_m_s2;
  EXPECT_LT(highest - entry_z, climb_vz * climb_vz / (2.0 * ramp));
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
}

TEST(FlightModes, AttitudeLandingWhileMovingOverARoughFloorStaysDown) {
  // Touching down at 0.7 m/s over a rough floor (0.3 m bumps every 3 m, as a landing after a lost
  // stream may): in the spin-down the floor falls away behind a bump and catches the vehicle again.
  // The touchdown's own step carries the floor's reaction; left out of the landing's vertical
  // velocity, the landing took the hop for the fall it had stopped, withdrew the touchdown and
  // braked that "fall" into a climb (here 5-6 m; the campaign's VIO-only seed 31 climbed 3.5 m
  // into the roof at 0.6 m/s).
  for (const double cruise_s : {3.0, 3.25}) {
    Bench b;
    b.quad = sim::Quadrotor(
        b.qp,
        sim::VehicleWorld{
            [](double x, double) { return 0.3 * std::sin(2.0 * std::numbers::pi * x / 3.0); }, {}});
    b.s = b.quad.restingAt(0.0, 0.0, 0.0);
    b.takeOffAndHover(1.5);
    ControlSetpoint cruise;
    cruise.mode = ControlMode::Velocity;
    cruise.velocity_m_s = {0.7, 0.0, 0.0};
    b.run(cruise, cruise_s);
    b.perceive = [](const sim::QuadrotorState& q) {
      estimation::HeroState h = imuOnly(q, false);
      h.quality = {false, false, false, false, true};
      return h;
    };
    ControlSetpoint land;
    land.mode = ControlMode::AttitudeLand;
    std::optional<double> touchdown_z;
    double rose_m = 0.0;
    double hardest = 0.0;  // of every contact
    b.run(land, 15.0, [&] {
      if (!touchdown_z && b.s.on_floor) touchdown_z = b.s.p_world.z();
      if (touchdown_z) rose_m = std::max(rose_m, b.s.p_world.z() - *touchdown_z);
      if (b.s.last_touchdown) hardest = std::max(hardest, b.s.last_touchdown->vertical_speed_m_s);
    });
    ASSERT_FALSE(b.s.crash.has_value()) << cruise_s;
    ASSERT_TRUE(touchdown_z.has_value()) << cruise_s;
    std::printf(
        "landing at 0.7 m/s over 0.3 m bumps (after %.2f s of cruise): %u touchdown withdrawals, "
        "rose %.3f m after the first touchdown, hardest contact %.3f m/s\n",
        cruise_s, b.fc.status().touchdown_aborts, rose_m, hardest);
    EXPECT_LT(rose_m, 0.35) << cruise_s;  // at most the bump it slides up
    // Sliding down a bump's far side (up to 0.4 m/s down) the floor falls away faster than the
    // touchdown left the landing: the touchdown is withdrawn and made again lower down, softly.
    EXPECT_LT(hardest, 0.5) << cruise_s;
    EXPECT_TRUE(b.fc.status().landed) << cruise_s;
  }
}

// A blind landing drifts (HeRO's attitude 1 deg off level: the vehicle accelerates at ~0.17
// m/s^2 and touches down sliding at ~0.5 m/s), and the floor drops one voxel (0.1 m) just past
// the touchdown, as a mine's voxel floor does. The campaign's HeRO seed 59 touched down at 0.33
// m/s, slid 0.13 m off such a step in the spin-down and hit the lower floor at 1.07 m/s. Every
// contact of the landing stays below 0.5 m/s, wherever the step is.
TEST(FlightModes, AttitudeLandingSlidingOffAVoxelStepTouchesDownSoftly) {
  const auto land = [](double step_x, double* touchdown_x) {
    Bench b;
    b.quad = sim::Quadrotor(
        b.qp,
        sim::VehicleWorld{[step_x](double x, double) { return x < step_x ? 0.0 : -0.1; }, {}});
    b.s = b.quad.restingAt(0.0, 0.0, 0.0);
    b.takeOffAndHover(1.0, 2.0);
    b.perceive = [](const sim::QuadrotorState& q) {
      estimation::HeroState h = imuOnly(q, false);
      h.q_world_body = q.q_world_body *
                       Eigen::AngleAxisd(-1.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY());
      h.quality = {false, false, false, false, true};
      return h;
    };
    ControlSetpoint sp;
    sp.mode = ControlMode::AttitudeLand;
    double hardest = 0.0;
    TimeUs last_stamp = -1;
    b.run(sp, 15.0, [&] {
      if (b.s.last_touchdown && b.s.last_touchdown->stamp_us != last_stamp) {
        last_stamp = b.s.last_touchdown->stamp_us;
        if (touchdown_x && *touchdown_x == 0.0) *touchdown_x = b.s.p_world.x();
        hardest = std::max(hardest, b.s.last_touchdown->vertical_speed_m_s);
      }
    });
    EXPECT_FALSE(b.s.crash.has_value());
    EXPECT_TRUE(b.fc.status().landed);
    return hardest;
  };
  double touchdown_x = 0.0;
  const double flat = land(1e9, &touchdown_x);
  std::printf("drifting attitude landing on a flat floor: touchdown at x=%.3f m, %.3f m/s\n",
              touchdown_x, flat);
  ASSERT_GT(touchdown_x, 0.5) << "the landing drifts";
  for (const double ahead : {0.02, 0.05, 0.08, 0.11, 0.14, 0.17, 0.2, 0.25, 0.3}) {
    const double hardest = land(touchdown_x + ahead, nullptr);
    std::printf("  a 0.1 m step down %.2f m past the touchdown: hardest contact %.3f m/s\n", ahead,
                hardest);
    EXPECT_LT(hardest, 0.5) << ahead;
  }
}

TEST(FlightModes, AttitudeLandingWithVibrationNoiseDetectsNoFalseTouchdown) {
  Bench b;
  b.takeOffAndHover(2.0);
  // Rotor vibration on the accelerometer: 1 m/s^2 white noise per axis (fixed seed).
  std::mt19937 rng(11);
  std::normal_distribution<double> vib(0.0, 1.0);
  b.perceive = [&](const sim::QuadrotorState& q) {
    estimation::HeroState h = imuOnly(q, false);
    h.a_body += Eigen::Vector3d(vib(rng), vib(rng), vib(rng));
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::AttitudeLand;
  TimeUs detected_us = -1;
  b.run(sp, 15.0, [&] {
    if (detected_us < 0 && b.fc.status().touchdown_detected) detected_us = b.s.stamp_us;
  });
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  const double delay_s = toSeconds(detected_us - b.s.last_touchdown->stamp_us);
  std::printf("attitude landing, 1 m/s^2 vibration: touchdown at %.3f m/s, detected %.3f s later\n",
              b.s.last_touchdown->vertical_speed_m_s, delay_s);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_GE(delay_s, 0.0) << "a false touchdown in the air";
  EXPECT_LT(delay_s, 0.1);
  EXPECT_EQ(b.fc.status().touchdown_aborts, 0u) << "the vibration in the spin-down is no fall";
  EXPECT_TRUE(b.fc.status().landed);
}

TEST(FlightModes, AFalseTouchdownInTheAirIsWithdrawnAndTheLandingResumes) {
  Bench b;
  b.takeOffAndHover(2.0);
  // One bump on the accelerometer, 1.5 s into the descent (about 1.6 m up): a touchdown signature.
  int tick = 0;
  b.perceive = [&](const sim::QuadrotorState& q) {
    estimation::HeroState h = imuOnly(q, false);
    if (tick++ == 375) h.a_body.z() += 30.0;
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::AttitudeLand;
  double min_z_at_abort = -1.0;
  b.run(sp, 15.0, [&] {
    if (min_z_at_abort < 0.0 && b.fc.status().touchdown_aborts > 0) {
      min_z_at_abort = b.s.p_world.z();
    }
  });
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf("false touchdown at 1.6 m: withdrawn at z=%.2f m, touchdown at %.3f m/s\n",
              min_z_at_abort, b.s.last_touchdown->vertical_speed_m_s);
  EXPECT_EQ(b.fc.status().touchdown_aborts, 1u);
  EXPECT_GT(min_z_at_abort, 1.0) << "withdrawn in the air, well above the floor";
  // The bump (0.12 m/s in its step) is taken for a floor's reaction, which a real touchdown's is
  // (AttitudeLandingWhileMovingOverARoughFloorStaysDown): the landing, withdrawn, believes its
  // descent 0.12 m/s slower than it is. Withdrawn once it falls 0.3 m/s faster than the touchdown
  // left it, with the thrust back at once, it touches down at 0.40 m/s (0.66 m/s when the
  // withdrawal waited for a fall 0.3 m/s faster than the descent speed and blended the thrust
  // back over 0.2 s).
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_TRUE(b.s.landed);
}

TEST(FlightModes, AttitudeLandingWithoutAccelerometerUsesTheContactFlag) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = imuOnly(q, false);
    h.a_body.setConstant(std::numeric_limits<double>::quiet_NaN());
    return h;
  };
  b.pass_contact = true;
  ControlSetpoint sp;
  sp.mode = ControlMode::AttitudeLand;
  b.run(sp, 15.0);
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf("attitude landing, feed-forward only: touchdown at %.3f m/s\n",
              b.s.last_touchdown->vertical_speed_m_s);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_TRUE(b.fc.status().touchdown_detected);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_TRUE(b.s.landed);
}

TEST(FlightModes, TenPercentHeavierThanModelledStillHoversAndLandsSoftly) {
  Bench b;
  sim::QuadrotorParams heavy = b.qp;
  heavy.mass_kg *= 1.1;  // a payload the model does not know about
  b.quad = sim::Quadrotor(heavy, sim::VehicleWorld{sim::flatFloor(0.0), {}});
  b.s = b.quad.restingAt(0.0, 0.0);
  b.takeOffAndHover(2.0, 8.0);
  const double max_err = maxHoverError(b, {0.0, 0.0, 2.0}, 5.0);
  const double learned = b.fc.status().hover_thrust_n;
  EXPECT_LT(max_err, 0.1);
  EXPECT_NEAR(learned, heavy.mass_kg * heavy.gravity_m_s2, 0.05 * heavy.mass_kg)
      << "the vertical integral learned the weight";
  b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, false); };
  ControlSetpoint sp;
  sp.mode = ControlMode::AttitudeLand;
  b.run(sp, 15.0);
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf(
      "10%% heavier: hover error %.4f m, learned hover %.3f N (true %.3f N), attitude "
      "landing touchdown %.3f m/s\n",
      max_err, learned, heavy.mass_kg * heavy.gravity_m_s2, b.s.last_touchdown->vertical_speed_m_s);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_TRUE(b.fc.status().landed);
}

TEST(FlightModes, OpenLoopLandingFrom2mIgnoresTheStateAndReachesTheFloor) {
  Bench b;
  b.takeOffAndHover(2.0);
  // Nothing is trusted: the state is garbage and says so.
  b.perceive = test::garbageStateOf;
  ControlSetpoint sp;
  sp.mode = ControlMode::OpenLoopLand;
  bool finite = true;
  b.run(sp, 20.0, [&] {
    finite = finite && std::isfinite(b.last.thrust_n) && b.last.torque_body_nm.allFinite();
  });
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf("open-loop landing from 2 m: touchdown at %.3f m/s at t=%.2f s\n",
              b.s.last_touchdown->vertical_speed_m_s, toSeconds(b.s.last_touchdown->stamp_us));
  EXPECT_TRUE(finite);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.8);
  EXPECT_FALSE(b.last.motors_armed);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_TRUE(b.s.landed);
  EXPECT_LT(test::tiltOf(b.s), 0.05);
}

TEST(FlightModes, A20mStepStaysWithinTiltAndSpeedLimits) {
  Bench b;
  // A tilt limit below what the acceleration limit asks for, so both limits are exercised.
  ControllerParams params = test::paramsFor(b.qp);
  params.limits.max_tilt_rad = 0.2;
  b.fc = FlightController(params);
  b.takeOffAndHover(2.0);
  const Limits& lim = b.fc.params().limits;
  ControlSetpoint sp;
  sp.mode = ControlMode::Position;
  sp.position_m = {20.0, 0.0, 4.0};
  double max_tilt = 0.0;
  double max_speed_xy = 0.0;
  double max_climb = 0.0;
  bool saw_speed_sat = false;
  bool saw_tilt_sat = false;
  b.run(sp, 20.0, [&] {
    max_tilt = std::max(max_tilt, test::tiltOf(b.s));
    max_speed_xy = std::max(max_speed_xy, b.s.v_world.head<2>().norm());
    max_climb = std::max(max_climb, b.s.v_world.z());
    saw_speed_sat = saw_speed_sat || b.fc.status().saturation.speed_xy;
    saw_tilt_sat = saw_tilt_sat || b.fc.status().saturation.tilt;
  });
  std::printf(
      "20 m step: max tilt %.1f deg, max speed %.3f m/s, max climb %.3f m/s, final error "
      "%.3f m\n",
      max_tilt * 180.0 / std::numbers::pi, max_speed_xy, max_climb,
      (b.s.p_world - sp.position_m).norm());
  EXPECT_TRUE(saw_speed_sat);
  EXPECT_TRUE(saw_tilt_sat);
  EXPECT_LT(max_tilt, lim.max_tilt_rad + 0.02);
  EXPECT_LT(max_speed_xy, lim.max_speed_xy_m_s + 0.05);
  EXPECT_LT(max_climb, lim.max_climb_m_s + 0.05);
  EXPECT_LT((b.s.p_world - sp.position_m).norm(), 0.1);
}

TEST(FlightModes, PositionToVelocityToAltitudeHoldIsBumplessWhileMoving) {
  Bench b;
  b.takeOffAndHover(2.0);
  // Cruising at 1 m/s along x in Position mode (a moving reference with velocity feed-forward),
  // then Velocity at the same 1 m/s, then AltitudeHold (level: it coasts).
  const double speed = 1.0;
  double ref_x = 0.0;
  ControlSetpoint pos;
  pos.mode = ControlMode::Position;
  pos.velocity_m_s = {speed, 0.0, 0.0};
  ControlSetpoint vel;
  vel.mode = ControlMode::Velocity;
  vel.velocity_m_s = {speed, 0.0, 0.0};
  ControlSetpoint alt;
  alt.mode = ControlMode::AltitudeHold;
  alt.height_m = 2.0;
  double max_dthrust = 0.0;
  double max_dz = 0.0;
  double max_rate = 0.0;
  double prev = b.last.thrust_n;
  const auto watch = [&] {
    max_dthrust = std::max(max_dthrust, std::abs(b.last.thrust_n - prev));
    prev = b.last.thrust_n;
    max_dz = std::max(max_dz, std::abs(b.s.p_world.z() - 2.0));
    max_rate = std::max(max_rate, b.s.omega_body.head<2>().norm());
  };
  // Speed up gently in Position mode first (not measured: that is a manoeuvre, not a switch).
  for (int i = 0; i < 1500; ++i) {
    const double v = speed * std::min(1.0, i / 1000.0);
    ref_x += v * 0.004;
    pos.position_m = {ref_x, 0.0, 2.0};
    pos.velocity_m_s = {v, 0.0, 0.0};
    b.tick(pos);
  }
  prev = b.last.thrust_n;
  for (int i = 0; i < 250; ++i) {
    ref_x += speed * 0.004;
    pos.position_m = {ref_x, 0.0, 2.0};
    b.tick(pos);
    watch();
  }
  const double v_before = b.s.v_world.x();
  b.run(vel, 3.0, watch);
  EXPECT_EQ(b.fc.status().active, ControlMode::Velocity);
  EXPECT_NEAR(b.s.v_world.x(), v_before, 0.05) << "the switch did not change the speed";
  const double rate_until_velocity = max_rate;
  b.run(alt, 3.0, watch);
  EXPECT_EQ(b.fc.status().active, ControlMode::AltitudeHold);
  std::printf(
      "Position->Velocity->AltitudeHold at 1 m/s: max thrust step %.4f N per tick, max dz %.4f "
      "m, max roll/pitch rate %.3f rad/s (%.3f up to Velocity)\n",
      max_dthrust, max_dz, max_rate, rate_until_velocity);
  EXPECT_LT(max_dthrust, 0.2);
  EXPECT_LT(max_dz, 0.05);
  EXPECT_LT(max_rate, 0.2);
}

TEST(FlightModes, LevelTakeoffNeedsNoPosition) {
  Bench b;
  b.perceive = [](const sim::QuadrotorState& q) { return imuOnly(q, true); };
  ControlSetpoint sp;
  sp.mode = ControlMode::Takeoff;
  sp.takeoff_lateral = TakeoffLateral::Level;
  sp.height_m = 1.5;
  sp.climb_rate_m_s = 0.8;
  double max_climb = 0.0;
  b.run(sp, 6.0, [&] { max_climb = std::max(max_climb, b.s.v_world.z()); });
  EXPECT_EQ(b.fc.status().input_fault, InputFault::None);
  EXPECT_TRUE(b.fc.status().takeoff_complete);
  EXPECT_NEAR(b.s.p_world.z(), 1.5, 0.05);
  EXPECT_GT(max_climb, 0.7) << "the setpoint's climb rate is used";
  EXPECT_LT(b.s.p_world.head<2>().norm(), 0.05) << "level: no reason to move";
}

TEST(FlightModes, NanStateInPositionHoldsLevelThenLandsByItself) {
  Bench b;
  b.takeOffAndHover(2.0);
  // The position goes NaN; the attitude stays good.
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.p_world.x() = std::numeric_limits<double>::quiet_NaN();
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::Position;
  sp.position_m = {0.0, 0.0, 2.0};
  sp.acceleration_m_s2 = {1.0, 0.0, 0.0};  // a feed-forward the fallback landing must not fly
  b.tick(sp);
  const ControllerStatus first = b.fc.status();
  EXPECT_EQ(first.input_fault, InputFault::PositionNonFinite);
  EXPECT_TRUE(b.last.motors_armed);
  EXPECT_TRUE(std::isfinite(b.last.thrust_n));
  EXPECT_TRUE(b.last.torque_body_nm.allFinite());
  EXPECT_NEAR(b.last.thrust_n, first.hover_thrust_n, 0.05) << "holds on the hover thrust";
  bool all_finite = true;
  double max_tilt = 0.0;
  b.run(sp, 15.0, [&] {
    all_finite = all_finite && std::isfinite(b.last.thrust_n) && b.last.torque_body_nm.allFinite();
    max_tilt = std::max(max_tilt, test::tiltOf(b.s));
  });
  EXPECT_LT(max_tilt, 0.01) << "held and landed level";
  EXPECT_TRUE(all_finite);
  EXPECT_TRUE(b.fc.status().fallback_landing);
  EXPECT_EQ(b.fc.status().active, ControlMode::AttitudeLand);
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_FALSE(b.last.motors_armed);
}

TEST(FlightModes, NanAttitudeInFlightFallsBackToOpenLoopLanding) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.q_world_body.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::Velocity;
  b.tick(sp);
  EXPECT_EQ(b.fc.status().input_fault, InputFault::AttitudeNonFinite);
  EXPECT_EQ(b.last.torque_body_nm, Eigen::Vector3d::Zero()) << "no attitude, no torque";
  b.run(sp, 20.0);
  EXPECT_EQ(b.fc.status().active, ControlMode::OpenLoopLand);
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.8);
  EXPECT_TRUE(b.fc.status().landed);
}

TEST(FlightModes, NanStateOnTheFloorNeverArms) {
  Bench b;
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = test::heroStateOf(q);
    h.height_m = std::numeric_limits<double>::quiet_NaN();
    h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
    return h;
  };
  ControlSetpoint sp;
  sp.mode = ControlMode::Takeoff;
  sp.height_m = 2.0;
  b.run(sp, 3.0);
  EXPECT_EQ(b.fc.status().input_fault, InputFault::HeightNonFinite);
  EXPECT_FALSE(b.last.motors_armed);
  EXPECT_TRUE(b.s.landed);
}

}  // namespace
}  // namespace hero::controllers
