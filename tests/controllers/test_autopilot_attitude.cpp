// The autopilot's own attitude (controllers/attitude_estimator.hpp) and the flight controller on
// it: the estimator follows HeRO's attitude while aided and learns its gyro bias, carries on alone
// on the gyro, and the open-loop landing flown on it from cruise levels, brakes and touches down
// softly — where the open-loop landing without it holds zero torque.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "closed_loop.hpp"
#include "controllers/attitude_estimator.hpp"
#include "estimation/imu/so3.hpp"

using namespace hero;
using namespace hero::controllers;
using test::Bench;

namespace {

constexpr TimeUs kImuPeriodUs = 5'000;

const Eigen::Vector3d kGyroBias(0.006, -0.008, 0.004);
const Eigen::Vector3d kAccelBias(0.05, 0.04, -0.06);

// What the autopilot's IMU reads of a true state: rate and specific force plus turn-on biases.
estimation::ImuSample imuOf(const sim::QuadrotorState& s, double g) {
  estimation::ImuSample m;
  m.stamp_us = s.stamp_us;
  m.gyro_rad_s = s.omega_body + kGyroBias;
  m.accel_m_s2 = s.q_world_body.conjugate() * (s.a_world + Eigen::Vector3d(0, 0, g)) + kAccelBias;
  return m;
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return estimation::so3::angleOf(a.conjugate() * b);
}

// What HeRO hands the autopilot while it vouches for its state: the true attitude, specific
// force and (when `with_velocity`) velocity.
AttitudeAid aidFromTruth(const sim::QuadrotorState& s, double g, bool with_velocity) {
  const estimation::HeroState h = test::heroStateOf(s);
  AttitudeAid aid;
  aid.q_world_body = h.q_world_body;
  aid.has_velocity = with_velocity;
  aid.v_world = s.v_world;
  aid.has_specific_force = true;
  aid.specific_force_body = h.a_body + h.q_world_body.conjugate() * Eigen::Vector3d(0, 0, g);
  return aid;
}

}  // namespace

TEST(AutopilotAttitude, FollowsTheAidLearnsItsGyroBiasAndCarriesOnAlone) {
  AttitudeEstimator est;
  const double yaw_rate = 0.2;
  const auto truth = [&](TimeUs t) {
    const double s = toSeconds(t);
    // Level, turning, with a slow roll wobble.
    return Eigen::Quaterniond(
        estimation::so3::yawRotation(yaw_rate * s) *
        Eigen::AngleAxisd(0.05 * std::sin(0.5 * s), Eigen::Vector3d::UnitX()));
  };
  const auto rate = [&](TimeUs t) {
    const double s = toSeconds(t);
    const Eigen::Quaterniond roll(
        Eigen::AngleAxisd(0.05 * std::sin(0.5 * s), Eigen::Vector3d::UnitX()));
    return Eigen::Vector3d(Eigen::Vector3d(0.025 * std::cos(0.5 * s), 0, 0) +
                           roll.conjugate() * Eigen::Vector3d(0, 0, yaw_rate));
  };
  TimeUs t = 0;
  const auto read = [&] {
    estimation::ImuSample m;
    m.stamp_us = t;
    m.gyro_rad_s = rate(t) + kGyroBias;
    m.accel_m_s2 = truth(t).conjugate() * Eigen::Vector3d(0, 0, 9.81) + kAccelBias;
    est.addImu(m);
  };
  EXPECT_FALSE(est.output(0).valid);
  for (; t <= 60'000'000; t += kImuPeriodUs) {
    AttitudeAid aid;
    aid.q_world_body = truth(t);
    est.aid(aid);
    read();
  }
  ASSERT_TRUE(est.output(t - kImuPeriodUs).valid);
  EXPECT_LT(angleBetween(est.output(t).q_world_body, truth(t - kImuPeriodUs)), 0.002);
  EXPECT_LT((est.gyroBias() - kGyroBias).norm(), 5e-4) << est.gyroBias().transpose();
  // Alone for 20 s: the gyro with its learnt bias.
  double worst = 0.0;
  for (const TimeUs end = t + 20'000'000; t <= end; t += kImuPeriodUs) {
    read();
    worst = std::max(worst, angleBetween(est.output(t).q_world_body, truth(t)));
  }
  std::printf("autopilot attitude alone for 20 s: worst error %.4f rad\n", worst);
  EXPECT_LT(worst, 0.02);
  // Silence: not valid any more.
  EXPECT_FALSE(est.output(t + 100'000).valid);
}

TEST(AutopilotAttitude, OpenLoopLandingFromCruiseOnItLevelsBrakesAndTouchesDownSoftly) {
  Bench b;
  AttitudeEstimator est;
  const double g = b.qp.gravity_m_s2;
  bool hero_good = true;
  // The autopilot's IMU reads at the controller's rate here (the bench's 250 Hz): a reading of
  // the state at a tick, as the mean of its period would be.
  b.autopilot = [&] {
    {
      if (hero_good) est.aid(aidFromTruth(b.s, g, true));
      est.addImu(imuOf(b.s, g));
    }
    return est.output(b.s.stamp_us);
  };
  b.takeOffAndHover(2.0, 10.0);
  ControlSetpoint cruise;
  cruise.mode = ControlMode::Velocity;
  cruise.velocity_m_s = {1.0, 0.0, 0.0};
  b.run(cruise, 6.0);
  ASSERT_GT(b.s.v_world.x(), 0.9);

  // Every IMU HeRO reads is lost: nothing of HeRO's is trusted.
  hero_good = false;
  b.perceive = test::garbageStateOf;
  ControlSetpoint land;
  land.mode = ControlMode::OpenLoopLand;
  const double x0 = b.s.p_world.x();
  double max_tilt = 0.0, speed_at_touchdown = -1.0;
  b.run(land, 20.0, [&] {
    max_tilt = std::max(max_tilt, test::tiltOf(b.s));
    if (speed_at_touchdown < 0.0 && b.s.last_touchdown)
      speed_at_touchdown = b.s.v_world.head<2>().norm();
  });
  ASSERT_FALSE(b.s.crash.has_value());
  ASSERT_TRUE(b.s.last_touchdown.has_value());
  std::printf(
      "open-loop landing from 1 m/s cruise on the autopilot's attitude: touchdown %.3f m/s "
      "vertical, %.3f m/s horizontal, %.2f m after the IMU loss, max tilt %.3f rad\n",
      b.s.last_touchdown->vertical_speed_m_s, speed_at_touchdown, b.s.p_world.x() - x0, max_tilt);
  EXPECT_LT(b.s.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_LT(speed_at_touchdown, 0.2);
  EXPECT_LT(b.s.p_world.x() - x0, 2.0);  // braked, not coasting down the drift
  EXPECT_LT(max_tilt, 0.25);
  EXPECT_TRUE(b.fc.status().landed);
  EXPECT_FALSE(b.last.motors_armed);
  EXPECT_LT(test::tiltOf(b.s), 0.05);
}

TEST(AutopilotAttitude, AnAttitudeLandingWithoutAVelocityBrakesOnTheAutopilotsOwn) {
  // HeRO keeps its attitude but every velocity source is gone (the flow's range finder dropped
  // out after a blast had blinded the cameras and the LiDAR): the attitude landing has nothing of
  // HeRO's to damp the cruise on. With the autopilot's dead-reckoned velocity it brakes; without
  // it, it coasts down the drift at cruise speed (a campaign run hit the side wall at 0.81 m/s).
  const auto land = [](bool with_autopilot) {
    Bench b;
    AttitudeEstimator est;
    const double g = b.qp.gravity_m_s2;
    bool hero_velocity = true;
    if (with_autopilot) {
      b.autopilot = [&] {
        est.aid(aidFromTruth(b.s, g, hero_velocity));
        est.addImu(imuOf(b.s, g));
        return est.output(b.s.stamp_us);
      };
    }
    b.takeOffAndHover(2.0, 10.0);
    ControlSetpoint cruise;
    cruise.mode = ControlMode::Velocity;
    cruise.velocity_m_s = {1.0, 0.0, 0.0};
    b.run(cruise, 6.0);
    EXPECT_GT(b.s.v_world.x(), 0.9);
    hero_velocity = false;
    b.perceive = [](const sim::QuadrotorState& q) {
      estimation::HeroState h = test::heroStateOf(q);
      h.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());
      h.v_body.setConstant(std::numeric_limits<double>::quiet_NaN());
      h.height_m = std::numeric_limits<double>::quiet_NaN();
      h.quality = {false, false, false, false, true};
      return h;
    };
    ControlSetpoint sp;
    sp.mode = ControlMode::AttitudeLand;
    const double x0 = b.s.p_world.x();
    b.run(sp, 20.0);
    EXPECT_FALSE(b.s.crash.has_value());
    EXPECT_TRUE(b.s.last_touchdown.has_value());
    return b.s.p_world.x() - x0;
  };
  const double coasted = land(false);
  const double braked = land(true);
  std::printf(
      "attitude landing from 1 m/s cruise without a velocity: %.2f m coasting, %.2f m "
      "braked on the autopilot's velocity\n",
      coasted, braked);
  EXPECT_GT(coasted, 3.0);
  EXPECT_LT(braked, 2.0);
}
