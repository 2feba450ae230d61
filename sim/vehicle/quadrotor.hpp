#pragma once
// Quadrotor rigid-body dynamics for the simulator: first-order motors, rotor thrust and drag
// torque, linear body drag, gravity, ground contact and collision with the world.
//
// Pure, like a Drake system: a Quadrotor holds only configuration (parameters and the world's
// floor and free-space queries); the state is passed in and the next state returned, so the same
// inputs always give the same outputs. step() integrates with fixed-step RK4 at
// params.integration_rate_hz, splitting dt into ceil(dt * rate) equal sub-steps. Contact and
// collision are checked after every sub-step.
//
// Frames and rotor layout: quadrotor_params.hpp. Model equations: docs/sim_vehicle.md.
// Thread-safety: step() is const and re-entrant if the world's callbacks are.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>

#include "estimation/time.hpp"
#include "sim/vehicle/mixer.hpp"
#include "sim/vehicle/quadrotor_params.hpp"

namespace hero::sim {

// What the world tells the vehicle. Both are optional: without a floor the vehicle can fall
// forever, without is_free it never collides.
struct VehicleWorld {
  // Floor height (m, world z) under the horizontal position (x, y).
  std::function<double(double x_m, double y_m)> floor_height_m;
  // True when the point (world frame, m) is free space; MineWorld::isFree fits as it is. The
  // vehicle asks it for the centre and points of its body sphere (body_radius_m): the equator and
  // the upper hemisphere. The lower hemisphere reaches below the landing gear, into the floor when
  // resting, and the floor is the ground contact model's business, so it is not asked.
  std::function<bool(const Eigen::Vector3d& p_world)> is_free;
};

// A flat floor at `height_m`, for VehicleWorld::floor_height_m.
std::function<double(double, double)> flatFloor(double height_m);

// The first contact with the floor after flying.
struct Touchdown {
  TimeUs stamp_us = 0;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  double vertical_speed_m_s = 0.0;  // downward speed at contact, >= 0
};

// A collision with the world; it ends the run (step returns the state unchanged after it).
struct Crash {
  TimeUs stamp_us = 0;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  // body origin at the sub-step of contact
  Eigen::Vector3d contact_world = Eigen::Vector3d::Zero();  // the sphere point found in rock
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();        // velocity at impact
};

struct QuadrotorState {
  TimeUs stamp_us = 0;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  // body origin, m
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();  // m/s
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector4d motor_speed_rad_s = Eigen::Vector4d::Zero();
  // Mean accelerations over the last step() (velocity and rate changes over its duration), so
  // they include the floor's contact forces, zero at rest and a spike in the step of a touchdown,
  // as a delta-velocity IMU sampled once per step sees them. For the IMU model and HeroState.
  Eigen::Vector3d a_world = Eigen::Vector3d::Zero();     // m/s^2
  Eigen::Vector3d alpha_body = Eigen::Vector3d::Zero();  // rad/s^2

  bool on_floor = false;  // in contact with the floor at the last sub-step
  bool landed = false;    // on the floor, at rest, thrust below the weight
  // Highest above the floor's rest height since the vehicle last left it, m. A touchdown is one
  // only after a flight of at least Quadrotor::kMinFlightHeightM: the millimetre hops of a
  // spin-up or a settling gear are not touchdowns.
  double air_height_m = 0.0;
  std::optional<Touchdown> last_touchdown;
  std::optional<Crash> crash;
};

// Four motor speed commands (rad/s), clamped to the motor limits by the motors themselves.
struct MotorCommand {
  Eigen::Vector4d speed_rad_s = Eigen::Vector4d::Zero();
};

class Quadrotor {
 public:
  // A return to the floor after flying lower than this above it is not a touchdown.
  static constexpr double kMinFlightHeightM = 0.02;

  // Throws std::invalid_argument when a parameter is out of range (see validate()).
  explicit Quadrotor(QuadrotorParams params, VehicleWorld world = {});

  const QuadrotorParams& params() const { return params_; }

  // Advances `state` by dt_us (> 0) with the motor commands held. A crashed state is returned
  // unchanged. Throws std::invalid_argument on a non-finite command or state, or dt_us <= 0.
  QuadrotorState step(const QuadrotorState& state, const MotorCommand& command, TimeUs dt_us) const;
  // Same, with a collective thrust and body torque mapped through the mixer (with saturation).
  QuadrotorState step(const QuadrotorState& state, const BodyWrench& command, TimeUs dt_us) const;

  // The vehicle at rest on the floor at (x, y) with the given yaw, motors stopped, landed: where a
  // run starts. Throws std::logic_error when the world has no floor.
  QuadrotorState restingAt(double x_m, double y_m, double yaw_rad = 0.0, TimeUs stamp_us = 0) const;

  // Time derivative of the continuous state, for analysis and tests: (p, v, q coeffs (x, y, z, w),
  // omega, motor speeds) stacked as in QuadrotorState, without contact.
  using Derivative = Eigen::Matrix<double, 17, 1>;
  Derivative derivative(const QuadrotorState& state, const MotorCommand& command) const;

  // What an ideal accelerometer at the body origin reads: R^T (a_world + g e_z), m/s^2, body frame.
  Eigen::Vector3d specificForceBody(const QuadrotorState& state) const;

  // Total rotor thrust (N) at the given motor speeds.
  double totalThrust(const Eigen::Vector4d& motor_speed_rad_s) const;

 private:
  QuadrotorState subStep(const QuadrotorState& state, const Eigen::Vector4d& command_rad_s,
                         double h_s, TimeUs stamp_after_us) const;
  void applyFloor(const QuadrotorState& before, QuadrotorState& after,
                  const Eigen::Vector4d& command_rad_s, double h_s) const;

  std::optional<Eigen::Vector3d> firstBlockedPoint(const Eigen::Vector3d& p_world) const;

  QuadrotorParams params_;
  VehicleWorld world_;
  // Offsets of the checked sphere points from the body origin (world axes: a sphere needs no
  // attitude): the centre, 8 on the equator, 8 at 45 deg elevation, the top.
  std::array<Eigen::Vector3d, 18> sphere_points_;
};

}  // namespace hero::sim
