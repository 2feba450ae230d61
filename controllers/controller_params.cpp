#include "controllers/controller_params.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hero::controllers {
namespace {

void requirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("ControllerParams.") + field +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

void requireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("ControllerParams.") + field +
                                " must be finite and >= 0, got " + std::to_string(value));
  }
}

void requirePositive(const Eigen::Vector3d& v, const char* field) {
  for (int i = 0; i < 3; ++i) requirePositive(v[i], field);
}

void requireNonNegative(const Eigen::Vector3d& v, const char* field) {
  for (int i = 0; i < 3; ++i) requireNonNegative(v[i], field);
}

}  // namespace

void validate(const ControllerParams& p) {
  const VehicleModel& v = p.vehicle;
  requirePositive(v.mass_kg, "vehicle.mass_kg");
  requirePositive(v.inertia_kg_m2, "vehicle.inertia_kg_m2");
  requirePositive(v.gravity_m_s2, "vehicle.gravity_m_s2");
  requirePositive(v.max_total_thrust_n, "vehicle.max_total_thrust_n");
  requirePositive(v.motor_time_constant_s, "vehicle.motor_time_constant_s");
  requirePositive(v.max_torque_nm, "vehicle.max_torque_nm");
  requireNonNegative(v.drag_n_s_m, "vehicle.drag_n_s_m");

  const TranslationGains& t = p.translation;
  requirePositive(t.position_xy, "translation.position_xy");
  requirePositive(t.position_z, "translation.position_z");
  requirePositive(t.velocity_xy, "translation.velocity_xy");
  requirePositive(t.velocity_z, "translation.velocity_z");
  requireNonNegative(t.velocity_integral_xy, "translation.velocity_integral_xy");
  requireNonNegative(t.velocity_integral_z, "translation.velocity_integral_z");
  requirePositive(t.integral_band_m_s, "translation.integral_band_m_s");
  requireNonNegative(t.integral_limit_xy_m_s2, "translation.integral_limit_xy_m_s2");
  requireNonNegative(t.integral_limit_z_m_s2, "translation.integral_limit_z_m_s2");

  const AttitudeGains& a = p.attitude;
  requirePositive(a.attitude, "attitude.attitude");
  requirePositive(a.rate, "attitude.rate");
  requireNonNegative(a.rate_integral, "attitude.rate_integral");
  requireNonNegative(a.rate_integral_limit_fraction, "attitude.rate_integral_limit_fraction");

  const Limits& l = p.limits;
  requirePositive(l.max_tilt_rad, "limits.max_tilt_rad");
  if (l.max_tilt_rad >= 80.0 * std::numbers::pi / 180.0) {
    throw std::invalid_argument("ControllerParams.limits.max_tilt_rad must be below 80 deg, got " +
                                std::to_string(l.max_tilt_rad));
  }
  requirePositive(l.max_speed_xy_m_s, "limits.max_speed_xy_m_s");
  requirePositive(l.max_climb_m_s, "limits.max_climb_m_s");
  requirePositive(l.max_descent_m_s, "limits.max_descent_m_s");
  requirePositive(l.max_accel_xy_m_s2, "limits.max_accel_xy_m_s2");
  requirePositive(l.max_accel_up_m_s2, "limits.max_accel_up_m_s2");
  requirePositive(l.max_accel_down_m_s2, "limits.max_accel_down_m_s2");
  if (l.max_accel_down_m_s2 >= v.gravity_m_s2) {
    throw std::invalid_argument(
        "ControllerParams.limits.max_accel_down_m_s2 must be below gravity (the thrust would have "
        "to be negative), got " +
        std::to_string(l.max_accel_down_m_s2));
  }
  requirePositive(l.max_thrust_fraction, "limits.max_thrust_fraction");
  requireNonNegative(l.min_thrust_fraction, "limits.min_thrust_fraction");
  const double hover = v.hoverThrustN();
  if (l.max_thrust_fraction > 1.0 || l.max_thrust_fraction * v.max_total_thrust_n <= hover ||
      l.min_thrust_fraction * v.max_total_thrust_n >= hover) {
    throw std::invalid_argument(
        "ControllerParams.limits: the thrust range [min_thrust_fraction, max_thrust_fraction] * "
        "vehicle.max_total_thrust_n must contain the hover thrust " +
        std::to_string(hover) + " N with max_thrust_fraction <= 1");
  }
  requirePositive(l.max_body_rate_rad_s, "limits.max_body_rate_rad_s");

  requirePositive(p.takeoff.climb_rate_m_s, "takeoff.climb_rate_m_s");
  requirePositive(p.takeoff.approach_accel_m_s2, "takeoff.approach_accel_m_s2");
  requirePositive(p.takeoff.spool_up_s, "takeoff.spool_up_s");
  requirePositive(p.takeoff.airborne_height_m, "takeoff.airborne_height_m");
  requirePositive(p.takeoff.reached_tolerance_m, "takeoff.reached_tolerance_m");

  const AttitudeLandParams& al = p.attitude_land;
  requirePositive(al.descent_speed_m_s, "attitude_land.descent_speed_m_s");
  requirePositive(al.descent_accel_m_s2, "attitude_land.descent_accel_m_s2");
  requireNonNegative(al.velocity_gain, "attitude_land.velocity_gain");
  requirePositive(al.touchdown_accel_m_s2, "attitude_land.touchdown_accel_m_s2");
  requirePositive(al.touchdown_dv_m_s, "attitude_land.touchdown_dv_m_s");
  requirePositive(al.touchdown_window_s, "attitude_land.touchdown_window_s");
  requirePositive(al.spin_down_s, "attitude_land.spin_down_s");
  requirePositive(al.touchdown_abort_dv_m_s, "attitude_land.touchdown_abort_dv_m_s");
  requirePositive(al.max_up_dv_m_s, "attitude_land.max_up_dv_m_s");
  requirePositive(al.still_speed_m_s, "attitude_land.still_speed_m_s");
  requirePositive(al.still_deficit, "attitude_land.still_deficit");
  requirePositive(al.still_s, "attitude_land.still_s");
  requireNonNegative(al.measured_vz_blend_s, "attitude_land.measured_vz_blend_s");
  requireNonNegative(al.vz_lookback_s, "attitude_land.vz_lookback_s");
  requireNonNegative(al.flight_bias_tau_s, "attitude_land.flight_bias_tau_s");
  requireNonNegative(al.max_learned_bias_m_s2, "attitude_land.max_learned_bias_m_s2");
  if (al.vz_lookback_s > 1.0) {
    throw std::invalid_argument(
        "ControllerParams.attitude_land.vz_lookback_s must be <= 1 s, got " +
        std::to_string(al.vz_lookback_s));
  }

  const OpenLoopLandParams& ol = p.open_loop_land;
  requirePositive(ol.descent_speed_m_s, "open_loop_land.descent_speed_m_s");
  requirePositive(ol.descent_accel_m_s2, "open_loop_land.descent_accel_m_s2");
  if (ol.descent_accel_m_s2 >= v.gravity_m_s2) {
    throw std::invalid_argument(
        "ControllerParams.open_loop_land.descent_accel_m_s2 must be below gravity, got " +
        std::to_string(ol.descent_accel_m_s2));
  }
  requireNonNegative(ol.coast_deficit, "open_loop_land.coast_deficit");
  if (ol.coast_deficit >= 0.5) {
    throw std::invalid_argument(
        "ControllerParams.open_loop_land.coast_deficit must be below 0.5, got " +
        std::to_string(ol.coast_deficit));
  }
  requirePositive(ol.max_height_m, "open_loop_land.max_height_m");
  requireNonNegative(ol.settle_s, "open_loop_land.settle_s");
  requirePositive(ol.spin_down_s, "open_loop_land.spin_down_s");

  requirePositive(p.nominal_dt_s, "nominal_dt_s");
  requirePositive(p.max_dt_s, "max_dt_s");
  requirePositive(p.bad_input_timeout_s, "bad_input_timeout_s");
  requirePositive(p.mode_blend_s, "mode_blend_s");
}

}  // namespace hero::controllers
