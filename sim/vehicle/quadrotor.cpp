#include "sim/vehicle/quadrotor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace hero::sim {
namespace {

using StateVector = Quadrotor::Derivative;

// Continuous state layout in StateVector.
constexpr int kP = 0;
constexpr int kV = 3;
constexpr int kQ = 6;  // x, y, z, w (Eigen's coeffs() order)
constexpr int kOmega = 10;
constexpr int kMotor = 13;

StateVector pack(const QuadrotorState& s) {
  StateVector x;
  x.segment<3>(kP) = s.p_world;
  x.segment<3>(kV) = s.v_world;
  x.segment<4>(kQ) = s.q_world_body.coeffs();
  x.segment<3>(kOmega) = s.omega_body;
  x.segment<4>(kMotor) = s.motor_speed_rad_s;
  return x;
}

void unpack(const StateVector& x, QuadrotorState& s) {
  s.p_world = x.segment<3>(kP);
  s.v_world = x.segment<3>(kV);
  s.q_world_body.coeffs() = x.segment<4>(kQ);
  s.q_world_body.normalize();
  s.omega_body = x.segment<3>(kOmega);
  s.motor_speed_rad_s = x.segment<4>(kMotor);
}

void requireFinite(const QuadrotorState& s) {
  if (!s.p_world.allFinite() || !s.v_world.allFinite() || !s.q_world_body.coeffs().allFinite() ||
      !s.omega_body.allFinite() || !s.motor_speed_rad_s.allFinite()) {
    throw std::invalid_argument(
        "Quadrotor::step: state has a non-finite p_world, v_world, q_world_body, omega_body or "
        "motor_speed_rad_s");
  }
  if (std::abs(s.q_world_body.norm() - 1.0) > 1e-6) {
    throw std::invalid_argument("Quadrotor::step: q_world_body is not normalised (norm " +
                                std::to_string(s.q_world_body.norm()) + ")");
  }
}

// dx/dt of the free flight (no contact), on the packed state vector.
StateVector dynamics(const QuadrotorParams& params, const StateVector& x,
                     const Eigen::Vector4d& command_rad_s) {
  const Eigen::Quaterniond q(x(kQ + 3), x(kQ), x(kQ + 1), x(kQ + 2));
  const Eigen::Matrix3d r_world_body = q.normalized().toRotationMatrix();
  const Eigen::Vector3d v = x.segment<3>(kV);
  const Eigen::Vector3d omega = x.segment<3>(kOmega);
  const Eigen::Vector4d motor = x.segment<4>(kMotor);
  const BodyWrench wrench = wrenchFromMotorSpeeds(params, motor);

  const Eigen::Vector3d v_body = r_world_body.transpose() * v;
  const Eigen::Vector3d force_body =
      Eigen::Vector3d(0, 0, wrench.thrust_n) - params.drag_n_s_m.cwiseProduct(v_body);
  const Eigen::Vector3d& inertia = params.inertia_kg_m2;

  StateVector dx;
  dx.segment<3>(kP) = v;
  dx.segment<3>(kV) =
      r_world_body * force_body / params.mass_kg - Eigen::Vector3d(0, 0, params.gravity_m_s2);
  // dq/dt = 1/2 q (x) (0, omega), on the RK4 stage value (normalised once per sub-step).
  const Eigen::Quaterniond dq = q * Eigen::Quaterniond(0, omega.x(), omega.y(), omega.z());
  dx.segment<4>(kQ) = 0.5 * dq.coeffs();
  dx.segment<3>(kOmega) =
      (wrench.torque_body_nm - omega.cross(inertia.cwiseProduct(omega))).cwiseQuotient(inertia);
  const Eigen::Vector4d target =
      command_rad_s.cwiseMax(params.motor_speed_min_rad_s).cwiseMin(params.motor_speed_max_rad_s);
  dx.segment<4>(kMotor) = (target - motor) / params.motor_time_constant_s;
  return dx;
}

}  // namespace

std::function<double(double, double)> flatFloor(double height_m) {
  return [height_m](double, double) { return height_m; };
}

Quadrotor::Quadrotor(QuadrotorParams params, VehicleWorld world)
    : params_(std::move(params)), world_(std::move(world)) {
  validate(params_);
  const double r = params_.body_radius_m;
  sphere_points_[0] = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const double azimuth = k * M_PI / 4.0;
    const Eigen::Vector3d horizontal(std::cos(azimuth), std::sin(azimuth), 0.0);
    sphere_points_[1 + k] = r * horizontal;
    sphere_points_[9 + k] = r * (horizontal + Eigen::Vector3d::UnitZ()).normalized();
  }
  sphere_points_[17] = r * Eigen::Vector3d::UnitZ();
}

std::optional<Eigen::Vector3d> Quadrotor::firstBlockedPoint(const Eigen::Vector3d& p_world) const {
  for (const Eigen::Vector3d& offset : sphere_points_) {
    const Eigen::Vector3d point = p_world + offset;
    if (world_.is_free(point)) continue;
    // Rock below the floor under the point itself is floor, the contact model's: a rough floor
    // rising under a rotor guard of a vehicle standing (or touching down) on its gear.
    if (world_.floor_height_m && point.z() < world_.floor_height_m(point.x(), point.y())) continue;
    return point;
  }
  return std::nullopt;
}

QuadrotorState Quadrotor::restingAt(double x_m, double y_m, double yaw_rad, TimeUs stamp_us) const {
  if (!world_.floor_height_m) {
    throw std::logic_error("Quadrotor::restingAt: the VehicleWorld has no floor_height_m");
  }
  QuadrotorState s;
  s.stamp_us = stamp_us;
  s.p_world = {x_m, y_m, world_.floor_height_m(x_m, y_m) + params_.ground_clearance_m};
  s.q_world_body = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  s.on_floor = true;
  s.landed = true;
  return s;
}

Eigen::Vector3d Quadrotor::specificForceBody(const QuadrotorState& state) const {
  return state.q_world_body.conjugate() *
         (state.a_world + Eigen::Vector3d(0, 0, params_.gravity_m_s2));
}

double Quadrotor::totalThrust(const Eigen::Vector4d& motor_speed_rad_s) const {
  return params_.thrust_coeff_n_s2 * motor_speed_rad_s.squaredNorm();
}

Quadrotor::Derivative Quadrotor::derivative(const QuadrotorState& state,
                                            const MotorCommand& command) const {
  return dynamics(params_, pack(state), command.speed_rad_s);
}

QuadrotorState Quadrotor::step(const QuadrotorState& state, const MotorCommand& command,
                               TimeUs dt_us) const {
  if (dt_us <= 0) {
    throw std::invalid_argument("Quadrotor::step: dt_us must be > 0, got " + std::to_string(dt_us));
  }
  if (!command.speed_rad_s.allFinite()) {
    throw std::invalid_argument("Quadrotor::step: MotorCommand.speed_rad_s is not finite");
  }
  requireFinite(state);
  if (state.crash) return state;

  const double dt_s = toSeconds(dt_us);
  const auto n = static_cast<TimeUs>(std::ceil(dt_s * params_.integration_rate_hz - 1e-9));
  const double h_s = dt_s / static_cast<double>(n);
  QuadrotorState s = state;
  for (TimeUs k = 1; k <= n && !s.crash; ++k) {
    s = subStep(s, command.speed_rad_s, h_s, state.stamp_us + k * dt_us / n);
  }
  const double elapsed_s = toSeconds(s.stamp_us - state.stamp_us);  // < dt_s after a crash
  s.a_world = (s.v_world - state.v_world) / elapsed_s;
  s.alpha_body = (s.omega_body - state.omega_body) / elapsed_s;
  return s;
}

QuadrotorState Quadrotor::step(const QuadrotorState& state, const BodyWrench& command,
                               TimeUs dt_us) const {
  return step(state, MotorCommand{motorSpeedsForWrench(params_, command).motor_speed_rad_s}, dt_us);
}

QuadrotorState Quadrotor::subStep(const QuadrotorState& state, const Eigen::Vector4d& command_rad_s,
                                  double h_s, TimeUs stamp_after_us) const {
  const StateVector x = pack(state);
  const StateVector k1 = dynamics(params_, x, command_rad_s);
  const StateVector k2 = dynamics(params_, x + 0.5 * h_s * k1, command_rad_s);
  const StateVector k3 = dynamics(params_, x + 0.5 * h_s * k2, command_rad_s);
  const StateVector k4 = dynamics(params_, x + h_s * k3, command_rad_s);

  QuadrotorState next = state;
  unpack(x + (h_s / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4), next);
  next.stamp_us = stamp_after_us;
  applyFloor(state, next, command_rad_s, h_s);

  if (world_.is_free) {
    if (const auto blocked = firstBlockedPoint(next.p_world)) {
      next.crash = Crash{next.stamp_us, next.p_world, *blocked, next.v_world};
    }
  }
  return next;
}

void Quadrotor::applyFloor(const QuadrotorState& before, QuadrotorState& after,
                           const Eigen::Vector4d& command_rad_s, double h_s) const {
  after.on_floor = false;
  after.landed = false;
  if (!world_.floor_height_m) return;
  const double rest_z =
      world_.floor_height_m(after.p_world.x(), after.p_world.y()) + params_.ground_clearance_m;
  if (after.p_world.z() > rest_z) {
    after.air_height_m =
        std::max(before.on_floor ? 0.0 : before.air_height_m, after.p_world.z() - rest_z);
    return;
  }

  if (!before.on_floor && before.air_height_m >= kMinFlightHeightM) {
    // Vertical speed where the sub-step crossed the rest height, interpolated within the step.
    const double rest_z_before =
        world_.floor_height_m(before.p_world.x(), before.p_world.y()) + params_.ground_clearance_m;
    const double above_before = before.p_world.z() - rest_z_before;
    const double below_after = rest_z - after.p_world.z();
    const double s = above_before + below_after > 0.0
                         ? std::clamp(above_before / (above_before + below_after), 0.0, 1.0)
                         : 0.0;
    const double v_z = before.v_world.z() + s * (after.v_world.z() - before.v_world.z());
    after.last_touchdown =
        Touchdown{after.stamp_us, Eigen::Vector3d(after.p_world.x(), after.p_world.y(), rest_z),
                  std::max(0.0, -v_z)};
  }
  // Inelastic, non-penetrating contact: the floor stops the downward motion where it is.
  after.on_floor = true;
  after.air_height_m = 0.0;
  after.p_world.z() = rest_z;
  after.v_world.z() = std::max(after.v_world.z(), 0.0);

  // Pressed onto the floor when the free dynamics would accelerate it downwards; the normal force
  // then gives Coulomb friction on the horizontal velocity and the yaw rate, and the gear on the
  // floor stops roll and pitch rates.
  const double a_z = dynamics(params_, pack(after), command_rad_s)(kV + 2);
  if (a_z < 0.0) {
    const double normal_accel = -a_z;
    const double dv = params_.floor_friction_coeff * normal_accel * h_s;
    Eigen::Vector2d v_h = after.v_world.head<2>();
    const double speed_h = v_h.norm();
    v_h = speed_h > dv ? Eigen::Vector2d(v_h * (1.0 - dv / speed_h)) : Eigen::Vector2d::Zero();
    after.v_world.head<2>() = v_h;

    const double dw = params_.floor_friction_coeff * normal_accel * params_.mass_kg *
                      params_.arm_length_m / params_.inertia_kg_m2.z() * h_s;
    const double w_z = after.omega_body.z();
    after.omega_body =
        Eigen::Vector3d(0, 0, std::abs(w_z) > dw ? w_z - std::copysign(dw, w_z) : 0.0);
  }

  after.landed = after.v_world.norm() < params_.landed_max_speed_m_s &&
                 after.omega_body.norm() < params_.landed_max_rate_rad_s &&
                 totalThrust(after.motor_speed_rad_s) < params_.mass_kg * params_.gravity_m_s2;
}

}  // namespace hero::sim
