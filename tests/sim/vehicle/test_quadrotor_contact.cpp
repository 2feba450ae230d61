// Ground contact and collision of the simulated quadrotor: resting, landed detection, touchdown
// speed, lift-off, and a wall collision that ends the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/vehicle/quadrotor.hpp"

namespace hero::sim {
namespace {

constexpr TimeUs kTickUs = 10'000;

double weight(const QuadrotorParams& p) {
  return p.mass_kg * p.gravity_m_s2;
}

// Motor speed at which four equal rotors give `thrust_n` in total.
double speedForThrust(const QuadrotorParams& p, double thrust_n) {
  return std::sqrt(thrust_n / (4.0 * p.thrust_coeff_n_s2));
}

TEST(QuadrotorContact, RestingWithZeroThrustStaysPutAndIsLanded) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.2), {}});
  const QuadrotorState start = quad.restingAt(0.5, -0.5, 1.0);
  ASSERT_DOUBLE_EQ(start.p_world.z(), 0.2 + params.ground_clearance_m);
  QuadrotorState s = start;
  for (int i = 0; i < 300; ++i) {
    s = quad.step(s, MotorCommand{}, kTickUs);
    ASSERT_EQ(s.p_world, start.p_world) << "tick " << i << ": sank or bounced";
    ASSERT_EQ(s.v_world, Eigen::Vector3d::Zero()) << "tick " << i;
    ASSERT_TRUE(s.on_floor);
    ASSERT_TRUE(s.landed) << "tick " << i;
  }
  EXPECT_FALSE(s.last_touchdown.has_value()) << "it never left the floor";
  EXPECT_EQ(s.q_world_body.coeffs(), start.q_world_body.coeffs());
  EXPECT_FALSE(s.crash.has_value());
}

TEST(QuadrotorContact, ThrustJustBelowWeightStaysLandedAndAboveLiftsOff) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.0), {}});
  QuadrotorState s = quad.restingAt(0.0, 0.0);
  const MotorCommand below{
      Eigen::Vector4d::Constant(speedForThrust(params, 0.95 * weight(params)))};
  for (int i = 0; i < 100; ++i) s = quad.step(s, below, kTickUs);
  EXPECT_DOUBLE_EQ(s.p_world.z(), params.ground_clearance_m);
  EXPECT_TRUE(s.landed);

  const MotorCommand above{Eigen::Vector4d::Constant(speedForThrust(params, 1.2 * weight(params)))};
  for (int i = 0; i < 50; ++i) s = quad.step(s, above, kTickUs);
  EXPECT_GT(s.p_world.z(), params.ground_clearance_m + 0.1);
  EXPECT_GT(s.v_world.z(), 0.0);
  EXPECT_FALSE(s.on_floor);
  EXPECT_FALSE(s.landed);
}

// Spinning up past the weight for a moment and back below it lifts the gear by millimetres: the
// vehicle sits down again at about zero speed, which is no touchdown (hero explore used to list
// such 0.00 m/s "touchdowns" at lift-off). A hop of a few centimetres is one.
TEST(QuadrotorContact, AMillimetreHopAtLiftOffIsNoTouchdown) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.0), {}});
  const auto hop = [&](int ticks_up) {
    QuadrotorState s = quad.restingAt(0.0, 0.0);
    const MotorCommand up{Eigen::Vector4d::Constant(speedForThrust(params, 1.3 * weight(params)))};
    const MotorCommand down{
        Eigen::Vector4d::Constant(speedForThrust(params, 0.8 * weight(params)))};
    double highest = 0.0;
    for (int i = 0; i < ticks_up; ++i) {
      s = quad.step(s, up, kTickUs);
      highest = std::max(highest, s.p_world.z() - params.ground_clearance_m);
    }
    for (int i = 0; i < 300; ++i) {
      s = quad.step(s, down, kTickUs);
      highest = std::max(highest, s.p_world.z() - params.ground_clearance_m);
    }
    EXPECT_TRUE(s.on_floor);
    return std::make_pair(highest, s.last_touchdown.has_value());
  };
  const auto small = hop(8);
  EXPECT_GT(small.first, 0.0005);
  EXPECT_LT(small.first, Quadrotor::kMinFlightHeightM);
  EXPECT_FALSE(small.second) << "a " << small.first << " m hop";
  const auto big = hop(40);
  EXPECT_GT(big.first, Quadrotor::kMinFlightHeightM);
  EXPECT_TRUE(big.second) << "a " << big.first << " m hop";
}

TEST(QuadrotorContact, DescentAt04MsTouchesDownWithThatSpeedRecorded) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(-1.0), {}});
  const double descent = 0.4;
  QuadrotorState s;
  s.p_world = {0, 0, 1.0};
  s.v_world = {0, 0, -descent};
  // Thrust plus the drag of the descent carry the weight: a steady descent at 0.4 m/s.
  const double thrust = weight(params) - params.drag_n_s_m.z() * descent;
  s.motor_speed_rad_s.setConstant(speedForThrust(params, thrust));
  const MotorCommand cmd{s.motor_speed_rad_s};

  const double rest_z = -1.0 + params.ground_clearance_m;
  const double expected_t_s = (1.0 - rest_z) / descent;
  for (int i = 0; i < 700 && !s.last_touchdown; ++i) {
    s = quad.step(s, cmd, kTickUs);
    if (!s.on_floor) {
      ASSERT_NEAR(s.v_world.z(), -descent, 1e-9) << "steady descent";
    }
  }
  ASSERT_TRUE(s.last_touchdown.has_value());
  EXPECT_NEAR(s.last_touchdown->vertical_speed_m_s, descent, 1e-6);
  EXPECT_NEAR(toSeconds(s.last_touchdown->stamp_us), expected_t_s, 1.5e-3);
  EXPECT_NEAR(s.last_touchdown->p_world.z(), rest_z, 1e-12);

  // The floor stopped 0.4 m/s within this 10 ms step: a mean upward acceleration of 40 m/s^2.
  EXPECT_NEAR(s.a_world.z(), descent / toSeconds(kTickUs), 1e-6);
  for (int i = 0; i < 20; ++i) s = quad.step(s, cmd, kTickUs);
  EXPECT_DOUBLE_EQ(s.p_world.z(), rest_z);
  EXPECT_EQ(s.a_world, Eigen::Vector3d::Zero());
  EXPECT_NEAR((quad.specificForceBody(s) - Eigen::Vector3d(0, 0, params.gravity_m_s2)).norm(), 0.0,
              1e-12)
      << "at rest the accelerometer reads the floor's support";
  EXPECT_EQ(s.v_world, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.landed);
}

TEST(QuadrotorContact, SlidingOnTheFloorStopsByFriction) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.0), {}});
  QuadrotorState s = quad.restingAt(0.0, 0.0);
  s.v_world = {0.5, 0.0, 0.0};
  s = quad.step(s, MotorCommand{}, kTickUs);
  EXPECT_FALSE(s.landed) << "still sliding";
  // mu g = 4.9 m/s^2 stops 0.5 m/s in about 0.1 s.
  for (int i = 0; i < 15; ++i) s = quad.step(s, MotorCommand{}, kTickUs);
  EXPECT_EQ(s.v_world, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.landed);
}

TEST(QuadrotorContact, FloorFollowsItsHeightFunction) {
  const QuadrotorParams params;
  // A floor rising 10 cm per metre along x.
  const Quadrotor quad(params, VehicleWorld{[](double x, double) { return 0.1 * x; }, {}});
  QuadrotorState s;
  s.p_world = {2.0, 0.0, 0.5};
  for (int i = 0; i < 100; ++i) s = quad.step(s, MotorCommand{}, kTickUs);
  EXPECT_TRUE(s.on_floor);
  EXPECT_NEAR(s.p_world.z(), 0.1 * s.p_world.x() + params.ground_clearance_m, 1e-12);
}

TEST(QuadrotorContact, CollisionEndsTheRunWithTimeAndPlace) {
  QuadrotorParams params;
  params.drag_n_s_m.setZero();  // coast at a constant speed towards the wall
  const double wall_x = 2.0;
  const Quadrotor quad(params,
                       VehicleWorld{{}, [&](const Eigen::Vector3d& p) { return p.x() < wall_x; }});
  QuadrotorState s;
  s.p_world = {0, 0, 1.5};
  s.v_world = {1.0, 0, 0};
  s.motor_speed_rad_s.setConstant(hoverMotorSpeed(params));
  const MotorCommand hover{s.motor_speed_rad_s};
  int ticks = 0;
  while (!s.crash && ticks < 500) {
    s = quad.step(s, hover, kTickUs);
    ++ticks;
  }
  ASSERT_TRUE(s.crash.has_value());
  const double contact_t_s = wall_x - params.body_radius_m;  // the sphere's front at 1 m/s
  EXPECT_NEAR(toSeconds(s.crash->stamp_us), contact_t_s, 1e-3);
  EXPECT_NEAR(s.crash->p_world.x(), wall_x - params.body_radius_m, 1e-3);
  EXPECT_NEAR(s.crash->p_world.z(), 1.5, 1e-9);
  EXPECT_NEAR(s.crash->contact_world.x(), wall_x, 1e-3);
  EXPECT_NEAR(s.crash->contact_world.z(), 1.5, 1e-9) << "the front point of the equator";
  EXPECT_NEAR(s.crash->v_world.x(), 1.0, 1e-9);
  EXPECT_EQ(s.stamp_us, s.crash->stamp_us) << "the run stops at the crash sub-step";

  const QuadrotorState after = quad.step(s, hover, kTickUs);
  EXPECT_EQ(after.stamp_us, s.stamp_us);
  EXPECT_EQ(after.p_world, s.p_world);
}

TEST(QuadrotorContact, OneLongStepStillStopsAtTheCrashSubStep) {
  QuadrotorParams params;
  params.drag_n_s_m.setZero();
  const Quadrotor quad(params,
                       VehicleWorld{{}, [](const Eigen::Vector3d& p) { return p.x() < 2.0; }});
  QuadrotorState s;
  s.p_world = {0, 0, 1.5};
  s.v_world = {1.0, 0, 0};
  s.motor_speed_rad_s.setConstant(hoverMotorSpeed(params));
  s = quad.step(s, MotorCommand{s.motor_speed_rad_s}, 3'000'000);
  ASSERT_TRUE(s.crash.has_value());
  EXPECT_NEAR(toSeconds(s.crash->stamp_us), 2.0 - params.body_radius_m, 1e-3);
  EXPECT_EQ(s.stamp_us, s.crash->stamp_us);
}

TEST(QuadrotorContact, RestingAtNeedsAFloor) {
  const Quadrotor quad(QuadrotorParams{});
  EXPECT_THROW(quad.restingAt(0.0, 0.0), std::logic_error);
}

// A tunnel: rock below z = 0 (the floor) and above z = 1.2 (the ceiling).
bool inTunnel(const Eigen::Vector3d& p) {
  return p.z() > 0.0 && p.z() < 1.2;
}

// From 0.6 m above the origin, 0.8 of the weight for 200 ticks (or until a crash): down onto the
// floor below.
QuadrotorState descendOntoTheFloor(const Quadrotor& quad, const QuadrotorParams& params) {
  QuadrotorState s;
  s.p_world = {0, 0, 0.6};
  const MotorCommand descend{
      Eigen::Vector4d::Constant(speedForThrust(params, 0.8 * weight(params)))};
  for (int i = 0; i < 200 && !s.crash; ++i) s = quad.step(s, descend, kTickUs);
  return s;
}

TEST(QuadrotorContact, LandingOnARockFloorIsNotACrash) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.0), inTunnel});
  const QuadrotorState s = descendOntoTheFloor(quad, params);
  EXPECT_FALSE(s.crash.has_value());
  ASSERT_TRUE(s.last_touchdown.has_value());
  EXPECT_TRUE(s.landed);
}

// A rough floor: a 0.15 m step 0.1 m ahead of where the vehicle lands, higher than its gear (0.08
// m), so the front rotor guards end up below the step's top.
TEST(QuadrotorContact, LandingBesideAFloorStepIsNotACrash) {
  const QuadrotorParams params;
  const auto floor = [](double x, double) { return x > 0.1 ? 0.15 : 0.0; };
  const auto free = [&](const Eigen::Vector3d& p) { return p.z() > floor(p.x(), p.y()); };
  const QuadrotorState s =
      descendOntoTheFloor(Quadrotor(params, VehicleWorld{floor, free}), params);
  EXPECT_FALSE(s.crash.has_value());
  ASSERT_TRUE(s.last_touchdown.has_value());
  EXPECT_NEAR(s.p_world.z(), params.ground_clearance_m, 1e-9);
  // The same step with rock above the floor (a boulder on it) is a crash.
  const auto boulder = [](const Eigen::Vector3d& p) { return p.z() > 0.0 && p.x() < 0.1; };
  const QuadrotorState b = descendOntoTheFloor(
      Quadrotor(params, VehicleWorld{[](double, double) { return 0.0; }, boulder}), params);
  EXPECT_TRUE(b.crash.has_value());
}

TEST(QuadrotorContact, ClimbingIntoTheCeilingIsACrash) {
  const QuadrotorParams params;
  const Quadrotor quad(params, VehicleWorld{flatFloor(0.0), inTunnel});
  QuadrotorState s;
  s.p_world = {0, 0, 0.5};
  const MotorCommand climb{Eigen::Vector4d::Constant(speedForThrust(params, 1.3 * weight(params)))};
  for (int i = 0; i < 300 && !s.crash; ++i) s = quad.step(s, climb, kTickUs);
  ASSERT_TRUE(s.crash.has_value());
  EXPECT_NEAR(s.crash->contact_world.z(), 1.2, 0.01) << "the top of the sphere";
  EXPECT_NEAR(s.crash->p_world.z(), 1.2 - params.body_radius_m, 0.01);
}

}  // namespace
}  // namespace hero::sim
