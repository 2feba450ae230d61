#include "runtime/bus_messages.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hero::runtime {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& why) {
  throw std::invalid_argument(field + ": " + why);
}

void checkFinite(const double* v, int n, const std::string& field) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) refuse(field, "not finite");
  }
}

Eigen::Quaterniond checkedQuaternion(const double q[4], const std::string& field) {
  checkFinite(q, 4, field);
  const Eigen::Quaterniond out(q[0], q[1], q[2], q[3]);
  if (std::abs(out.norm() - 1.0) > 1e-3) refuse(field, "not a unit quaternion");
  return out.normalized();
}

Eigen::Vector3d checkedVector(const double v[3], const std::string& field) {
  checkFinite(v, 3, field);
  return {v[0], v[1], v[2]};
}

void put(const Eigen::Quaterniond& q, double out[4]) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

void put(const Eigen::Vector3d& v, double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

hero_lcm::vehicle_command_t toMessage(const VehicleCommand& command) {
  hero_lcm::vehicle_command_t m{};
  m.utime = command.stamp_us;
  m.armed = command.output.motors_armed;
  m.mode = static_cast<std::int8_t>(command.mode);
  m.thrust_n = command.output.thrust_n;
  put(command.output.torque_body_nm, m.torque_body_nm);
  put(command.output.q_world_body_sp, m.q_world_body_sp);
  put(command.output.body_rate_sp_rad_s, m.body_rate_sp_rad_s);
  return m;
}

VehicleCommand fromMessage(const hero_lcm::vehicle_command_t& m) {
  VehicleCommand c;
  c.stamp_us = m.utime;
  if (m.mode < 0 || m.mode > static_cast<std::int8_t>(controllers::ControlMode::OpenLoopLand)) {
    refuse("vehicle_command_t.mode", "unknown mode " + std::to_string(m.mode));
  }
  c.mode = static_cast<controllers::ControlMode>(m.mode);
  c.output.motors_armed = m.armed != 0;
  if (!std::isfinite(m.thrust_n) || m.thrust_n < 0.0) {
    refuse("vehicle_command_t.thrust_n", "must be finite and >= 0");
  }
  c.output.thrust_n = m.thrust_n;
  c.output.torque_body_nm = checkedVector(m.torque_body_nm, "vehicle_command_t.torque_body_nm");
  c.output.q_world_body_sp =
      checkedQuaternion(m.q_world_body_sp, "vehicle_command_t.q_world_body_sp");
  c.output.body_rate_sp_rad_s =
      checkedVector(m.body_rate_sp_rad_s, "vehicle_command_t.body_rate_sp_rad_s");
  return c;
}

hero_lcm::vehicle_status_t toMessage(const VehicleStatus& s) {
  hero_lcm::vehicle_status_t m{};
  m.utime = s.stamp_us;
  m.armed = s.armed;
  m.contact_valid = s.contact.valid;
  m.on_ground = s.contact.on_ground;
  m.battery_fraction = s.battery_fraction;
  m.autopilot_valid = s.autopilot.valid;
  put(s.autopilot.q_world_body, m.autopilot_orientation);
  put(s.autopilot.omega_body, m.autopilot_angular_velocity_body);
  put(s.autopilot.specific_force_body, m.autopilot_specific_force_body);
  m.autopilot_has_velocity = s.autopilot.velocity_valid;
  put(s.autopilot.v_world, m.autopilot_velocity_world);
  return m;
}

VehicleStatus fromMessage(const hero_lcm::vehicle_status_t& m) {
  VehicleStatus s;
  s.stamp_us = m.utime;
  s.armed = m.armed != 0;
  s.contact = {m.contact_valid != 0, m.on_ground != 0};
  // NaN is "unknown"; anything else must be a fraction.
  if (!std::isnan(m.battery_fraction) &&
      !(m.battery_fraction >= 0.0 && m.battery_fraction <= 1.0)) {
    refuse("vehicle_status_t.battery_fraction", "must be in [0, 1] or NaN");
  }
  s.battery_fraction = m.battery_fraction;
  s.autopilot.valid = m.autopilot_valid != 0;
  if (m.autopilot_valid) {
    s.autopilot.q_world_body =
        checkedQuaternion(m.autopilot_orientation, "vehicle_status_t.autopilot_orientation");
    s.autopilot.omega_body = checkedVector(m.autopilot_angular_velocity_body,
                                           "vehicle_status_t.autopilot_angular_velocity_body");
    s.autopilot.specific_force_body = checkedVector(
        m.autopilot_specific_force_body, "vehicle_status_t.autopilot_specific_force_body");
    s.autopilot.velocity_valid = m.autopilot_has_velocity != 0;
    if (m.autopilot_has_velocity) {
      s.autopilot.v_world =
          checkedVector(m.autopilot_velocity_world, "vehicle_status_t.autopilot_velocity_world");
    }
  }
  return s;
}

hero_lcm::attitude_aid_t toMessage(const controllers::AttitudeAid& aid, TimeUs stamp_us) {
  hero_lcm::attitude_aid_t m{};
  m.utime = stamp_us;
  put(aid.q_world_body, m.orientation);
  m.has_velocity = aid.has_velocity;
  put(aid.v_world, m.velocity_world);
  m.has_specific_force = aid.has_specific_force;
  put(aid.specific_force_body, m.specific_force_body);
  return m;
}

controllers::AttitudeAid fromMessage(const hero_lcm::attitude_aid_t& m) {
  controllers::AttitudeAid aid;
  aid.q_world_body = checkedQuaternion(m.orientation, "attitude_aid_t.orientation");
  aid.has_velocity = m.has_velocity != 0;
  if (m.has_velocity)
    aid.v_world = checkedVector(m.velocity_world, "attitude_aid_t.velocity_world");
  aid.has_specific_force = m.has_specific_force != 0;
  if (m.has_specific_force) {
    aid.specific_force_body =
        checkedVector(m.specific_force_body, "attitude_aid_t.specific_force_body");
  }
  return aid;
}

hero_lcm::tree_reinit_t toMessage(const mobility::ReinitSelection& selection, TimeUs stamp_us) {
  hero_lcm::tree_reinit_t m{};
  m.utime = stamp_us;
  m.failed = selection.failed;
  m.num_names = static_cast<std::int32_t>(selection.names.size());
  m.names = selection.names;
  return m;
}

mobility::ReinitSelection fromMessage(const hero_lcm::tree_reinit_t& m) {
  if (m.num_names < 0 || static_cast<std::size_t>(m.num_names) != m.names.size()) {
    refuse("tree_reinit_t.num_names", "does not match the names sent");
  }
  mobility::ReinitSelection selection;
  selection.failed = m.failed != 0;
  selection.names = m.names;
  return selection;
}

Eigen::Isometry3d checkedBodyToSensor(const hero_lcm::lidar_scan_t& scan) {
  if (scan.rings < 1 || scan.rings > 256) refuse("lidar_scan_t.rings", "must be 1 to 256");
  if (scan.columns < 1) refuse("lidar_scan_t.columns", "must be at least 1");
  if (static_cast<std::size_t>(scan.rings) != scan.elevation_rad.size()) {
    refuse("lidar_scan_t.elevation_rad", "one per ring expected");
  }
  const std::size_t beams = static_cast<std::size_t>(scan.rings) * scan.columns;
  if (scan.num_ranges < 0 || static_cast<std::size_t>(scan.num_ranges) != beams ||
      scan.range_m.size() != beams) {
    refuse("lidar_scan_t.num_ranges", "rings x columns ranges expected");
  }
  for (float e : scan.elevation_rad) {
    if (!std::isfinite(e) || std::abs(e) > 1.58F)
      refuse("lidar_scan_t.elevation_rad", "out of range");
  }
  if (!std::isfinite(scan.azimuth_start_rad) || !std::isfinite(scan.azimuth_step_rad)) {
    refuse("lidar_scan_t.azimuth", "not finite");
  }
  checkFinite(scan.body_to_sensor, 16, "lidar_scan_t.body_to_sensor");
  Eigen::Matrix4d T;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) T(r, c) = scan.body_to_sensor[4 * r + c];
  }
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if ((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      R.determinant() < 0.0 || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    refuse("lidar_scan_t.body_to_sensor", "not a rigid transform");
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = R;
  out.translation() = T.topRightCorner<3, 1>();
  return out;
}

}  // namespace hero::runtime
