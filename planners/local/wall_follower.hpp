#pragma once
// The Local service's motion: follow the tunnel from the LiDAR's corridor estimate, without a
// position (wall following, corridor centring, obstacle stop), and hover in place.
//
// Output: a controllers::ControlSetpoint in ControlMode::Velocity, velocity in the heading frame
// (x forward and horizontal, y left, z up) and a yaw rate; the flight controller closes that loop
// on the estimated velocity, which Local requires to be Good. Law (docs/local_behaviors.md), in the
// axis frame (x along the tunnel axis, the direction closest to the heading; y left):
//   forward = min(speed, sqrt(2 braking_decel (free_ahead - stop))) * cos(heading error shaped to
//             reach 0 at max_heading_error_rad); 0 once stopped (free_ahead <= stop, released
//             beyond stop + stop_hysteresis_m)
//   lateral = clamp(lateral_gain * e, +-max_lateral_speed), e from the mode (centre: -offset, or
//             with one wall seen, or the width jumping up by width_jump_m, the last half width
//             from the nearer wall; left: left_m - wall_distance; right: wall_distance - right_m)
//   yaw rate = clamp(yaw_gain * axis, +-max_yaw_rate)
//   vertical = clamp(height_gain * (height_m - state.height_m), +-max_climb) when both are finite,
//             else 0
// rotated into the heading frame, and slew-limited (max_accel_m_s2, max_yaw_accel_rad_s2). The axis
// of a scan older than now is corrected by the heading change since it (relative yaw only). No
// usable corridor (invalid, or older than corridor_timeout_s), or the wall the mode follows not
// seen: hover (zero velocity) with a status saying why.
//
// Pure: time comes in as now_us; no clock, no allocation. Not thread-safe (one caller).
#include <cstdint>
#include <limits>

#include "controllers/control_setpoint.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"
#include "mobility_services/service_interfaces.hpp"
#include "planners/local/corridor_estimator.hpp"

namespace hero::planners {

// What the wall follower keeps to: the mobility service's own WallSide (one enum for the tree's
// WallFollow side, the service interface and the behaviour). Centre: the corridor's centre line;
// Left / Right: wall_distance_m from that wall.
// Spelled by mobility::toString / parseWallSide.
using WallMode = mobility::WallSide;

enum class LocalStatus : std::uint8_t {
  Following = 0,  // at the set speed along the axis
  Slowing = 1,    // braking for an obstacle ahead: speed ramping down
  Blocked = 2,    // an obstacle within stop_distance_m, the corridor goes on beside it: stopped
  DeadEnd = 3,    // the corridor ends within stop_distance_m: stopped
  NoWalls = 4,    // no usable corridor estimate (or not the wall the mode follows): hovering
  Hovering = 5,   // hover in place on request (hoverSetpoint)
};
const char* toString(LocalStatus status);

struct WallFollowParams {
  double speed_m_s = 1.0;  // cruise along the axis, (0, 5]
  WallMode mode = WallMode::Centre;
  double wall_distance_m = 1.0;  // Left/Right: distance to hold, > 0
  double lateral_gain_1_s = 0.8;
  double max_lateral_speed_m_s = 0.5;
  double yaw_gain_1_s = 1.0;
  double max_yaw_rate_rad_s = 0.5;
  // Forward speed follows a constant-deceleration profile to zero at stop_distance_m before the
  // obstacle (from 1 m/s at 0.4 m/s^2 it starts slowing 1.25 m before), so the stop is reached in
  // finite time; stopped, it moves on only once the free distance exceeds stop + hysteresis.
  double stop_distance_m = 1.5;
  double braking_decel_m_s2 = 0.4;
  double stop_hysteresis_m = 0.3;
  // Forward speed scales with cos(heading error * pi/2 / max_heading_error_rad): zero when the
  // heading is this far off the axis (a turn at a bend is flown nearly on the spot).
  double max_heading_error_rad = 1.0;
  double max_accel_m_s2 = 1.0;
  double max_yaw_accel_rad_s2 = 2.0;
  // Height above ground to hold (needs HeroState::height_m); NaN: no height loop (vertical 0).
  double height_m = std::numeric_limits<double>::quiet_NaN();
  double height_gain_1_s = 1.0;
  double max_climb_m_s = 0.5;
  // A corridor estimate older than this is not used (hover).
  double corridor_timeout_s = 0.5;
  // Centre mode: a width more than this above the last one (both walls seen) is an opening on one
  // side, not the tunnel: the nearer wall is followed at the last half width until it narrows.
  double width_jump_m = 0.8;
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const WallFollowParams& p);

// Hover in place without a position: Velocity mode at zero velocity and zero yaw rate.
controllers::ControlSetpoint hoverSetpoint();

struct LocalCommand {
  controllers::ControlSetpoint setpoint;
  LocalStatus status = LocalStatus::NoWalls;
  // What the law used, for logs: axis in the heading frame now (rad), free distance ahead (m).
  double axis_rad = std::numeric_limits<double>::quiet_NaN();
  double free_ahead_m = std::numeric_limits<double>::quiet_NaN();
};

class WallFollower {
 public:
  // Throws std::invalid_argument on bad parameters.
  explicit WallFollower(WallFollowParams params = {});

  const WallFollowParams& params() const { return params_; }

  // One step at now_us with the latest corridor estimate (its stamp may be older) and the state
  // (attitude for the relative heading change, height for the height loop).
  LocalCommand update(const CorridorEstimate& corridor, const estimation::HeroState& state,
                      TimeUs now_us);

  // Forget the slew history (the next update starts from zero velocity).
  void reset();

 private:
  WallFollowParams params_;
  bool has_last_ = false;
  TimeUs last_us_ = 0;
  double vx_ = 0.0, vy_ = 0.0, yaw_rate_ = 0.0;  // last command, heading frame
  bool stopped_ = false;                         // at an obstacle, until the hysteresis releases
  // Centre mode: half the corridor width when both walls were last seen, held from the one wall
  // left while the other is missing (NaN before both were seen: no lateral correction then).
  double half_width_m_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace hero::planners
