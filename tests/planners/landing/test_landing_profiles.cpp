// The landing profiles flying the real flight controller and the simulated quadrotor (the
// controllers' closed-loop bench): the attitude landing brakes a moving vehicle before its level
// descent, skips the braking without a good velocity, reports Landed from the controller's
// touchdown, Failed when the attitude goes Bad or no touchdown comes; the open-loop landing
// reaches the floor on nothing but the thrust profile.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "planners/landing/attitude_landing.hpp"
#include "planners/landing/open_loop_landing.hpp"
#include "tests/controllers/closed_loop.hpp"

namespace hero::planners {
namespace {

using controllers::ControlMode;
using controllers::ControlSetpoint;
using controllers::test::Bench;

// Hover at 2 m, then 1 m/s sideways for 3 s: the landing starts moving.
void moveSideways(Bench& b) {
  b.takeOffAndHover(2.0);
  ControlSetpoint v;
  v.mode = ControlMode::Velocity;
  v.velocity_m_s = {0.0, 1.0, 0.0};
  b.run(v, 3.0);
}

struct Flown {
  double touchdown_horizontal_m_s = std::numeric_limits<double>::quiet_NaN();
  double touchdown_vertical_m_s = std::numeric_limits<double>::quiet_NaN();
  bool braked = false;
  LandingStatus status = LandingStatus::NotStarted;
};

template <typename Profile>
Flown land(Bench& b, Profile& profile, double seconds = 25.0) {
  Flown f;
  profile.start(b.s.stamp_us);
  const int ticks = static_cast<int>(seconds / toSeconds(controllers::test::kTickUs));
  for (int i = 0; i < ticks && !b.s.crash; ++i) {
    const ControlSetpoint sp = profile.step(b.perceive(b.s), b.s.stamp_us, b.fc.status());
    if (sp.mode == ControlMode::Velocity) f.braked = true;
    const bool was_on_floor = b.s.on_floor;
    b.tick(sp);
    if (!was_on_floor && b.s.on_floor && std::isnan(f.touchdown_horizontal_m_s)) {
      f.touchdown_horizontal_m_s = b.s.v_world.head<2>().norm();
    }
    if (profile.status() != LandingStatus::Landing) break;
  }
  f.status = profile.status();
  if (b.s.last_touchdown) f.touchdown_vertical_m_s = b.s.last_touchdown->vertical_speed_m_s;
  return f;
}

TEST(AttitudeLanding, BrakesAMovingVehicleThenLandsLevelAndReportsLanded) {
  Bench braking;
  moveSideways(braking);
  AttitudeLanding profile;
  const Flown with = land(braking, profile);
  ASSERT_FALSE(braking.s.crash.has_value());
  EXPECT_TRUE(with.braked);
  EXPECT_EQ(with.status, LandingStatus::Landed);
  EXPECT_EQ(profile.phase(), AttitudeLanding::Phase::Done);
  EXPECT_TRUE(braking.s.landed);
  EXPECT_FALSE(braking.last.motors_armed);

  // The same landing without the braking touches down still sliding.
  Bench sliding;
  moveSideways(sliding);
  AttitudeLandingParams no_brake;
  no_brake.max_brake_s = 0.0;
  no_brake.damping_per_s = 0.0;
  AttitudeLanding level_only(no_brake);
  const Flown without = land(sliding, level_only);
  EXPECT_FALSE(without.braked);
  EXPECT_EQ(without.status, LandingStatus::Landed);
  std::printf(
      "attitude landing from 1 m/s sideways: touchdown horizontal %.3f m/s braked, %.3f "
      "m/s not; vertical %.3f / %.3f m/s\n",
      with.touchdown_horizontal_m_s, without.touchdown_horizontal_m_s, with.touchdown_vertical_m_s,
      without.touchdown_vertical_m_s);
  EXPECT_LT(with.touchdown_horizontal_m_s, 0.2);
  EXPECT_GT(without.touchdown_horizontal_m_s, 2.0 * with.touchdown_horizontal_m_s);
  EXPECT_LT(with.touchdown_vertical_m_s, 0.5);
}

TEST(AttitudeLanding, WithoutAGoodHorizontalVelocityItDescendsAtOnce) {
  Bench b;
  moveSideways(b);
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = controllers::test::heroStateOf(q);
    h.quality.vxy = false;
    return h;
  };
  AttitudeLanding profile;
  const ControlSetpoint first = profile.step(b.perceive(b.s), b.s.stamp_us, b.fc.status());
  EXPECT_EQ(first.mode, ControlMode::AttitudeLand);
  EXPECT_EQ(profile.phase(), AttitudeLanding::Phase::Descending);
  const Flown f = land(b, profile);
  EXPECT_FALSE(f.braked);
  EXPECT_EQ(f.status, LandingStatus::Landed);
}

// A small attitude error (the estimate's roll off by 1 degree) makes a level descent drift; with a
// Good velocity the profile damps it, without one it cannot.
TEST(AttitudeLanding, AGoodVelocityDampsTheDriftOfTheDescent) {
  const auto tilted = [](bool vxy_good) {
    return [vxy_good](const sim::QuadrotorState& q) {
      estimation::HeroState h = controllers::test::heroStateOf(q);
      h.q_world_body =
          h.q_world_body * Eigen::Quaterniond(Eigen::AngleAxisd(0.0175, Eigen::Vector3d::UnitX()));
      h.quality.vxy = vxy_good;
      return h;
    };
  };
  Bench damped, level;
  damped.takeOffAndHover(2.0);
  level.takeOffAndHover(2.0);
  damped.perceive = tilted(true);
  level.perceive = tilted(false);
  AttitudeLanding with;
  AttitudeLandingParams no_damping;
  no_damping.damping_per_s = 0.0;
  AttitudeLanding without(no_damping);
  const Eigen::Vector2d start_damped = damped.s.p_world.head<2>();
  const Eigen::Vector2d start_level = level.s.p_world.head<2>();
  const Flown d = land(damped, with);
  const Flown l = land(level, without);
  ASSERT_FALSE(damped.s.crash.has_value());
  EXPECT_EQ(d.status, LandingStatus::Landed);
  EXPECT_EQ(l.status, LandingStatus::Landed);
  const double drift_damped = (damped.s.p_world.head<2>() - start_damped).norm();
  const double drift_level = (level.s.p_world.head<2>() - start_level).norm();
  std::printf(
      "1 degree of roll error over a 2 m attitude landing: drift %.3f m damped, %.3f m not\n",
      drift_damped, drift_level);
  EXPECT_LT(drift_damped, 0.5 * drift_level);
  EXPECT_LT(d.touchdown_horizontal_m_s, 0.12);
}

TEST(AttitudeLanding, AttitudeGoingBadFailsItAndTheOpenLoopLandingTakesOver) {
  Bench b;
  b.takeOffAndHover(2.0);
  AttitudeLanding attitude;
  const Flown partial = land(b, attitude, 2.0);  // two seconds of descent
  EXPECT_EQ(partial.status, LandingStatus::Landing);
  // The IMU fails: the attitude group goes Bad.
  b.perceive = [](const sim::QuadrotorState& q) {
    estimation::HeroState h = controllers::test::heroStateOf(q);
    h.quality.att = false;
    return h;
  };
  attitude.step(b.perceive(b.s), b.s.stamp_us, b.fc.status());
  EXPECT_EQ(attitude.status(), LandingStatus::Failed);
  EXPECT_NE(std::string(attitude.reason()).find("open-loop"), std::string::npos);
  OpenLoopLanding open_loop;
  const Flown f = land(b, open_loop);
  ASSERT_FALSE(b.s.crash.has_value());
  EXPECT_EQ(f.status, LandingStatus::Landed);
  EXPECT_TRUE(b.s.landed);
  EXPECT_FALSE(b.last.motors_armed);
}

TEST(AttitudeLanding, NoTouchdownWithinTheTimeoutFails) {
  AttitudeLandingParams p;
  p.timeout_s = 2.0;
  AttitudeLanding profile(p);
  estimation::HeroState s;
  s.valid = true;
  s.quality = {false, false, false, false, true};
  controllers::ControllerStatus flying;
  flying.active = ControlMode::AttitudeLand;
  flying.motors_armed = true;
  profile.start(0);
  profile.step(s, 1'000'000, flying);
  EXPECT_EQ(profile.status(), LandingStatus::Landing);
  profile.step(s, 2'000'000, flying);
  EXPECT_EQ(profile.status(), LandingStatus::Failed);
  EXPECT_NE(std::string(profile.reason()).find("timeout"), std::string::npos);
}

TEST(OpenLoopLanding, FromTwoMetresOnAGarbageStateItReachesTheFloor) {
  Bench b;
  b.takeOffAndHover(2.0);
  b.perceive = [](const sim::QuadrotorState&) {
    estimation::HeroState h;
    h.valid = true;
    h.q_world_body.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
    return h;
  };
  OpenLoopLanding profile;
  const Flown f = land(b, profile);
  ASSERT_FALSE(b.s.crash.has_value());
  EXPECT_EQ(f.status, LandingStatus::Landed);
  EXPECT_LT(f.touchdown_vertical_m_s, 1.0);
  EXPECT_TRUE(b.s.landed);
}

TEST(OpenLoopLanding, AProfileThatNeverFinishesFailsAfterTheTimeout) {
  OpenLoopLandingParams p;
  p.timeout_s = 5.0;
  OpenLoopLanding profile(p);
  controllers::ControllerStatus flying;
  flying.active = ControlMode::OpenLoopLand;
  flying.motors_armed = true;
  const estimation::HeroState s;
  EXPECT_EQ(profile.step(s, 10'000'000, flying).mode, ControlMode::OpenLoopLand);  // starts here
  profile.step(s, 14'000'000, flying);
  EXPECT_EQ(profile.status(), LandingStatus::Landing);
  profile.step(s, 15'000'000, flying);
  EXPECT_EQ(profile.status(), LandingStatus::Failed);
}

TEST(LandingProfiles, ParametersOutOfRangeAreRejectedByName) {
  AttitudeLandingParams a;
  a.brake_speed_m_s = 0.0;
  try {
    AttitudeLanding bad(a);
    FAIL() << "accepted brake_speed_m_s = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("brake_speed_m_s"), std::string::npos);
  }
  a = {};
  a.max_brake_s = -1.0;
  EXPECT_THROW(AttitudeLanding{a}, std::invalid_argument);
  OpenLoopLandingParams o;
  o.timeout_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(OpenLoopLanding{o}, std::invalid_argument);
}

}  // namespace
}  // namespace hero::planners
