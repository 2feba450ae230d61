#pragma once
// Where a stream's sensor sits on the vehicle, and the conversion of its samples into the body
// frame (= the IMU frame) that the rest of the resiliency logic uses. Most visual systems publish
// the pose of their camera, not of the body; a stream declares `sensor_to_body` (T_BS: the sensor
// frame expressed in the body frame, as EuRoC's sensor.yaml) and every sample is converted once,
// at the boundary.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/odometry_sample.hpp"

namespace hero::estimation {

struct SensorToBody {
  Eigen::Quaterniond q_body_sensor = Eigen::Quaterniond::Identity();  // R_BS
  Eigen::Vector3d p_body_sensor = Eigen::Vector3d::Zero();  // sensor origin in the body frame, m

  bool isIdentity() const { return p_body_sensor.isZero(0.0) && q_body_sensor.vec().isZero(0.0); }
};

// Converts a sample that describes the sensor (pose T_WS, velocity of the sensor origin in the
// sensor frame, angular rate in the sensor frame, covariances) into one that describes the body:
//   T_WB = T_WS * T_BS^-1,  omega_B = R_BS omega_S,  v_B = R_BS v_S - omega_B x p_BS,
// the pose covariance through the Jacobian of that map (position block in the world frame,
// rotation block as a small angle in the body frame), the velocity covariance rotated. Without an
// angular rate in the sample the lever-arm term of the velocity is left out. Height above ground
// and vertical velocity are corrected for the lever arm along the vertical (with the sample's
// attitude when it has one, else as if level).
void expressInBody(const SensorToBody& extrinsic, OdometrySample& sample);

}  // namespace hero::estimation
