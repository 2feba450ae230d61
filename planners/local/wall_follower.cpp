#include "planners/local/wall_follower.hpp"
#include "estimation/imu/so3.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hero::planners {
namespace {

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("WallFollowParams.") + field + " must be " + expected +
                                ", got " + std::to_string(value));
  }
}

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

double toward(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

const char* toString(LocalStatus status) {
  switch (status) {
    case LocalStatus::Following:
      return "Following";
    case LocalStatus::Slowing:
      return "Slowing";
    case LocalStatus::Blocked:
      return "Blocked";
    case LocalStatus::DeadEnd:
      return "DeadEnd";
    case LocalStatus::NoWalls:
      return "NoWalls";
    case LocalStatus::Hovering:
      return "Hovering";
  }
  return "?";
}

void validate(const WallFollowParams& p) {
  require(positive(p.speed_m_s) && p.speed_m_s <= 5.0, "speed_m_s", "in (0, 5]", p.speed_m_s);
  require(p.mode == WallMode::Centre || p.mode == WallMode::Left || p.mode == WallMode::Right,
          "mode", "Centre, Left or Right", static_cast<double>(p.mode));
  require(positive(p.wall_distance_m) && p.wall_distance_m <= 20.0, "wall_distance_m", "in (0, 20]",
          p.wall_distance_m);
  require(positive(p.lateral_gain_1_s), "lateral_gain_1_s", "finite and > 0", p.lateral_gain_1_s);
  require(positive(p.max_lateral_speed_m_s), "max_lateral_speed_m_s", "finite and > 0",
          p.max_lateral_speed_m_s);
  require(positive(p.yaw_gain_1_s), "yaw_gain_1_s", "finite and > 0", p.yaw_gain_1_s);
  require(positive(p.max_yaw_rate_rad_s), "max_yaw_rate_rad_s", "finite and > 0",
          p.max_yaw_rate_rad_s);
  require(positive(p.stop_distance_m), "stop_distance_m", "finite and > 0", p.stop_distance_m);
  require(positive(p.braking_decel_m_s2), "braking_decel_m_s2", "finite and > 0",
          p.braking_decel_m_s2);
  require(std::isfinite(p.stop_hysteresis_m) && p.stop_hysteresis_m >= 0.0, "stop_hysteresis_m",
          "finite and >= 0", p.stop_hysteresis_m);
  require(positive(p.max_heading_error_rad) && p.max_heading_error_rad <= std::numbers::pi / 2.0,
          "max_heading_error_rad", "in (0, pi/2]", p.max_heading_error_rad);
  require(positive(p.max_accel_m_s2), "max_accel_m_s2", "finite and > 0", p.max_accel_m_s2);
  require(positive(p.max_yaw_accel_rad_s2), "max_yaw_accel_rad_s2", "finite and > 0",
          p.max_yaw_accel_rad_s2);
  require(std::isnan(p.height_m) || (std::isfinite(p.height_m) && p.height_m > 0.0), "height_m",
          "NaN (no height loop) or finite and > 0", p.height_m);
  require(positive(p.height_gain_1_s), "height_gain_1_s", "finite and > 0", p.height_gain_1_s);
  require(positive(p.max_climb_m_s), "max_climb_m_s", "finite and > 0", p.max_climb_m_s);
  require(positive(p.corridor_timeout_s), "corridor_timeout_s", "finite and > 0",
          p.corridor_timeout_s);
  require(positive(p.width_jump_m), "width_jump_m", "finite and > 0", p.width_jump_m);
}

controllers::ControlSetpoint hoverSetpoint() {
  controllers::ControlSetpoint sp;
  sp.mode = controllers::ControlMode::Velocity;
  sp.velocity_m_s.setZero();
  sp.yaw_rate_rad_s = 0.0;
  return sp;
}

WallFollower::WallFollower(WallFollowParams params) : params_(params) {
  validate(params_);
}

void WallFollower::reset() {
  has_last_ = false;
  last_us_ = 0;
  vx_ = vy_ = yaw_rate_ = 0.0;
  stopped_ = false;
  half_width_m_ = std::numeric_limits<double>::quiet_NaN();
}

LocalCommand WallFollower::update(const CorridorEstimate& corridor,
                                  const estimation::HeroState& state, TimeUs now_us) {
  const WallFollowParams& p = params_;
  double dt_s = 0.0;
  if (has_last_ && now_us > last_us_) dt_s = static_cast<double>(now_us - last_us_) * 1e-6;
  if (!has_last_ || now_us > last_us_) last_us_ = now_us;
  has_last_ = true;

  LocalCommand cmd;
  cmd.setpoint = hoverSetpoint();
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;

  const bool attitude_ok = state.valid && state.q_world_body.coeffs().allFinite() &&
                           std::abs(state.q_world_body.norm() - 1.0) < 1e-3;
  const bool fresh = corridor.valid && now_us >= corridor.stamp_us &&
                     static_cast<double>(now_us - corridor.stamp_us) * 1e-6 <= p.corridor_timeout_s;
  const bool wall_seen = p.mode == WallMode::Centre ? corridor.left_found || corridor.right_found
                         : p.mode == WallMode::Left ? corridor.left_found
                                                    : corridor.right_found;
  if (fresh && attitude_ok && wall_seen) {
    // The axis now: the scan's, turned back by the heading change since (relative yaw only).
    const double turned = std::remainder(
        estimation::so3::headingOf(state.q_world_body) - corridor.yaw_rad, 2.0 * std::numbers::pi);
    const double axis = std::remainder(corridor.axis_rad - turned, 2.0 * std::numbers::pi);
    cmd.axis_rad = axis;
    cmd.free_ahead_m = corridor.free_ahead_m;

    if (corridor.free_ahead_m <= p.stop_distance_m) stopped_ = true;
    if (corridor.free_ahead_m > p.stop_distance_m + p.stop_hysteresis_m) stopped_ = false;
    const double braking = std::sqrt(2.0 * p.braking_decel_m_s2 *
                                     std::max(0.0, corridor.free_ahead_m - p.stop_distance_m));
    const double allowed = stopped_ ? 0.0 : std::min(p.speed_m_s, braking);
    const double heading_error = std::min(std::abs(axis), p.max_heading_error_rad);
    const double align = std::cos(heading_error / p.max_heading_error_rad * std::numbers::pi / 2.0);
    const double forward = allowed * align;

    double e = 0.0;  // lateral error in the axis frame, + means "move left"
    switch (p.mode) {
      case WallMode::Centre:
        if (corridor.left_found && corridor.right_found &&
            !(std::isfinite(half_width_m_) &&
              corridor.width_m > 2.0 * half_width_m_ + p.width_jump_m)) {
          e = -corridor.offset_m;
          half_width_m_ = 0.5 * corridor.width_m;
        } else if (std::isfinite(half_width_m_)) {
          // One wall, or a sudden widening (a side alcove, a junction: the far "wall" is the back
          // of the opening): keep the last half width from the nearer wall, which is the tunnel's.
          const bool use_left =
              corridor.left_found && (!corridor.right_found || corridor.left_m <= corridor.right_m);
          e = use_left ? corridor.left_m - half_width_m_ : half_width_m_ - corridor.right_m;
        }
        break;
      case WallMode::Left:
        e = corridor.left_m - p.wall_distance_m;
        break;
      case WallMode::Right:
        e = p.wall_distance_m - corridor.right_m;
        break;
    }
    const double lateral =
        std::clamp(p.lateral_gain_1_s * e, -p.max_lateral_speed_m_s, p.max_lateral_speed_m_s);
    const double ca = std::cos(axis), sa = std::sin(axis);
    vx = ca * forward - sa * lateral;
    vy = sa * forward + ca * lateral;
    yaw_rate = std::clamp(p.yaw_gain_1_s * axis, -p.max_yaw_rate_rad_s, p.max_yaw_rate_rad_s);

    if (stopped_) {
      cmd.status = corridor.end_wall ? LocalStatus::DeadEnd : LocalStatus::Blocked;
    } else if (allowed < p.speed_m_s) {
      cmd.status = LocalStatus::Slowing;
    } else {
      cmd.status = LocalStatus::Following;
    }
  } else {
    cmd.status = LocalStatus::NoWalls;
  }

  // Slew from the last command (the first update starts from rest).
  const double dv = p.max_accel_m_s2 * dt_s;
  vx_ = toward(vx_, vx, dv);
  vy_ = toward(vy_, vy, dv);
  yaw_rate_ = toward(yaw_rate_, yaw_rate, p.max_yaw_accel_rad_s2 * dt_s);

  double vz = 0.0;
  if (std::isfinite(p.height_m) && std::isfinite(state.height_m)) {
    vz = std::clamp(p.height_gain_1_s * (p.height_m - state.height_m), -p.max_climb_m_s,
                    p.max_climb_m_s);
  }
  cmd.setpoint.velocity_m_s = Eigen::Vector3d(vx_, vy_, vz);
  cmd.setpoint.yaw_rate_rad_s = yaw_rate_;
  return cmd;
}

}  // namespace hero::planners
