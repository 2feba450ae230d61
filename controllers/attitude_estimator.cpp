#include "controllers/attitude_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimation/imu/so3.hpp"

namespace hero::controllers {
namespace {

void positive(double v, const char* field) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("AttitudeEstimatorParams::") + field +
                                ": expected a positive number");
  }
}

}  // namespace

void validate(const AttitudeEstimatorParams& p) {
  positive(p.accel_gain, "accel_gain");
  positive(p.aid_gain, "aid_gain");
  positive(p.bias_gain, "bias_gain");
  positive(p.accel_gate_m_s2, "accel_gate_m_s2");
  if (!std::isfinite(p.accel_after_s) || p.accel_after_s < 0.0)
    throw std::invalid_argument("AttitudeEstimatorParams::accel_after_s: expected >= 0");
  positive(p.max_gap_s, "max_gap_s");
  positive(p.max_bias_rad_s, "max_bias_rad_s");
  positive(p.velocity_gain, "velocity_gain");
  positive(p.force_bias_time_constant_s, "force_bias_time_constant_s");
  positive(p.max_velocity_dead_reckoning_s, "max_velocity_dead_reckoning_s");
  positive(p.gravity_m_s2, "gravity_m_s2");
}

AttitudeEstimator::AttitudeEstimator(AttitudeEstimatorParams params) : p_(params) {
  validate(p_);
}

void AttitudeEstimator::aid(const AttitudeAid& aid) {
  const Eigen::Quaterniond& q = aid.q_world_body;
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) return;
  aid_ = aid;
  aid_.q_world_body = q.normalized();
  aid_.has_velocity = aid.has_velocity && aid.v_world.allFinite();
  aid_.has_specific_force = aid.has_specific_force && aid.specific_force_body.allFinite();
  has_aid_ = true;
}

void AttitudeEstimator::addImu(const estimation::ImuSample& s) {
  if (!s.gyro_rad_s.allFinite() || !s.accel_m_s2.allFinite()) return;
  if (started_ && s.stamp_us <= last_us_) return;
  const bool gap = started_ && toSeconds(s.stamp_us - last_us_) > p_.max_gap_s;
  if (!started_ || gap) {
    // Roll and pitch from the accelerometer, the heading kept (or 0 at the very start); the next
    // aid sets the attitude outright.
    const double yaw = started_ ? estimation::so3::headingOf(q_) : 0.0;
    q_ = Eigen::Quaterniond::FromTwoVectors(s.accel_m_s2, Eigen::Vector3d::UnitZ());
    q_ = (estimation::so3::yawRotation(yaw - estimation::so3::headingOf(q_)) * q_).normalized();
    started_ = true;
    aligned_ = false;
    unaided_since_us_ = s.stamp_us;
    has_velocity_ = false;
    last_us_ = s.stamp_us;
    omega_ = s.gyro_rad_s - bias_;
    force_ = s.accel_m_s2 - force_bias_;
    return;
  }
  const double dt = toSeconds(s.stamp_us - last_us_);
  last_us_ = s.stamp_us;
  force_ = s.accel_m_s2 - force_bias_;

  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  const bool aided = has_aid_;
  if (aided) {
    if (!aligned_) {
      q_ = aid_.q_world_body;
      aligned_ = true;
    } else {
      e += p_.aid_gain * estimation::so3::log(q_.conjugate() * aid_.q_world_body);
    }
    if (aid_.has_specific_force) {
      const double k = std::min(1.0, dt / p_.force_bias_time_constant_s);
      force_bias_ += k * (s.accel_m_s2 - aid_.specific_force_body - force_bias_);
    }
    has_aid_ = false;
  }
  // A multirotor's accelerometer reads the thrust (and drag), which points along gravity only
  // while the vehicle does not accelerate: it levels the estimate only after a while without
  // aiding (the landing's braking is over) and while |f| is near g; the gyro carries it meanwhile.
  if (aided) unaided_since_us_ = s.stamp_us;
  const double f = s.accel_m_s2.norm();
  if (!aided && toSeconds(s.stamp_us - unaided_since_us_) >= p_.accel_after_s &&
      std::abs(f - p_.gravity_m_s2) < p_.accel_gate_m_s2) {
    const Eigen::Vector3d measured = s.accel_m_s2 / f;
    const Eigen::Vector3d predicted = q_.conjugate() * Eigen::Vector3d::UnitZ();
    e += p_.accel_gain * measured.cross(predicted);
  }
  bias_ -= p_.bias_gain * e * dt;
  bias_ = bias_.cwiseMax(-p_.max_bias_rad_s).cwiseMin(p_.max_bias_rad_s);
  omega_ = s.gyro_rad_s - bias_;
  q_ = (q_ * estimation::so3::exp((omega_ + e) * dt)).normalized();

  // Velocity: the accelerometer integrated, pulled to HeRO's while HeRO vouches for it.
  if (aided && aid_.has_velocity) {
    if (!has_velocity_) v_world_ = aid_.v_world;
    has_velocity_ = true;
    velocity_aid_us_ = s.stamp_us;
  }
  if (has_velocity_) {
    v_world_ += (q_ * force_ - Eigen::Vector3d(0.0, 0.0, p_.gravity_m_s2)) * dt;
    if (aided && aid_.has_velocity) {
      v_world_ += std::min(1.0, p_.velocity_gain * dt) * (aid_.v_world - v_world_);
    }
  }
}

AutopilotAttitude AttitudeEstimator::output(TimeUs now_us) const {
  AutopilotAttitude a;
  a.valid = started_ && toSeconds(now_us - last_us_) <= p_.max_gap_s;
  a.q_world_body = q_;
  a.omega_body = omega_;
  a.specific_force_body = force_;
  a.velocity_valid = a.valid && has_velocity_ &&
                     toSeconds(now_us - velocity_aid_us_) <= p_.max_velocity_dead_reckoning_s;
  a.v_world = v_world_;
  return a;
}

}  // namespace hero::controllers
