#pragma once
// Gains, limits and landing/take-off profiles of the flight controller, with defaults for the
// ~1.5 kg mine-exploration quadrotor (thrust-to-weight 2, 20 ms motors) flown at 200-500 Hz. The
// reasoning behind every default is in docs/controllers.md.
#include <Eigen/Core>

#include "controllers/vehicle_model.hpp"

namespace hero::controllers {

// Translational cascade: position error -> velocity command -> acceleration command (PID on
// velocity). Gains in 1/s (position, velocity) and 1/s^2 (velocity integral).
struct TranslationGains {
  double position_xy = 1.0;
  double position_z = 1.5;
  double velocity_xy = 2.0;
  double velocity_z = 4.0;
  double velocity_integral_xy = 0.4;
  double velocity_integral_z = 1.0;
  // Anti-windup: the integral learns only while the velocity error is within this band (a
  // transient is the proportional term's job; the integral is for steady biases: wind, mass,
  // drag) ...
  double integral_band_m_s = 0.5;
  // ... and its contribution is clamped to these accelerations (m/s^2).
  double integral_limit_xy_m_s2 = 1.5;
  double integral_limit_z_m_s2 = 3.0;
};

// Rotational cascade: SO(3) attitude error (Lee et al.) -> body-rate command -> torque.
struct AttitudeGains {
  Eigen::Vector3d attitude{6.0, 6.0, 3.0};  // 1/s: rate command per rad of attitude error
  Eigen::Vector3d rate{20.0, 20.0, 10.0};   // 1/s: angular acceleration per rad/s of rate error
  Eigen::Vector3d rate_integral{2.0, 2.0, 1.0};  // 1/s^2
  // Anti-windup: the rate integral's contribution is clamped to this fraction of max_torque_nm.
  double rate_integral_limit_fraction = 0.2;
};

struct Limits {
  double max_tilt_rad = 0.5236;  // 30 deg between body z and world z
  double max_speed_xy_m_s = 2.0;
  double max_climb_m_s = 1.0;
  double max_descent_m_s = 0.8;
  double max_accel_xy_m_s2 = 3.0;
  double max_accel_up_m_s2 = 3.0;
  double max_accel_down_m_s2 = 2.0;  // below gravity: the thrust never drops to zero in flight
  // Collective thrust range in flight, as fractions of VehicleModel::max_total_thrust_n: the top
  // leaves rotor headroom for attitude, the bottom keeps the rotors spinning (attitude authority).
  double max_thrust_fraction = 0.9;
  double min_thrust_fraction = 0.1;
  Eigen::Vector3d max_body_rate_rad_s{3.0, 3.0, 1.5};
};

struct TakeoffParams {
  double climb_rate_m_s = 0.5;       // used when the setpoint gives none
  double approach_accel_m_s2 = 0.5;  // the climbing reference slows into the target height
  double spool_up_s = 0.5;         // thrust ceiling ramps from 0 to full over this time when armed
  double airborne_height_m = 0.1;  // height gained over the armed height that means "airborne"
  double reached_tolerance_m = 0.1;  // |height - target| that completes the take-off
};

// Attitude-only landing (only R, omega and a are trusted): the vertical velocity is integrated
// from the accelerometer from the mode's entry, the descent-speed reference ramps to
// descent_speed_m_s, the thrust follows from the learned hover thrust.
struct AttitudeLandParams {
  double descent_speed_m_s = 0.3;
  double descent_accel_m_s2 = 0.5;  // how fast the descent-speed reference ramps
  double velocity_gain = 2.0;       // 1/s, on the accelerometer-integrated vertical velocity
  // Touchdown: upward acceleration the thrust does not explain (the floor's reaction) ...
  double touchdown_accel_m_s2 = 10.0;
  // ... or the same integrated over a leaky window: the velocity the floor took away.
  double touchdown_dv_m_s = 0.12;
  double touchdown_window_s = 0.1;
  double spin_down_s = 0.5;  // after touchdown: thrust ramps to zero, then motors off
  // During the spin-down the accelerometer-integrated vertical velocity must stay where the
  // touchdown left it (near zero: the floor holds the vehicle); falling this much faster withdraws
  // the touchdown, and the thrust comes back at once (the floor fell away: a step off which a
  // vehicle touching down sliding drops, or a false touchdown in the air).
  double touchdown_abort_dv_m_s = 0.3;
  // The landing never makes the vehicle climb: upward acceleration (thrust above the learned
  // hover thrust) is allowed only to brake a descent faster than descent_speed_m_s that a Good
  // vertical velocity reported at the start, plus this much velocity change for the speed
  // control's own overshoot. A vertical velocity that was Bad at the start (a failing stream's
  // last value) is not trusted: the descent starts from 0.
  double max_up_dv_m_s = 0.1;
  // A landing begun on or just above the floor (a take-off cut short) has no impact to feel:
  // touchdown is also the vehicle not descending — the accelerometer-integrated vertical velocity
  // within still_speed_m_s of zero — while the reference asks for the full descent speed and the
  // thrust is more than still_deficit below hover, for still_s.
  double still_speed_m_s = 0.1;
  double still_deficit = 0.03;
  double still_s = 1.0;
  // While the quality vector vouches for the vertical velocity, the accelerometer-integrated
  // estimate is pulled towards it (gain 1 / this, s; the error settles in about twice this), and
  // the accelerometer's bias is learned from the difference (a critically damped second-order
  // complementary filter): an accelerometer bias cannot then speed a long descent up into the
  // floor or turn it into a climb. 0: accelerometer only.
  double measured_vz_blend_s = 0.5;
  // A landing that starts without a vouched vertical velocity starts from the vouched one at least
  // this long (s, <= 1) before the last vouched one (the failing stream's last window), carried
  // forward with the accelerometer; from the commanded one when the controller's history (its
  // last 512 updates) holds none or a step without the accelerometer since.
  double vz_lookback_s = 0.5;
  // In every mode, while the quality vector vouches for the vertical velocity, the controller
  // learns each accelerometer's vertical bias (HeRO's and the autopilot's) with the same filter
  // (time constant this, s; 0: not learned), so that a landing that starts without a vouched v_z
  // integrates an accelerometer it has already calibrated (from the record the lookback takes,
  // before the failing stream's last window). Uncalibrated, a bias of 0.1 m/s^2 turns a 0.3 m/s
  // descent into a hover in 3 s, and the landing hovers on its learned hover thrust until it
  // drifts into the roof. The learned bias is clamped to +-max_learned_bias_m_s2.
  double flight_bias_tau_s = 2.0;
  double max_learned_bias_m_s2 = 1.0;
};

// Open-loop landing (nothing trusted): thrust = hover - m * descent_accel until the descent speed
// is reached, then hover * (1 - coast_deficit) (slightly below the weight, so the vehicle stays on
// the floor once there), for max_height_m / descent_speed_m_s + settle_s, then spin down and off.
struct OpenLoopLandParams {
  double descent_speed_m_s = 0.7;
  double descent_accel_m_s2 = 1.0;
  double coast_deficit = 0.005;
  double max_height_m = 3.0;  // the highest it is expected to start from
  double settle_s = 2.0;
  double spin_down_s = 0.5;
  // With the autopilot's own attitude (FlightController::update's `autopilot`), the landing is
  // flown as AttitudeLand on it, and while the autopilot's dead-reckoned velocity is valid the
  // horizontal velocity is braked: a = -brake_gain x v, at most max_brake_accel_m_s2.
  double brake_gain_1_s = 1.0;
  double max_brake_accel_m_s2 = 1.0;
};

struct ControllerParams {
  VehicleModel vehicle;
  TranslationGains translation;
  AttitudeGains attitude;
  Limits limits;
  TakeoffParams takeoff;
  AttitudeLandParams attitude_land;
  OpenLoopLandParams open_loop_land;
  // Time between updates above this (or the first update) is taken as nominal_dt_s, so a pause
  // does not kick the integrators.
  double nominal_dt_s = 0.004;
  double max_dt_s = 0.05;
  // A closed-loop mode fed unusable state (non-finite or invalid) holds level on the hover thrust;
  // after this long it lands by itself (AttitudeLand if the attitude is usable, else OpenLoopLand).
  double bad_input_timeout_s = 0.5;
  // A mode switch blends the thrust from the old mode's last value over this time (bumpless).
  double mode_blend_s = 0.2;
};

// Throws std::invalid_argument naming the first field out of range (non-finite, non-positive
// mass, inertia, gains or limits, a tilt outside (0, 80 deg), a thrust range that cannot hover).
void validate(const ControllerParams& params);

}  // namespace hero::controllers
