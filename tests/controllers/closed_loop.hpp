#pragma once
// Closed-loop test bench: the flight controller flying the simulated quadrotor on a flat floor.
// The controller runs at 250 Hz; the vehicle integrates at 1 kHz (4 RK4 sub-steps per tick). The
// true state is handed to the controller as a HeroState, through `perceive` when a test wants to
// corrupt it (noise, NaN, missing fields).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>

#include "controllers/flight_controller.hpp"
#include "estimation/hero_state.hpp"
#include "sim/vehicle/quadrotor.hpp"

namespace hero::controllers::test {

inline constexpr TimeUs kTickUs = 4'000;

// The controller's vehicle model, from the simulator's parameters (what identification would give).
inline ControllerParams paramsFor(const sim::QuadrotorParams& q) {
  ControllerParams p;
  p.vehicle.mass_kg = q.mass_kg;
  p.vehicle.inertia_kg_m2 = q.inertia_kg_m2;
  p.vehicle.gravity_m_s2 = q.gravity_m_s2;
  p.vehicle.max_total_thrust_n =
      4.0 * q.thrust_coeff_n_s2 * q.motor_speed_max_rad_s * q.motor_speed_max_rad_s;
  p.vehicle.motor_time_constant_s = q.motor_time_constant_s;
  const double weight = q.mass_kg * q.gravity_m_s2;
  const double d = q.arm_length_m / std::sqrt(2.0);
  // Half of what the rotors can give around hover, so a torque request never eats the collective.
  p.vehicle.max_torque_nm = {0.5 * d * weight, 0.5 * d * weight,
                             0.5 * q.torque_coeff_n_m_s2 / q.thrust_coeff_n_s2 * weight};
  p.vehicle.drag_n_s_m = q.drag_n_s_m;
  p.nominal_dt_s = toSeconds(kTickUs);
  return p;
}

// What a perfect estimator would output.
inline estimation::HeroState heroStateOf(const sim::QuadrotorState& s, double floor_z = 0.0) {
  estimation::HeroState h;
  h.stamp_us = s.stamp_us;
  h.valid = true;
  const Eigen::Matrix3d R = s.q_world_body.toRotationMatrix();
  h.p_world = s.p_world;
  h.q_world_body = s.q_world_body;
  h.v_body = R.transpose() * s.v_world;
  h.omega_body = s.omega_body;
  h.a_body = R.transpose() * s.a_world;
  h.alpha_body = s.alpha_body;
  h.height_m = s.p_world.z() - floor_z;
  h.quality = {true, true, true, true, true};
  h.selected = 0;
  return h;
}

// A state nothing of which can be trusted, and which says so: not valid, NaN pose, rates and
// height, absurd velocity and acceleration.
inline estimation::HeroState garbageStateOf(const sim::QuadrotorState& q) {
  estimation::HeroState h;
  h.stamp_us = q.stamp_us;
  h.valid = false;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  h.p_world.setConstant(nan);
  h.q_world_body.coeffs().setConstant(nan);
  h.v_body.setConstant(1e9);
  h.omega_body.setConstant(nan);
  h.a_body.setConstant(-1e9);
  h.height_m = nan;
  return h;
}

inline double tiltOf(const sim::QuadrotorState& s) {
  return std::acos(std::clamp(s.q_world_body.toRotationMatrix()(2, 2), -1.0, 1.0));
}

struct Bench {
  sim::QuadrotorParams qp;
  sim::Quadrotor quad{qp, sim::VehicleWorld{sim::flatFloor(0.0), {}}};
  FlightController fc{paramsFor(qp)};
  sim::QuadrotorState s = quad.restingAt(0.0, 0.0, 0.0);
  ControlOutput last;
  // Turns the true state into what the controller sees; identity by default.
  std::function<estimation::HeroState(const sim::QuadrotorState&)> perceive = [](const auto& q) {
    return heroStateOf(q);
  };
  bool pass_contact = false;  // hand the simulator's floor contact to the controller
  // The autopilot's own attitude, when a test gives the vehicle one.
  std::function<AutopilotAttitude()> autopilot;

  // One controller period: update, then the vehicle flies the command for kTickUs.
  void tick(const ControlSetpoint& sp) {
    const ContactHint contact{pass_contact, s.on_floor};
    last = fc.update(perceive(s), sp, s.stamp_us, contact,
                     autopilot ? autopilot() : AutopilotAttitude{});
    if (last.motors_armed) {
      s = quad.step(s, sim::BodyWrench{last.thrust_n, last.torque_body_nm}, kTickUs);
    } else {
      s = quad.step(s, sim::MotorCommand{}, kTickUs);
    }
  }

  // Runs `seconds` of flight, calling `each` (if given) after every tick; stops on a crash.
  void run(const ControlSetpoint& sp, double seconds, const std::function<void()>& each = nullptr) {
    const int ticks = static_cast<int>(std::lround(seconds / toSeconds(kTickUs)));
    for (int i = 0; i < ticks && !s.crash; ++i) {
      tick(sp);
      if (each) each();
    }
  }

  // From the floor to a hover at (0, 0, height) in Position mode, settled.
  void takeOffAndHover(double height, double settle_s = 4.0) {
    ControlSetpoint to;
    to.mode = ControlMode::Takeoff;
    to.height_m = height;
    to.position_m = {s.p_world.x(), s.p_world.y(), height};
    run(to, height / fc.params().takeoff.climb_rate_m_s + 3.0);
    ControlSetpoint hold;
    hold.mode = ControlMode::Position;
    hold.position_m = {to.position_m.x(), to.position_m.y(), height};
    run(hold, settle_s);
  }
};

}  // namespace hero::controllers::test
