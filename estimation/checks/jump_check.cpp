#include "estimation/checks/jump_check.hpp"

#include <cmath>

namespace hero::estimation {

CheckResult JumpCheck::evaluate(const OdometrySample& s) {
  constexpr const char* kName = "jump";
  const bool first = !has_prev_ || s.reset_counter != prev_.reset_counter;
  const OdometrySample prev = prev_;
  prev_ = s;
  has_prev_ = true;
  if (first) return CheckResult::ok(kName);
  const double dt = toSeconds(s.stamp_us - prev.stamp_us);
  if (dt <= 0.0) return CheckResult::ok(kName);

  if (s.has(kPosition) && prev.has(kPosition)) {
    double deviation_m = 0.0;
    double allowed_m = 0.0;
    if (s.has(kBodyVelocity) && prev.has(kBodyVelocity) && prev.has(kAttitude)) {
      // With velocity the motion is predictable: only the acceleration term is unexplained.
      const Eigen::Vector3d predicted = prev.p_world + prev.q_world_body * prev.v_body * dt;
      deviation_m = (s.p_world - predicted).norm();
      allowed_m = 0.5 * t_.max_accel_m_s2 * dt * dt + t_.position_margin_m;
    } else {
      deviation_m = (s.p_world - prev.p_world).norm();
      allowed_m = t_.max_speed_m_s * dt + t_.position_margin_m;
    }
    if (deviation_m > allowed_m) {
      return CheckResult::fail(kName, deviation_m, allowed_m,
                               "position jump beyond kinematic limit (m)");
    }
  }
  if (s.has(kBodyVelocity) && prev.has(kBodyVelocity)) {
    // In the world frame when attitude is known: turning at constant speed is no velocity jump.
    const bool world = s.has(kAttitude) && prev.has(kAttitude);
    const double dv = world ? (s.q_world_body * s.v_body - prev.q_world_body * prev.v_body).norm()
                            : (s.v_body - prev.v_body).norm();
    double allowed = t_.max_accel_m_s2 * dt + t_.velocity_margin_m_s;
    if (s.has_v_cov && prev.has_v_cov && t_.velocity_sigmas > 0.0) {
      const double var = s.v_cov.trace() + prev.v_cov.trace();
      if (std::isfinite(var) && var > 0.0) allowed += t_.velocity_sigmas * std::sqrt(var);
    }
    if (dv > allowed)
      return CheckResult::fail(kName, dv, allowed, "velocity jump beyond kinematic limit (m/s)");
  }
  if (s.has(kAttitude) && prev.has(kAttitude)) {
    const double angle = prev.q_world_body.angularDistance(s.q_world_body);
    const double allowed = t_.max_angular_rate_rad_s * dt + t_.attitude_margin_rad;
    if (angle > allowed)
      return CheckResult::fail(kName, angle, allowed, "attitude jump beyond kinematic limit (rad)");
  }
  return CheckResult::ok(kName);
}

}  // namespace hero::estimation
