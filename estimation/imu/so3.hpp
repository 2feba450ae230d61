#pragma once
// The rotation algebra the IMU filter needs, in one place: the exponential and logarithm maps
// between rotation vectors (rad) and unit quaternions, the skew matrix, and the yaw that best
// explains a rotation (for gravity-aligned frames that only differ in heading).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace hero::estimation::so3 {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Unit quaternion of the rotation vector theta (angle |theta| rad about theta/|theta|).
inline Eigen::Quaterniond exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  // Below this the series cos ~ 1, sin(x/2)/x ~ 1/2 is exact to double precision.
  if (angle < 1e-8) {
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  }
  const Eigen::Vector3d xyz = std::sin(0.5 * angle) / angle * theta;
  return Eigen::Quaterniond(std::cos(0.5 * angle), xyz.x(), xyz.y(), xyz.z());
}

// Rotation vector of a unit quaternion, angle in [0, pi] (the shorter of q and -q).
inline Eigen::Vector3d log(const Eigen::Quaterniond& q) {
  const double w = q.w() < 0.0 ? -q.w() : q.w();
  const Eigen::Vector3d xyz = q.w() < 0.0 ? Eigen::Vector3d(-q.vec()) : Eigen::Vector3d(q.vec());
  const double s = xyz.norm();
  if (s < 1e-8) return 2.0 * xyz / w;
  return 2.0 * std::atan2(s, w) / s * xyz;
}

// The angle psi for which R_z(psi) is closest to `m` (maximises trace(R_z(psi)^T m)). Unlike an
// Euler-angle yaw it stays well defined whatever the body axes do, e.g. EuRoC's IMU x axis that
// points almost straight up.
inline double closestYaw(const Eigen::Matrix3d& m) {
  return std::atan2(m(1, 0) - m(0, 1), m(0, 0) + m(1, 1));
}

// The heading (rad, about world z) of the body x axis: where the vehicle points, as controllers
// and planners mean yaw. Not closestYaw's angle (they differ once the body is tilted).
inline double headingOf(const Eigen::Quaterniond& q_world_body) {
  const Eigen::Vector3d x = q_world_body.normalized() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// The angle of a rotation, rad in [0, pi] (of q or -q, whichever is shorter).
inline double angleOf(const Eigen::Quaterniond& q) {
  return 2.0 * std::acos(std::min(1.0, std::abs(q.normalized().w())));
}

inline Eigen::Quaterniond yawRotation(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

}  // namespace hero::estimation::so3
