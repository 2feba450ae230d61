#include "controllers/flight_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/thrust_vector.hpp"

namespace hero::controllers {
namespace {

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

// World-z rotation of a heading-frame horizontal vector.
Eigen::Vector2d headingToWorld(double yaw_rad, double x, double y) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return {c * x - s * y, s * x + c * y};
}

// The world acceleration an accelerometer's specific force means at attitude R.
Eigen::Vector3d accelerationWorld(const Eigen::Matrix3d& R, const Eigen::Vector3d& f_body,
                                  double g) {
  return R * f_body - Eigen::Vector3d(0.0, 0.0, g);
}

// One step of a critically damped second-order complementary filter: the vouched vertical
// velocity pulls the accelerometer-integrated one, vz (gain 1/tau), and the residual teaches the
// accelerometer's bias (gain 1/(4 tau^2)). Returns the bias's change.
double pullToVouched(double vouched_m_s, double tau_s, double dt_s, double& vz_m_s) {
  const double residual = vouched_m_s - vz_m_s;
  vz_m_s += std::min(1.0, dt_s / tau_s) * residual;
  return -residual * dt_s / (4.0 * tau_s * tau_s);
}

}  // namespace

// The state fields one step uses, checked once and turned into world axes.
struct FlightController::Measured {
  bool valid = false;
  bool attitude_ok = false;  // q and omega finite, q unit-like
  bool position_ok = false;
  bool velocity_ok = false;               // all of v_body
  bool vertical_velocity_ok = false;      // at least the vertical: v_world.z is usable
  bool vertical_velocity_good = false;    // and the quality vector vouches for it
  bool horizontal_velocity_good = false;  // v_body usable and the quality vector vouches for v_xy
  bool accel_ok = false;
  int accel_source = 0;  // a_world is HeRO's acceleration (0) or the autopilot's (1)
  bool height_ok = false;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_world = Eigen::Vector3d::Zero();
  double height_m = 0.0;  // height_m when finite, else p_world.z
  double yaw_rad = 0.0;

  explicit Measured(const estimation::HeroState& s) {
    valid = s.valid;
    const double qn = s.q_world_body.norm();
    attitude_ok =
        s.q_world_body.coeffs().allFinite() && std::abs(qn - 1.0) < 1e-3 && finite(s.omega_body);
    if (attitude_ok) {
      R = s.q_world_body.normalized().toRotationMatrix();
      omega_body = s.omega_body;
      yaw_rad = yawOf(R);
    }
    position_ok = finite(s.p_world);
    if (position_ok) p_world = s.p_world;
    velocity_ok = attitude_ok && finite(s.v_body);
    if (velocity_ok) {
      v_body = s.v_body;
      v_world = R * s.v_body;
    } else if (attitude_ok && std::isfinite(s.v_body.z())) {
      // Only the vertical is known (an estimator may blank a bad horizontal velocity): the world
      // vertical speed with the unknown horizontal body components taken as zero, which is off by
      // sin(tilt) times the horizontal speed.
      v_world.z() = R(2, 2) * s.v_body.z();
    }
    finishFrom(s);
  }

  // The autopilot's attitude replaces HeRO's in the attitude loop; its accelerometer stands in
  // for HeRO's acceleration when HeRO has none.
  void useAutopilot(const estimation::HeroState& s, const AutopilotAttitude& a, double g) {
    attitude_ok = true;
    R = a.q_world_body.normalized().toRotationMatrix();
    omega_body = a.omega_body;
    yaw_rad = yawOf(R);
    velocity_ok = finite(s.v_body);
    v_world = Eigen::Vector3d::Zero();
    if (velocity_ok) {
      v_world = R * s.v_body;
    } else if (std::isfinite(s.v_body.z())) {
      v_world.z() = R(2, 2) * s.v_body.z();
    }
    vertical_velocity_ok = velocity_ok || std::isfinite(s.v_body.z());
    vertical_velocity_good = vertical_velocity_ok && s.quality.vz;
    horizontal_velocity_good = velocity_ok && s.quality.vxy;
    // HeRO's acceleration is its IMU's: stale once HeRO's attitude group is Bad.
    if (accel_ok && s.quality.att) {
      a_world = R * s.a_body;
    } else {
      accel_ok = a.specific_force_body.allFinite();
      accel_source = 1;
      a_world = accel_ok ? accelerationWorld(R, a.specific_force_body, g) : Eigen::Vector3d::Zero();
    }
  }

  // The fields after the attitude and velocity (the constructor's tail).
  void finishFrom(const estimation::HeroState& s) {
    vertical_velocity_ok = velocity_ok || (attitude_ok && std::isfinite(s.v_body.z()));
    vertical_velocity_good = vertical_velocity_ok && s.quality.vz;
    horizontal_velocity_good = velocity_ok && s.quality.vxy;
    accel_ok = attitude_ok && finite(s.a_body);
    if (accel_ok) a_world = R * s.a_body;
    if (std::isfinite(s.height_m)) {
      height_ok = true;
      height_m = s.height_m;
    } else if (std::isfinite(s.p_world.z())) {
      height_ok = true;
      height_m = s.p_world.z();
    }
  }
};

FlightController::FlightController(ControllerParams params) : params_(std::move(params)) {
  validate(params_);
  reset();
}

void FlightController::reset() {
  status_ = ControllerStatus{};
  attitude_.reset();
  touchdown_.reset();
  active_ = ControlMode::Idle;
  commanded_ = ControlMode::Idle;
  has_last_update_ = false;
  last_update_us_ = 0;
  mode_entry_us_ = 0;
  armed_since_us_ = 0;
  last_thrust_n_ = 0.0;
  thrust_filtered_n_ = 0.0;
  velocity_integral_.setZero();
  hover_thrust_n_ = params_.vehicle.hoverThrustN();
  yaw_ref_rad_ = 0.0;
  height_ref_m_ = 0.0;
  armed_height_m_ = 0.0;
  height_known_ = false;
  last_vz_m_s_ = 0.0;
  last_vz_cmd_m_s_ = 0.0;
  vz_history_size_ = 0;
  vz_history_next_ = 0;
  accel_bias_ = {};
  land_accel_source_ = 0;
  blending_ = false;
  blend_from_thrust_n_ = 0.0;
  blend_start_us_ = 0;
  land_vz_est_m_s_ = 0.0;
  land_az_bias_m_s2_ = 0.0;
  land_vz_ref_m_s_ = 0.0;
  spinning_down_ = false;
  land_vz_touchdown_m_s_ = 0.0;
  spin_down_start_us_ = 0;
  spin_down_from_n_ = 0.0;
  bad_input_ = false;
  bad_since_us_ = 0;
  status_.hover_thrust_n = hover_thrust_n_;
}

void FlightController::learnAccelBias(AccelBias& b, bool accel_ok, double az_m_s2,
                                      const Measured& m, double dt_s) {
  const AttitudeLandParams& p = params_.attitude_land;
  if (p.flight_bias_tau_s <= 0.0 || !accel_ok || !m.vertical_velocity_good) {
    b.tracking = false;
    return;
  }
  if (!b.tracking) {
    b.tracking = true;
    b.vz_m_s = m.v_world.z();
    return;
  }
  // The landing's filter, slower: a failing stream's last window moves the bias little before the
  // quality goes Bad.
  b.vz_m_s += (az_m_s2 - b.bias_m_s2) * dt_s;
  const double change = pullToVouched(m.v_world.z(), p.flight_bias_tau_s, dt_s, b.vz_m_s);
  b.bias_m_s2 = std::clamp(b.bias_m_s2 + change, -p.max_learned_bias_m_s2, p.max_learned_bias_m_s2);
}

void FlightController::recordVz(const Measured& m, TimeUs now_us, double dt_s) {
  VzRecord& r = vz_history_[vz_history_next_];
  r.stamp_us = now_us;
  r.good = m.vertical_velocity_good;
  r.vz_m_s = m.vertical_velocity_ok ? m.v_world.z() : 0.0;
  r.accel_ok = m.accel_ok;
  r.accel_dv_m_s =
      m.accel_ok ? (m.a_world.z() - accel_bias_[m.accel_source].bias_m_s2) * dt_s : 0.0;
  for (std::size_t k = 0; k < accel_bias_.size(); ++k) r.az_bias_m_s2[k] = accel_bias_[k].bias_m_s2;
  vz_history_next_ = (vz_history_next_ + 1) % kVzHistory;
  vz_history_size_ = std::min(vz_history_size_ + 1, kVzHistory);
}

FlightController::Lookback FlightController::vouchedVzCarriedForward() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double lookback_s = params_.attitude_land.vz_lookback_s;
  // Newest first. The failing window ends at the newest vouched record (a landing may start some
  // time after the quality went Bad: a bad-input timeout, a braking phase); the record taken is
  // the newest vouched one at least lookback_s older than that.
  std::optional<TimeUs> last_vouched_us;
  double carried_m_s = 0.0;  // the accelerometer's change over the records newer than r
  for (std::size_t k = 0; k < vz_history_size_; ++k) {
    const VzRecord& r = vz_history_[(vz_history_next_ + kVzHistory - 1 - k) % kVzHistory];
    if (r.good && !last_vouched_us) last_vouched_us = r.stamp_us;
    if (r.good && toSeconds(*last_vouched_us - r.stamp_us) >= lookback_s) {
      return {r.vz_m_s + carried_m_s, r.az_bias_m_s2};
    }
    // A step the accelerometer cannot carry the velocity over.
    if (!r.accel_ok) return {nan, {}};
    carried_m_s += r.accel_dv_m_s;
  }
  return {nan, {}};
}

void FlightController::enterMode(ControlMode mode, const Measured& m, TimeUs now_us) {
  const bool was_armed = status_.motors_armed;
  active_ = mode;
  mode_entry_us_ = now_us;
  bad_input_ = false;

  // The horizontal integral only means something to the modes that close a horizontal loop.
  if (mode != ControlMode::Position && mode != ControlMode::Velocity &&
      mode != ControlMode::Takeoff) {
    velocity_integral_.x() = 0.0;
    velocity_integral_.y() = 0.0;
  }
  if (m.attitude_ok) yaw_ref_rad_ = m.yaw_rad;
  if (m.height_ok) height_ref_m_ = m.height_m;

  status_.takeoff_complete = false;
  status_.touchdown_detected = false;
  status_.touchdown_us = 0;
  status_.landed = false;
  spinning_down_ = false;
  touchdown_.reset();

  if (!was_armed && (mode == ControlMode::AttitudeLand || mode == ControlMode::OpenLoopLand)) {
    // Nothing to land: already on the floor with the motors off.
    status_.landed = true;
  }
  blending_ = was_armed;
  blend_from_thrust_n_ = last_thrust_n_;
  blend_start_us_ = now_us;

  // A landing starts from the last vertical velocity only while the quality vector still vouches
  // for it: a stream that is failing may have put a wrong one in its last window. Otherwise from
  // the vertical velocity the closed loop was commanding, which the vehicle was flying (a take-off
  // cut short is climbing: taken as 0, the landing would only slow the climb, never stop it).
  // Better than the command (which a vehicle far off its path was not flying): the last vouched
  // vertical velocity from before the failing stream's last window, carried forward with the
  // accelerometer.
  // The accelerometer's learned bias comes from the same record (the failing window may have
  // moved it).
  const Lookback vouched = vouchedVzCarriedForward();
  const bool from_lookback = !m.vertical_velocity_good && std::isfinite(vouched.vz_m_s);
  const double vz0 = m.vertical_velocity_good ? last_vz_m_s_
                     : from_lookback          ? vouched.vz_m_s
                                              : last_vz_cmd_m_s_;
  land_vz_est_m_s_ = vz0;
  land_vz_ref_m_s_ = vz0;
  land_still_s_ = 0.0;
  land_accel_source_ = m.accel_source;
  land_az_bias_m_s2_ =
      from_lookback ? vouched.az_bias_m_s2[m.accel_source] : accel_bias_[m.accel_source].bias_m_s2;
  land_up_dv_left_m_s_ = std::max(0.0, -params_.attitude_land.descent_speed_m_s - vz0) +
                         params_.attitude_land.max_up_dv_m_s;
  // Nor does the blend into a landing carry on a climb: it starts from the hover thrust at most.
  if (mode == ControlMode::AttitudeLand) {
    blend_from_thrust_n_ = std::min(blend_from_thrust_n_, hover_thrust_n_);
  }
}

ControlOutput FlightController::update(const estimation::HeroState& state,
                                       const ControlSetpoint& sp, TimeUs stamp_us,
                                       const ContactHint& contact,
                                       const AutopilotAttitude& autopilot) {
  double dt_s = params_.nominal_dt_s;
  if (has_last_update_) {
    if (stamp_us < last_update_us_) {
      dt_s = 0.0;  // time went backwards: integrate nothing, run on the last good stamp
    } else {
      dt_s = toSeconds(stamp_us - last_update_us_);
      if (dt_s > params_.max_dt_s) dt_s = params_.nominal_dt_s;
      last_update_us_ = stamp_us;
    }
  } else {
    has_last_update_ = true;
    last_update_us_ = stamp_us;
  }
  const TimeUs now_us = last_update_us_;

  // What the motors made over the last interval (the last command through their lag): what the
  // accelerometer's reading of that interval is compared with by the touchdown detector.
  const double alpha = 1.0 - std::exp(-dt_s / params_.vehicle.motor_time_constant_s);
  thrust_filtered_n_ += (last_thrust_n_ - thrust_filtered_n_) * alpha;

  Measured m(state);
  const bool own_attitude = autopilot.valid;
  own_velocity_valid_ = autopilot.valid && autopilot.velocity_valid && finite(autopilot.v_world);
  if (own_velocity_valid_) own_velocity_world_ = autopilot.v_world;
  const double hero_az = m.a_world.z();
  const bool hero_accel_ok = m.accel_ok;
  if (own_attitude) m.useAutopilot(state, autopilot, params_.vehicle.gravity_m_s2);
  // Both accelerometers learn their bias against the vouched vertical velocity, whichever the
  // modes fly on now: a landing may have to integrate either.
  learnAccelBias(accel_bias_[0], hero_accel_ok, hero_az, m, dt_s);
  if (own_attitude) {
    const bool ok = autopilot.specific_force_body.allFinite();
    const double az =
        ok ? accelerationWorld(m.R, autopilot.specific_force_body, params_.vehicle.gravity_m_s2).z()
           : 0.0;
    learnAccelBias(accel_bias_[1], ok, az, m, dt_s);
  }
  status_.mode = sp.mode;
  status_.saturation = Saturation{};
  status_.input_fault = InputFault::None;
  status_.position_error_m.setZero();
  status_.velocity_error_m_s.setZero();
  status_.attitude_error_rad = 0.0;

  if (sp.mode != commanded_) {
    commanded_ = sp.mode;
    status_.fallback_landing = false;
    enterMode(sp.mode, m, now_us);
  }
  // After a landing's entry, which carries the history forward to the last step; this step's
  // accelerometer change is the landing's own first integration.
  recordVz(m, now_us, dt_s);

  ControlOutput out;
  switch (active_) {
    case ControlMode::Idle:
      out = runIdle();
      break;
    case ControlMode::AttitudeLand: {
      // A fallback landing flies level: the setpoint is the failed mode's, not a landing's.
      ControlSetpoint land = status_.fallback_landing ? ControlSetpoint{} : sp;
      // Without a vouched horizontal velocity to damp the drift on, the autopilot's own
      // dead-reckoned one brakes what is left of the cruise (as in the own-attitude landing).
      if (!m.horizontal_velocity_good && own_velocity_valid_ && m.attitude_ok) {
        land.acceleration_m_s2.head<2>() = ownBrakeHeading(m.yaw_rad);
      }
      out = runAttitudeLand(m, land, dt_s, now_us, contact);
      break;
    }
    case ControlMode::OpenLoopLand:
      out = own_attitude ? runOwnAttitudeLand(m, dt_s, now_us, contact)
                         : runOpenLoopLand(now_us, contact);
      break;
    case ControlMode::Takeoff:
    case ControlMode::Position:
    case ControlMode::Velocity:
    case ControlMode::AltitudeHold: {
      const InputFault fault = checkInput(m, sp, active_);
      if (fault == InputFault::None) {
        bad_input_ = false;
        out = runCascade(m, sp, active_, dt_s, now_us, contact);
        break;
      }
      status_.input_fault = fault;
      if (!bad_input_) {
        bad_input_ = true;
        bad_since_us_ = now_us;
      }
      if (!status_.motors_armed || !status_.airborne) {
        out = runIdle();  // on the floor: never take off on input it cannot use
      } else if (toSeconds(now_us - bad_since_us_) >= params_.bad_input_timeout_s) {
        const ControlMode landing =
            (m.valid && m.attitude_ok) ? ControlMode::AttitudeLand : ControlMode::OpenLoopLand;
        enterMode(landing, m, now_us);
        status_.fallback_landing = true;
        out = landing == ControlMode::AttitudeLand
                  ? runAttitudeLand(m, ControlSetpoint{}, dt_s, now_us, contact)
              : own_attitude ? runOwnAttitudeLand(m, dt_s, now_us, contact)
                             : runOpenLoopLand(now_us, contact);
      } else {
        out = runHoldLevel(m, dt_s, now_us);
      }
      break;
    }
  }

  last_thrust_n_ = out.thrust_n;
  status_.active = active_;
  status_.motors_armed = out.motors_armed;
  status_.hover_thrust_n = hover_thrust_n_;
  return out;
}

InputFault FlightController::checkInput(const Measured& m, const ControlSetpoint& sp,
                                        ControlMode mode) const {
  if (!m.valid) return InputFault::StateInvalid;
  if (!m.attitude_ok) return InputFault::AttitudeNonFinite;
  switch (mode) {
    case ControlMode::Position:
      if (!m.position_ok) return InputFault::PositionNonFinite;
      if (!m.velocity_ok) return InputFault::VelocityNonFinite;
      if (!finite(sp.position_m) || !finite(sp.velocity_m_s) || !finite(sp.acceleration_m_s2) ||
          !std::isfinite(sp.yaw_rad) || !std::isfinite(sp.yaw_rate_rad_s)) {
        return InputFault::SetpointNonFinite;
      }
      return InputFault::None;
    case ControlMode::Velocity:
      if (!m.velocity_ok) return InputFault::VelocityNonFinite;
      if (!finite(sp.velocity_m_s) || !std::isfinite(sp.yaw_rate_rad_s)) {
        return InputFault::SetpointNonFinite;
      }
      return InputFault::None;
    case ControlMode::AltitudeHold:
      if (!m.height_ok) return InputFault::HeightNonFinite;
      if (!m.vertical_velocity_ok) return InputFault::VelocityNonFinite;
      if (!std::isfinite(sp.height_m) || !std::isfinite(sp.climb_rate_m_s) ||
          !std::isfinite(sp.acceleration_m_s2.x()) || !std::isfinite(sp.acceleration_m_s2.y()) ||
          !std::isfinite(sp.yaw_rate_rad_s)) {
        return InputFault::SetpointNonFinite;
      }
      return InputFault::None;
    case ControlMode::Takeoff:
      if (!m.height_ok) return InputFault::HeightNonFinite;
      if (!m.vertical_velocity_ok) return InputFault::VelocityNonFinite;
      if (sp.takeoff_lateral == TakeoffLateral::Position) {
        if (!m.position_ok) return InputFault::PositionNonFinite;
        if (!m.velocity_ok) return InputFault::VelocityNonFinite;
      }
      if (!std::isfinite(sp.height_m)) return InputFault::SetpointNonFinite;
      if (sp.takeoff_lateral == TakeoffLateral::Position
              ? !(std::isfinite(sp.position_m.x()) && std::isfinite(sp.position_m.y()) &&
                  std::isfinite(sp.yaw_rad))
              : !std::isfinite(sp.yaw_rate_rad_s)) {
        return InputFault::SetpointNonFinite;
      }
      return InputFault::None;
    case ControlMode::Idle:
    case ControlMode::AttitudeLand:
    case ControlMode::OpenLoopLand:
      return InputFault::None;
  }
  return InputFault::None;
}

ControlOutput FlightController::runIdle() {
  attitude_.reset();
  status_.airborne = false;
  blending_ = false;
  return ControlOutput{};
}

void FlightController::updateAirborne(const Measured& m, const ContactHint& contact) {
  if (status_.airborne) return;
  if (contact.valid && contact.on_ground) return;
  if (!height_known_ && m.height_ok) {
    height_known_ = true;
    armed_height_m_ = m.height_m;
  }
  if (height_known_ && m.height_ok &&
      m.height_m - armed_height_m_ >= params_.takeoff.airborne_height_m) {
    status_.airborne = true;
  }
}

void FlightController::integrateYawRef(double yaw_rate_rad_s, double yaw_now_rad, double dt_s) {
  followYaw(yaw_ref_rad_ + yaw_rate_rad_s * dt_s, yaw_now_rad);
}

void FlightController::followYaw(double yaw_target_rad, double yaw_now_rad) {
  // The reference leads the vehicle by at most what the yaw loop turns into its maximum yaw rate:
  // a large heading change is flown at that rate, and the attitude error never reaches 180 deg,
  // where the SO(3) error vanishes and would not turn the vehicle at all.
  const double max_lead = params_.limits.max_body_rate_rad_s.z() / params_.attitude.attitude.z();
  const double lead = std::clamp(wrapAngle(yaw_target_rad - yaw_now_rad), -max_lead, max_lead);
  yaw_ref_rad_ = wrapAngle(yaw_now_rad + lead);
}

double FlightController::blendThrust(double thrust_n, TimeUs now_us) {
  if (!blending_) return thrust_n;
  const double w = toSeconds(now_us - blend_start_us_) / params_.mode_blend_s;
  if (w >= 1.0) {
    blending_ = false;
    return thrust_n;
  }
  return blend_from_thrust_n_ + std::max(0.0, w) * (thrust_n - blend_from_thrust_n_);
}

ControlOutput FlightController::runCascade(const Measured& m, const ControlSetpoint& sp,
                                           ControlMode mode, double dt_s, TimeUs now_us,
                                           const ContactHint& contact) {
  const TranslationGains& k = params_.translation;
  const Limits& lim = params_.limits;
  if (!status_.motors_armed) {
    // Arming: from the floor, unless the integrator says it is already flying. The thrust spools
    // up from zero (TakeoffParams::spool_up_s).
    armed_since_us_ = now_us;
    height_known_ = m.height_ok;
    armed_height_m_ = m.height_m;
    status_.airborne = contact.valid && !contact.on_ground;
    velocity_integral_.setZero();
    attitude_.reset();
    blending_ = false;
    if (m.height_ok) height_ref_m_ = m.height_m;
  }
  updateAirborne(m, contact);
  const bool airborne = status_.airborne;

  // Velocity command (world), acceleration feed-forward, heading.
  Eigen::Vector3d v_cmd = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ff = Eigen::Vector3d::Zero();
  double yaw_sp = yaw_ref_rad_;
  double yaw_rate_ff = 0.0;
  bool lateral = false;  // a horizontal velocity loop runs (else: level or commanded tilt)
  Eigen::Vector2d a_tilt = Eigen::Vector2d::Zero();

  switch (mode) {
    case ControlMode::Position: {
      const Eigen::Vector3d e_p = sp.position_m - m.p_world;
      status_.position_error_m = e_p;
      v_cmd.head<2>() = sp.velocity_m_s.head<2>() + k.position_xy * e_p.head<2>();
      v_cmd.z() = sp.velocity_m_s.z() + k.position_z * e_p.z();
      a_ff = sp.acceleration_m_s2;
      followYaw(sp.yaw_rad, m.yaw_rad);
      yaw_sp = yaw_ref_rad_;
      yaw_rate_ff = sp.yaw_rate_rad_s;
      lateral = true;
      break;
    }
    case ControlMode::Velocity: {
      integrateYawRef(sp.yaw_rate_rad_s, m.yaw_rad, dt_s);
      v_cmd.head<2>() = headingToWorld(m.yaw_rad, sp.velocity_m_s.x(), sp.velocity_m_s.y());
      v_cmd.z() = sp.velocity_m_s.z();
      // The heading frame turns at the yaw rate, so does the commanded velocity: feed its rate of
      // change forward (the centripetal acceleration of a turn).
      a_ff.head<2>() = sp.yaw_rate_rad_s * Eigen::Vector2d(-v_cmd.y(), v_cmd.x());
      yaw_sp = yaw_ref_rad_;
      yaw_rate_ff = sp.yaw_rate_rad_s;
      lateral = true;
      break;
    }
    case ControlMode::AltitudeHold: {
      integrateYawRef(sp.yaw_rate_rad_s, m.yaw_rad, dt_s);
      const double e_h = sp.height_m - m.height_m;
      status_.position_error_m.z() = e_h;
      v_cmd.z() = sp.climb_rate_m_s + k.position_z * e_h;
      a_tilt = headingToWorld(m.yaw_rad, sp.acceleration_m_s2.x(), sp.acceleration_m_s2.y());
      yaw_sp = yaw_ref_rad_;
      yaw_rate_ff = sp.yaw_rate_rad_s;
      break;
    }
    case ControlMode::Takeoff: {
      const double climb =
          sp.climb_rate_m_s > 0.0 ? sp.climb_rate_m_s : params_.takeoff.climb_rate_m_s;
      const bool spooled = toSeconds(now_us - armed_since_us_) >= params_.takeoff.spool_up_s;
      double v_ff = 0.0;
      if (spooled) {
        // The reference climbs at the climb rate and slows down into the target at
        // approach_accel_m_s2, so the vehicle does not overshoot it.
        const double to_go = sp.height_m - height_ref_m_;
        const double speed =
            std::min({climb, lim.max_climb_m_s,
                      std::sqrt(2.0 * params_.takeoff.approach_accel_m_s2 * std::abs(to_go))});
        const double step = speed * dt_s;
        if (std::abs(to_go) > step) {
          v_ff = std::copysign(speed, to_go);
          height_ref_m_ += std::copysign(step, to_go);
        } else {
          height_ref_m_ = sp.height_m;
        }
      }
      const double e_h = height_ref_m_ - m.height_m;
      v_cmd.z() = v_ff + k.position_z * e_h;
      if (sp.takeoff_lateral == TakeoffLateral::Position) {
        const Eigen::Vector2d e_xy = sp.position_m.head<2>() - m.p_world.head<2>();
        status_.position_error_m << e_xy, e_h;
        v_cmd.head<2>() = k.position_xy * e_xy;
        followYaw(sp.yaw_rad, m.yaw_rad);
        yaw_sp = yaw_ref_rad_;
        lateral = true;
      } else {
        status_.position_error_m.z() = e_h;
        integrateYawRef(sp.yaw_rate_rad_s, m.yaw_rad, dt_s);
        yaw_sp = yaw_ref_rad_;
        yaw_rate_ff = sp.yaw_rate_rad_s;
      }
      if (airborne && std::abs(sp.height_m - m.height_m) < params_.takeoff.reached_tolerance_m) {
        status_.takeoff_complete = true;
      }
      break;
    }
    case ControlMode::Idle:
    case ControlMode::AttitudeLand:
    case ControlMode::OpenLoopLand:
      break;
  }
  // On the floor nothing horizontal is flown: a tilt there only scrapes the gear.
  if (!airborne) {
    lateral = false;
    a_tilt.setZero();
  }

  // Speed limits (direction kept horizontally).
  Saturation& sat = status_.saturation;
  if (v_cmd.z() > lim.max_climb_m_s || v_cmd.z() < -lim.max_descent_m_s) {
    sat.speed_z = true;
    v_cmd.z() = std::clamp(v_cmd.z(), -lim.max_descent_m_s, lim.max_climb_m_s);
  }
  if (lateral) {
    const double speed = v_cmd.head<2>().norm();
    if (speed > lim.max_speed_xy_m_s) {
      sat.speed_xy = true;
      v_cmd.head<2>() *= lim.max_speed_xy_m_s / speed;
    }
  }

  // Velocity PI (+ feed-forward) -> acceleration command.
  Eigen::Vector3d e_v = v_cmd - m.v_world;
  if (!lateral) e_v.head<2>().setZero();
  status_.velocity_error_m_s = e_v;
  Eigen::Vector3d a_cmd;
  a_cmd.head<2>() = lateral ? Eigen::Vector2d(a_ff.head<2>() + k.velocity_xy * e_v.head<2>() +
                                              velocity_integral_.head<2>())
                            : a_tilt;
  a_cmd.z() = a_ff.z() + k.velocity_z * e_v.z() + velocity_integral_.z();
  const double a_xy = a_cmd.head<2>().norm();
  if (a_xy > lim.max_accel_xy_m_s2) {
    sat.accel_xy = true;
    a_cmd.head<2>() *= lim.max_accel_xy_m_s2 / a_xy;
  }
  if (a_cmd.z() > lim.max_accel_up_m_s2 || a_cmd.z() < -lim.max_accel_down_m_s2) {
    sat.accel_z = true;
    a_cmd.z() = std::clamp(a_cmd.z(), -lim.max_accel_down_m_s2, lim.max_accel_up_m_s2);
  }

  // Drag feed-forward only where the horizontal velocity is trusted.
  const Eigen::Vector3d drag_world =
      lateral ? Eigen::Vector3d(m.R * params_.vehicle.drag_n_s_m.cwiseProduct(m.v_body))
              : Eigen::Vector3d::Zero();
  const ThrustVector tv = thrustVector(a_cmd, yaw_sp, drag_world, m.R, params_);
  sat.tilt = tv.tilt_saturated;
  sat.thrust = tv.thrust_saturated;

  // Conditional integration (anti-windup): an axis group learns only while its command is not
  // clamped and its error is within the band, and nothing is learned on the floor; but a step
  // that shrinks the integral is always taken, so one wound up in a transient (a tight corner)
  // unwinds instead of holding the vehicle off its setpoint with the error outside the band.
  if (airborne) {
    const Eigen::Vector2d step_xy = k.velocity_integral_xy * e_v.head<2>() * dt_s;
    const bool unwinding_xy = step_xy.dot(velocity_integral_.head<2>()) < 0.0;
    if (lateral && (unwinding_xy ||
                    (!sat.accel_xy && !sat.tilt && e_v.head<2>().norm() < k.integral_band_m_s))) {
      velocity_integral_.head<2>() += step_xy;
      const double n = velocity_integral_.head<2>().norm();
      if (n > k.integral_limit_xy_m_s2) {
        velocity_integral_.head<2>() *= k.integral_limit_xy_m_s2 / n;
      }
    }
    const bool unwinding_z = e_v.z() * velocity_integral_.z() < 0.0;
    if (unwinding_z || (!sat.accel_z && !sat.thrust && std::abs(e_v.z()) < k.integral_band_m_s)) {
      velocity_integral_.z() =
          std::clamp(velocity_integral_.z() + k.velocity_integral_z * e_v.z() * dt_s,
                     -k.integral_limit_z_m_s2, k.integral_limit_z_m_s2);
    }
    hover_thrust_n_ =
        params_.vehicle.mass_kg * (params_.vehicle.gravity_m_s2 + velocity_integral_.z());
  }
  last_vz_m_s_ = m.v_world.z();
  last_vz_cmd_m_s_ = airborne ? v_cmd.z() : 0.0;

  double thrust = blendThrust(tv.thrust_n, now_us);
  const double spool = toSeconds(now_us - armed_since_us_) / params_.takeoff.spool_up_s;
  if (spool < 1.0) {
    const double ceiling =
        std::max(0.0, spool) * lim.max_thrust_fraction * params_.vehicle.max_total_thrust_n;
    thrust = std::min(thrust, ceiling);
  }
  return attitudeOutput(m, tv.R_sp, yaw_rate_ff, thrust, dt_s, airborne);
}

ControlOutput FlightController::attitudeOutput(const Measured& m, const Eigen::Matrix3d& R_sp,
                                               double yaw_rate_ff_rad_s, double thrust_n,
                                               double dt_s, bool integrate) {
  const AttitudeResult att =
      attitude_.update(params_, m.R, m.omega_body, R_sp, yaw_rate_ff_rad_s, dt_s, integrate);
  status_.saturation.body_rate = att.rate_saturated;
  status_.saturation.torque = att.torque_saturated;
  status_.attitude_error_rad = att.error_angle_rad;
  ControlOutput out;
  out.motors_armed = true;
  out.thrust_n = thrust_n;
  out.torque_body_nm = att.torque_body_nm;
  out.q_world_body_sp = Eigen::Quaterniond(R_sp);
  out.body_rate_sp_rad_s = att.rate_sp_rad_s;
  return out;
}

ControlOutput FlightController::runHoldLevel(const Measured& m, double dt_s, TimeUs now_us) {
  const double thrust = blendThrust(hover_thrust_n_, now_us);
  if (!m.attitude_ok) {
    ControlOutput out;
    out.motors_armed = true;
    out.thrust_n = thrust;
    return out;
  }
  return attitudeOutput(m, attitudeFromThrustAxis(Eigen::Vector3d::UnitZ(), yaw_ref_rad_), 0.0,
                        thrust, dt_s, false);
}

ControlOutput FlightController::startSpinDown(TimeUs now_us, double spin_down_s) {
  spinning_down_ = true;
  spin_down_start_us_ = now_us;
  spin_down_from_n_ = last_thrust_n_;
  return spinDown(now_us, spin_down_s);
}

ControlOutput FlightController::spinDown(TimeUs now_us, double spin_down_s) {
  const double w = toSeconds(now_us - spin_down_start_us_) / spin_down_s;
  if (w >= 1.0) {
    status_.landed = true;
    status_.airborne = false;
    return runIdle();
  }
  ControlOutput out;
  out.motors_armed = true;
  out.thrust_n = spin_down_from_n_ * (1.0 - std::max(0.0, w));
  return out;
}

ControlOutput FlightController::runAttitudeLand(const Measured& m, const ControlSetpoint& sp,
                                                double dt_s, TimeUs now_us,
                                                const ContactHint& contact) {
  const AttitudeLandParams& p = params_.attitude_land;
  if (status_.landed) return runIdle();
  const bool attitude_ok = m.valid && m.attitude_ok;
  const bool accel_ok = attitude_ok && m.accel_ok;
  if (!attitude_ok)
    status_.input_fault = m.valid ? InputFault::AttitudeNonFinite : InputFault::StateInvalid;
  if (accel_ok && m.accel_source != land_accel_source_) {
    // The other accelerometer took over (HeRO's attitude went Bad): its own bias applies.
    land_accel_source_ = m.accel_source;
    land_az_bias_m_s2_ = accel_bias_[m.accel_source].bias_m_s2;
  }

  if (spinning_down_) {
    // On the floor the vertical velocity stays where the touchdown left it while the thrust goes;
    // where the floor falls away (a step the vehicle slid off, or a false touchdown in the air)
    // the vehicle falls with it: withdraw the touchdown and resume the descent.
    if (!accel_ok) return spinDown(now_us, p.spin_down_s);
    land_vz_est_m_s_ += (m.a_world.z() - land_az_bias_m_s2_) * dt_s;
    if (land_vz_est_m_s_ >= std::min(0.0, land_vz_touchdown_m_s_) - p.touchdown_abort_dv_m_s) {
      return spinDown(now_us, p.spin_down_s);
    }
    spinning_down_ = false;
    status_.touchdown_detected = false;
    ++status_.touchdown_aborts;
    touchdown_.reset();
    land_vz_ref_m_s_ = land_vz_est_m_s_;
    // Falling since the spin-down, as the accelerometer measured: braking that back to the
    // descent speed is allowed, with room for the lag of the spun-down thrust; no more (an
    // accelerometer bias would have it brake for ever, into a climb).
    land_up_dv_left_m_s_ =
        std::max(0.0, -p.descent_speed_m_s - land_vz_est_m_s_) + 3.0 * p.max_up_dv_m_s;
    // No blend from the spun-down thrust: every step of it the vehicle falls faster (off a 0.1 m
    // step a 0.2 s blend still hit the lower floor at 0.9 m/s).
    blending_ = false;
  }

  // Touchdown: the floor's reaction in the accelerometer, or the integrator's contact flag.
  const double g = params_.vehicle.gravity_m_s2;
  const double expected_az = thrust_filtered_n_ * m.R(2, 2) * g / hover_thrust_n_ - g;
  const bool signature = accel_ok && touchdown_.update(p, m.a_world.z(), expected_az, dt_s);
  // Or already resting: not descending although the descent is asked for on less than hover.
  const bool still = accel_ok && land_vz_ref_m_s_ <= -p.descent_speed_m_s &&
                     std::abs(land_vz_est_m_s_) < p.still_speed_m_s &&
                     thrust_filtered_n_ < (1.0 - p.still_deficit) * hover_thrust_n_;
  land_still_s_ = still ? land_still_s_ + dt_s : 0.0;
  if (signature || land_still_s_ >= p.still_s || (contact.valid && contact.on_ground)) {
    // The floor's reaction in this step belongs to the vertical velocity (at most the whole
    // descent: the floor stops it, never reverses it). Left out, the spin-down took a hop off a
    // rough floor for the fall the floor had stopped, withdrew the touchdown and braked that fall
    // into a climb. A bump in the air is then read as a floor's too: the landing, withdrawn,
    // descends that much faster than it believes (AFalseTouchdownInTheAir...).
    if (accel_ok) {
      land_vz_est_m_s_ += std::clamp((m.a_world.z() - land_az_bias_m_s2_) * dt_s, 0.0,
                                     std::max(0.0, -land_vz_est_m_s_));
    }
    land_vz_touchdown_m_s_ = land_vz_est_m_s_;
    status_.touchdown_detected = true;
    status_.touchdown_us = now_us;
    return startSpinDown(now_us, p.spin_down_s);
  }

  // Descent-speed reference ramping to -descent_speed; the vertical velocity integrated from the
  // accelerometer (feed-forward only when the accelerometer is unusable).
  double a_ref = 0.0;
  const double target = -p.descent_speed_m_s;
  const double step = p.descent_accel_m_s2 * dt_s;
  if (std::abs(target - land_vz_ref_m_s_) > step) {
    a_ref = std::copysign(p.descent_accel_m_s2, target - land_vz_ref_m_s_);
    land_vz_ref_m_s_ += std::copysign(step, target - land_vz_ref_m_s_);
  } else {
    land_vz_ref_m_s_ = target;
  }
  land_vz_est_m_s_ =
      accel_ok ? land_vz_est_m_s_ + (m.a_world.z() - land_az_bias_m_s2_) * dt_s : land_vz_ref_m_s_;
  if (m.vertical_velocity_good && p.measured_vz_blend_s > 0.0) {
    const double change =
        pullToVouched(m.v_world.z(), p.measured_vz_blend_s, dt_s, land_vz_est_m_s_);
    if (accel_ok) land_az_bias_m_s2_ += change;
  }
  status_.velocity_error_m_s.z() = land_vz_ref_m_s_ - land_vz_est_m_s_;

  const Limits& lim = params_.limits;
  // The learned hover thrust replaces m g: a = a_ref + K (v_ref - v) + (hover / m - g).
  Eigen::Vector3d a_cmd = Eigen::Vector3d::Zero();
  double a_up = std::clamp(a_ref + p.velocity_gain * (land_vz_ref_m_s_ - land_vz_est_m_s_),
                           -lim.max_accel_down_m_s2, lim.max_accel_up_m_s2);
  if (a_up > 0.0 && dt_s > 0.0) {
    // Never a climb: upward acceleration only within what is left of its velocity budget.
    a_up = std::min(a_up, land_up_dv_left_m_s_ / dt_s);
    land_up_dv_left_m_s_ -= a_up * dt_s;
  }
  a_cmd.z() = a_up + hover_thrust_n_ / params_.vehicle.mass_kg - g;
  if (std::isfinite(sp.acceleration_m_s2.x()) && std::isfinite(sp.acceleration_m_s2.y())) {
    a_cmd.head<2>() = headingToWorld(m.yaw_rad, sp.acceleration_m_s2.x(), sp.acceleration_m_s2.y());
  }
  if (attitude_ok && std::isfinite(sp.yaw_rate_rad_s)) {
    integrateYawRef(sp.yaw_rate_rad_s, m.yaw_rad, dt_s);
  }
  const ThrustVector tv = thrustVector(a_cmd, yaw_ref_rad_, Eigen::Vector3d::Zero(), m.R, params_);
  status_.saturation.tilt = tv.tilt_saturated;
  status_.saturation.thrust = tv.thrust_saturated;
  const double thrust = blendThrust(tv.thrust_n, now_us);
  if (!attitude_ok) {
    ControlOutput out;
    out.motors_armed = true;
    out.thrust_n = thrust;
    return out;
  }
  return attitudeOutput(m, tv.R_sp, std::isfinite(sp.yaw_rate_rad_s) ? sp.yaw_rate_rad_s : 0.0,
                        thrust, dt_s, false);
}

ControlOutput FlightController::runOwnAttitudeLand(const Measured& m, double dt_s, TimeUs now_us,
                                                   const ContactHint& contact) {
  // Nothing of HeRO's is trusted, but the autopilot's attitude and accelerometer are: level on
  // them and descend as the attitude landing does.
  Measured own = m;
  own.valid = true;
  ControlSetpoint sp;
  if (own_velocity_valid_) sp.acceleration_m_s2.head<2>() = ownBrakeHeading(own.yaw_rad);
  return runAttitudeLand(own, sp, dt_s, now_us, contact);
}

Eigen::Vector2d FlightController::ownBrakeHeading(double yaw_rad) const {
  // Brake what is left of the cruise, in the heading frame the landing's tilt is given in.
  const OpenLoopLandParams& p = params_.open_loop_land;
  Eigen::Vector2d a = -p.brake_gain_1_s * own_velocity_world_.head<2>();
  if (a.norm() > p.max_brake_accel_m_s2) a *= p.max_brake_accel_m_s2 / a.norm();
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  return {c * a.x() + s * a.y(), -s * a.x() + c * a.y()};
}

ControlOutput FlightController::runOpenLoopLand(TimeUs now_us, const ContactHint& contact) {
  const OpenLoopLandParams& p = params_.open_loop_land;
  if (status_.landed) return runIdle();
  if (spinning_down_) return spinDown(now_us, p.spin_down_s);
  if (contact.valid && contact.on_ground) {
    status_.touchdown_detected = true;
    status_.touchdown_us = now_us;
    return startSpinDown(now_us, p.spin_down_s);
  }
  const double t = toSeconds(now_us - mode_entry_us_);
  const double accel_s = p.descent_speed_m_s / p.descent_accel_m_s2;
  const double total_s = accel_s + p.max_height_m / p.descent_speed_m_s + p.settle_s;
  if (t >= total_s) {
    return startSpinDown(now_us, p.spin_down_s);
  }
  const double g = params_.vehicle.gravity_m_s2;
  const double profile = t < accel_s ? hover_thrust_n_ * (1.0 - p.descent_accel_m_s2 / g)
                                     : hover_thrust_n_ * (1.0 - p.coast_deficit);
  ControlOutput out;
  out.motors_armed = true;
  out.thrust_n = blendThrust(profile, now_us);
  return out;
}

}  // namespace hero::controllers
