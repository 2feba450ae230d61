#include "planners/landing/attitude_landing.hpp"
#include "estimation/imu/so3.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hero::planners {
namespace {

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("AttitudeLandingParams.") + field + " must be " +
                                expected + ", got " + std::to_string(value));
  }
}

double seconds(TimeUs from_us, TimeUs to_us) {
  return to_us > from_us ? static_cast<double>(to_us - from_us) * 1e-6 : 0.0;
}

// Horizontal speed (world axes) when the estimate says it is Good, else NaN.
double goodHorizontalSpeed(const estimation::HeroState& s) {
  if (!s.valid || !s.quality.vxy || !s.quality.att) return std::nan("");
  if (!s.q_world_body.coeffs().allFinite() || std::abs(s.q_world_body.norm() - 1.0) > 1e-3 ||
      !s.v_body.allFinite()) {
    return std::nan("");
  }
  const Eigen::Vector3d v_world = s.q_world_body.normalized() * s.v_body;
  return v_world.head<2>().norm();
}

}  // namespace

const char* toString(LandingStatus status) {
  switch (status) {
    case LandingStatus::NotStarted:
      return "NotStarted";
    case LandingStatus::Landing:
      return "Landing";
    case LandingStatus::Landed:
      return "Landed";
    case LandingStatus::Failed:
      return "Failed";
  }
  return "?";
}

const char* toString(AttitudeLanding::Phase phase) {
  switch (phase) {
    case AttitudeLanding::Phase::NotStarted:
      return "NotStarted";
    case AttitudeLanding::Phase::Braking:
      return "Braking";
    case AttitudeLanding::Phase::Descending:
      return "Descending";
    case AttitudeLanding::Phase::Done:
      return "Done";
  }
  return "?";
}

void validate(const AttitudeLandingParams& p) {
  require(std::isfinite(p.brake_speed_m_s) && p.brake_speed_m_s > 0.0, "brake_speed_m_s",
          "finite and > 0", p.brake_speed_m_s);
  require(std::isfinite(p.max_brake_s) && p.max_brake_s >= 0.0, "max_brake_s", "finite and >= 0",
          p.max_brake_s);
  require(std::isfinite(p.keep_off_gain_per_s) && p.keep_off_gain_per_s >= 0.0,
          "keep_off_gain_per_s", "finite and >= 0", p.keep_off_gain_per_s);
  require(std::isfinite(p.keep_off_speed_m_s) && p.keep_off_speed_m_s >= 0.0, "keep_off_speed_m_s",
          "finite and >= 0", p.keep_off_speed_m_s);
  require(std::isfinite(p.keep_off_damping_per_s) && p.keep_off_damping_per_s >= 0.0,
          "keep_off_damping_per_s", "finite and >= 0", p.keep_off_damping_per_s);
  require(std::isfinite(p.max_keep_off_accel_m_s2) && p.max_keep_off_accel_m_s2 >= 0.0,
          "max_keep_off_accel_m_s2", "finite and >= 0", p.max_keep_off_accel_m_s2);
  require(std::isfinite(p.timeout_s) && p.timeout_s > 0.0, "timeout_s", "finite and > 0",
          p.timeout_s);
  require(std::isfinite(p.damping_per_s) && p.damping_per_s >= 0.0, "damping_per_s",
          "finite and >= 0", p.damping_per_s);
  require(std::isfinite(p.max_damping_accel_m_s2) && p.max_damping_accel_m_s2 >= 0.0,
          "max_damping_accel_m_s2", "finite and >= 0", p.max_damping_accel_m_s2);
}

AttitudeLanding::AttitudeLanding(AttitudeLandingParams params) : params_(params) {
  validate(params_);
}

void AttitudeLanding::start(TimeUs now_us) {
  phase_ = params_.max_brake_s > 0.0 ? Phase::Braking : Phase::Descending;
  status_ = LandingStatus::Landing;
  reason_ = "";
  start_us_ = now_us;
  phase_start_us_ = now_us;
  rock_stamp_us_ = -1;
  away_m_s_ = 0.0;
  has_away_speed_ = false;
}

Eigen::Vector2d AttitudeLanding::keepOff(const RockAround* rock, TimeUs now_us) {
  // A scan this old (a LiDAR gone quiet) says nothing about where the vehicle is now.
  constexpr double kMaxScanAgeS = 0.5;
  if (rock == nullptr || rock->stamp_us < 0 || seconds(rock->stamp_us, now_us) > kMaxScanAgeS ||
      rock->sectors == 0 || rock->away_world.squaredNorm() == 0.0) {
    rock_stamp_us_ = -1;
    away_m_s_ = 0.0;
    has_away_speed_ = false;
    return Eigen::Vector2d::Zero();
  }
  if (rock->stamp_us != rock_stamp_us_) {
    const double dt_s = seconds(rock_stamp_us_, rock->stamp_us);
    if (rock_stamp_us_ >= 0 && dt_s > 0.0 && dt_s <= kMaxScanAgeS) {
      // Low-passed: the nearest rock's distance jitters by a centimetre or so from scan to scan.
      const double away = (rock->nearest_m - rock_nearest_m_) / dt_s;
      // Until two scans have measured it, the vehicle is taken to be still (away_m_s_ 0).
      away_m_s_ = has_away_speed_ ? 0.5 * away_m_s_ + 0.5 * away : away;
      has_away_speed_ = true;
    }
    rock_stamp_us_ = rock->stamp_us;
    rock_nearest_m_ = rock->nearest_m;
  }
  const double inside_m = std::max(0.0, rock->reach_m - rock->nearest_m);
  const double wanted_m_s =
      std::min(params_.keep_off_speed_m_s, params_.keep_off_gain_per_s * inside_m);
  const double accel =
      std::clamp(params_.keep_off_damping_per_s * (wanted_m_s - away_m_s_),
                 -params_.max_keep_off_accel_m_s2, params_.max_keep_off_accel_m_s2);
  return accel * rock->away_world;
}

controllers::ControlSetpoint AttitudeLanding::step(const estimation::HeroState& state,
                                                   TimeUs now_us,
                                                   const controllers::ControllerStatus& controller,
                                                   const RockAround* rock) {
  if (phase_ == Phase::NotStarted) start(now_us);
  if (phase_ == Phase::Braking) {
    const double speed = goodHorizontalSpeed(state);
    // Braking needs the velocity; without it (or once slow, or after max_brake_s) descend.
    if (!std::isfinite(speed) || speed < params_.brake_speed_m_s ||
        seconds(phase_start_us_, now_us) >= params_.max_brake_s) {
      phase_ = Phase::Descending;
      phase_start_us_ = now_us;
    }
  }
  if (phase_ == Phase::Descending && status_ == LandingStatus::Landing) {
    if (landedIn(controller, controllers::ControlMode::AttitudeLand)) {
      phase_ = Phase::Done;
      status_ = LandingStatus::Landed;
    } else if (!state.valid || !state.quality.att) {
      status_ = LandingStatus::Failed;
      reason_ = "attitude Bad during the attitude landing: an open-loop landing is needed";
    } else if (seconds(start_us_, now_us) >= params_.timeout_s) {
      status_ = LandingStatus::Failed;
      reason_ = "no touchdown within timeout_s";
    }
  }

  controllers::ControlSetpoint sp;
  if (phase_ == Phase::Braking) {
    // Zero velocity in the heading frame, zero yaw rate: the Velocity mode's stop.
    sp.mode = controllers::ControlMode::Velocity;
  } else {
    // Level, no yaw rate; the controller flies the descent. With a Good velocity, its horizontal
    // part is damped (the AttitudeLand mode's horizontal acceleration, heading frame).
    sp.mode = controllers::ControlMode::AttitudeLand;
    const bool velocity_good = std::isfinite(goodHorizontalSpeed(state));
    const Eigen::Vector2d keep_off_world =
        velocity_good ? Eigen::Vector2d::Zero() : keepOff(rock, now_us);
    if (keep_off_world.squaredNorm() > 0.0 && state.valid && state.quality.att &&
        state.q_world_body.coeffs().allFinite()) {
      const double yaw = estimation::so3::headingOf(state.q_world_body.normalized());
      sp.acceleration_m_s2.head<2>() = Eigen::Rotation2Dd(-yaw) * keep_off_world;
    }
    if (velocity_good && params_.damping_per_s > 0.0) {
      const double yaw = estimation::so3::headingOf(state.q_world_body);
      const Eigen::Vector3d v_world = state.q_world_body.normalized() * state.v_body;
      const Eigen::Vector2d v_heading =
          Eigen::Rotation2Dd(-yaw) * Eigen::Vector2d(v_world.x(), v_world.y());
      Eigen::Vector2d a = -params_.damping_per_s * v_heading;
      if (a.norm() > params_.max_damping_accel_m_s2) {
        a *= params_.max_damping_accel_m_s2 / a.norm();
      }
      sp.acceleration_m_s2.head<2>() = a;
    }
  }
  return sp;
}

}  // namespace hero::planners
