#pragma once
// The Attitude service's landing, as a small stateful profile the executive steps: when the
// horizontal velocity is still Good it first brakes to a stop in Velocity mode (a descent flown
// level keeps whatever horizontal speed it started with, and the drone would touch down sliding),
// then it hands the descent to the controller's AttitudeLand mode (level, accelerometer-closed
// descent speed, touchdown detection, spin-down: docs/controllers.md), which it does not
// duplicate; while the velocity stays Good it damps the horizontal drift of that descent, and
// without it the rock the LiDAR sees beside the vehicle (RockAround) pushes it away. Landed
// comes from the controller's status; Failed when the attitude group itself goes Bad (an open-loop
// landing is then needed) or no touchdown came within timeout_s.
//
// Pure: time comes in as now_us, no clock, no allocation. Not thread-safe.
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"
#include "planners/landing/landing_status.hpp"
#include "planners/local/near_rock.hpp"

namespace hero::planners {

struct AttitudeLandingParams {
  double brake_speed_m_s = 0.15;  // braking is over below this horizontal speed (> 0)
  double max_brake_s = 3.0;       // and after this long at most (>= 0; 0: no braking)
  // During the descent, while the horizontal velocity stays Good, a horizontal acceleration of
  // -damping_per_s * v (heading frame, at most max_damping_accel_m_s2) keeps a small attitude
  // error from turning into a drift into the wall on a long descent (>= 0; 0: level only).
  double damping_per_s = 2.0;
  double max_damping_accel_m_s2 = 1.0;  // >= 0
  // During the descent, without a Good horizontal velocity, rock the latest scan saw nearer than
  // its reach (RockAround) moves the vehicle away from it. The speed at which the vehicle moves
  // away is measured by how fast the nearest rock's distance grows between successive scans
  // (low-passed). It is steered to keep_off_gain_per_s per metre inside the reach, at most
  // keep_off_speed_m_s: an acceleration of keep_off_damping_per_s times the difference, along the
  // direction away, within +-max_keep_off_accel_m_s2 (all >= 0; max 0: off). The vehicle leaves
  // the reach slowly and does not bounce from wall to wall. A level descent on an attitude 0.8 deg
  // off level drifted 1.8 m into a wall in a deep-mine campaign.
  double keep_off_gain_per_s = 1.0;
  double keep_off_speed_m_s = 0.2;
  double keep_off_damping_per_s = 2.0;
  double max_keep_off_accel_m_s2 = 0.8;
  double timeout_s = 60.0;  // no touchdown after this: Failed (> 0)
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const AttitudeLandingParams& p);

class AttitudeLanding {
 public:
  enum class Phase : std::uint8_t { NotStarted, Braking, Descending, Done };

  explicit AttitudeLanding(AttitudeLandingParams params = {});

  // Starts (or restarts) the profile at now_us.
  void start(TimeUs now_us);
  // One step: the setpoint to pass to FlightController::update at now_us. `controller` is the
  // controller's status after its previous update. Before start() it starts at now_us. rock:
  // what the latest LiDAR scan saw beside the vehicle (nullptr, or one older than 0.5 s: nothing).
  controllers::ControlSetpoint step(const estimation::HeroState& state, TimeUs now_us,
                                    const controllers::ControllerStatus& controller,
                                    const RockAround* rock = nullptr);

  LandingStatus status() const { return status_; }
  Phase phase() const { return phase_; }
  // Why it failed ("" otherwise).
  const char* reason() const { return reason_; }

 private:
  AttitudeLandingParams params_;
  Phase phase_ = Phase::NotStarted;
  LandingStatus status_ = LandingStatus::NotStarted;
  const char* reason_ = "";
  TimeUs start_us_ = 0;
  TimeUs phase_start_us_ = 0;
  // Keep-off: the scan last seen, its nearest rock, and the filtered speed away from it.
  TimeUs rock_stamp_us_ = -1;
  double rock_nearest_m_ = 0.0;
  double away_m_s_ = 0.0;
  bool has_away_speed_ = false;

  // The keep-off's horizontal acceleration, world axes (zero when nothing is near).
  Eigen::Vector2d keepOff(const RockAround* rock, TimeUs now_us);
};

const char* toString(AttitudeLanding::Phase phase);

}  // namespace hero::planners
