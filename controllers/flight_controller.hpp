#pragma once
// The flight controller: one object per vehicle that turns the estimator's HeroState and a mode
// setpoint from the mobility services into a collective thrust and body torques.
//
// Cascade (docs/controllers.md has the equations): position -> velocity -> acceleration (PI on
// velocity with feed-forward, anti-windup) -> thrust vector with tilt and thrust limits -> desired
// attitude (Lee, Leok & McClamroch's SO(3) construction from thrust direction and yaw) -> SO(3)
// attitude error -> body-rate command (rate limits) -> torque (PI on rate, gyroscopic term).
//
// Pure: time comes in as now_us, no clock is read, nothing is allocated in update(). Mode switches
// are bumpless: integrators carry over between the modes that share them and the thrust is blended
// from its last value. Not thread-safe (one caller).
//
// Bad input never propagates: a closed-loop mode whose state fields (or setpoint fields) are not
// finite reports the fault and, on the floor, keeps the motors off; in flight it holds level on the
// learned hover thrust with its integrators frozen, and if that lasts
// ControllerParams::bad_input_timeout_s it lands by itself (AttitudeLand when the attitude is still
// usable, OpenLoopLand otherwise) until reset() or a new setpoint mode.
#include <array>
#include <optional>

#include "controllers/attitude_control.hpp"
#include "controllers/attitude_estimator.hpp"
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "controllers/controller_params.hpp"
#include "controllers/touchdown_detector.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"

namespace hero::controllers {

class FlightController {
 public:
  // Throws std::invalid_argument when a parameter is out of range (see validate()).
  explicit FlightController(ControllerParams params);

  const ControllerParams& params() const { return params_; }

  // One control step at time now_us. If now_us goes backwards, nothing is integrated and the step
  // runs on the last good stamp.
  //
  // `autopilot`: the autopilot's own attitude estimate (AttitudeEstimator on its own IMU), when
  // the vehicle has one. While it is valid the attitude loop runs on it instead of HeRO's attitude
  // (and its accelerometer stands in when HeRO has none), and OpenLoopLand, which otherwise holds
  // zero torque on a thrust profile, levels on it and descends as AttitudeLand does — the
  // vertical velocity integrated from the autopilot's accelerometer, touchdown from its signature.
  ControlOutput update(const estimation::HeroState& state, const ControlSetpoint& sp, TimeUs now_us,
                       const ContactHint& contact = {}, const AutopilotAttitude& autopilot = {});

  // Back to the constructed state: Idle, motors off, integrators and learned hover thrust cleared.
  void reset();

  ControllerStatus status() const { return status_; }

 private:
  struct Measured;  // the state fields a step uses, checked, in world axes

  void enterMode(ControlMode mode, const Measured& m, TimeUs now_us);
  InputFault checkInput(const Measured& m, const ControlSetpoint& sp, ControlMode mode) const;
  ControlOutput runIdle();
  ControlOutput runCascade(const Measured& m, const ControlSetpoint& sp, ControlMode mode,
                           double dt_s, TimeUs now_us, const ContactHint& contact);
  ControlOutput runHoldLevel(const Measured& m, double dt_s, TimeUs now_us);
  ControlOutput runAttitudeLand(const Measured& m, const ControlSetpoint& sp, double dt_s,
                                TimeUs now_us, const ContactHint& contact);
  ControlOutput runOpenLoopLand(TimeUs now_us, const ContactHint& contact);
  ControlOutput runOwnAttitudeLand(const Measured& m, double dt_s, TimeUs now_us,
                                   const ContactHint& contact);
  ControlOutput attitudeOutput(const Measured& m, const Eigen::Matrix3d& R_sp,
                               double yaw_rate_ff_rad_s, double thrust_n, double dt_s,
                               bool integrate);
  ControlOutput startSpinDown(TimeUs now_us, double spin_down_s);
  ControlOutput spinDown(TimeUs now_us, double spin_down_s);
  double blendThrust(double thrust_n, TimeUs now_us);
  void updateAirborne(const Measured& m, const ContactHint& contact);
  void integrateYawRef(double yaw_rate_rad_s, double yaw_now_rad, double dt_s);
  void followYaw(double yaw_target_rad, double yaw_now_rad);

  ControllerParams params_;
  ControllerStatus status_;
  AttitudeController attitude_;
  TouchdownDetector touchdown_;

  ControlMode active_ = ControlMode::Idle;
  ControlMode commanded_ = ControlMode::Idle;
  bool has_last_update_ = false;
  TimeUs last_update_us_ = 0;
  TimeUs mode_entry_us_ = 0;
  TimeUs armed_since_us_ = 0;
  double last_thrust_n_ = 0.0;
  double thrust_filtered_n_ = 0.0;  // last_thrust_n_ through the motor lag

  Eigen::Vector3d velocity_integral_ = Eigen::Vector3d::Zero();  // m/s^2, world axes
  double hover_thrust_n_ = 0.0;  // learned: mass * (g + vertical integral)
  double yaw_ref_rad_ = 0.0;     // modes that command a yaw rate integrate it here
  double height_ref_m_ = 0.0;    // Takeoff's climbing reference
  double armed_height_m_ = 0.0;  // height when armed, for the airborne test
  bool height_known_ = false;
  double last_vz_m_s_ = 0.0;      // last vertical velocity a closed-loop mode trusted
  double last_vz_cmd_m_s_ = 0.0;  // and the vertical velocity it commanded (0 on the floor)

  // The recent vertical velocities, whether the quality vector vouched for them, and the
  // accelerometer's vertical velocity change over each step: a landing that starts without a
  // vouched v_z takes the last vouched one at least attitude_land.vz_lookback_s old (before the
  // failing stream's last window) carried forward with the accelerometer.
  struct VzRecord {
    TimeUs stamp_us = 0;
    double vz_m_s = 0.0;
    bool good = false;
    bool accel_ok = false;
    double accel_dv_m_s = 0.0;  // (a_world.z - its learned bias) * dt of the step that ended here
    std::array<double, 2> az_bias_m_s2{};  // the accelerometers' learned biases at this step
  };
  static constexpr std::size_t kVzHistory = 512;  // the last 512 updates: 2 s at 250 Hz
  std::array<VzRecord, kVzHistory> vz_history_{};
  std::size_t vz_history_size_ = 0, vz_history_next_ = 0;
  void recordVz(const Measured& m, TimeUs now_us, double dt_s);
  // The open-loop landing's brake on the autopilot's dead-reckoned velocity, heading frame.
  Eigen::Vector2d ownBrakeHeading(double yaw_rad) const;
  // The lookback estimate carried forward to the last recorded step (vz NaN when the history
  // holds no vouched v_z old enough or a step without the accelerometer since it) and the
  // accelerometers' biases as learned at the record it starts from.
  struct Lookback {
    double vz_m_s = 0.0;
    std::array<double, 2> az_bias_m_s2{};
  };
  Lookback vouchedVzCarriedForward() const;

  // Each accelerometer's vertical bias, learned while the vertical velocity is vouched for
  // (attitude_land.flight_bias_tau_s): [0] HeRO's, [1] the autopilot's.
  struct AccelBias {
    bool tracking = false;
    double vz_m_s = 0.0;  // the accelerometer-integrated vertical velocity, pulled to the vouched
    double bias_m_s2 = 0.0;
  };
  std::array<AccelBias, 2> accel_bias_{};
  void learnAccelBias(AccelBias& b, bool accel_ok, double az_m_s2, const Measured& m, double dt_s);
  int land_accel_source_ = 0;  // whose accelerometer the landing integrates (its bias applies)

  // Mode-switch blend.
  double blend_from_thrust_n_ = 0.0;
  TimeUs blend_start_us_ = 0;
  bool blending_ = false;

  // Landings.
  double land_vz_est_m_s_ = 0.0;
  double land_az_bias_m_s2_ = 0.0;  // the landing's estimate of the accelerometer's z bias
  double land_vz_ref_m_s_ = 0.0;
  double land_up_dv_left_m_s_ = 0.0;  // upward velocity change the landing may still command
  double land_still_s_ = 0.0;         // not descending on less than hover thrust for this long
  bool spinning_down_ = false;
  double land_vz_touchdown_m_s_ = 0.0;  // the landing's v_z once the touchdown's step was in it
  TimeUs spin_down_start_us_ = 0;
  double spin_down_from_n_ = 0.0;

  // The autopilot's velocity at this step (own-attitude landing's brake).
  bool own_velocity_valid_ = false;
  Eigen::Vector3d own_velocity_world_ = Eigen::Vector3d::Zero();

  // Bad input.
  bool bad_input_ = false;
  TimeUs bad_since_us_ = 0;
};

}  // namespace hero::controllers
