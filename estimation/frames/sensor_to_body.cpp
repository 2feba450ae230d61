#include "estimation/frames/sensor_to_body.hpp"

#include "estimation/imu/so3.hpp"

namespace hero::estimation {

void expressInBody(const SensorToBody& e, OdometrySample& s) {
  const Eigen::Quaterniond& q_bs = e.q_body_sensor;
  const Eigen::Vector3d& p_bs = e.p_body_sensor;
  const Eigen::Matrix3d r_bs = q_bs.toRotationMatrix();
  const Eigen::Quaterniond q_ws = s.q_world_body;  // the sample still describes the sensor
  const Eigen::Quaterniond q_wb = (q_ws * q_bs.conjugate()).normalized();
  const bool has_rate = s.has(kAngularRate);
  const Eigen::Vector3d omega_b = r_bs * s.omega_body;

  if (s.has(kAttitude)) s.q_world_body = q_wb;
  if (s.has(kPosition)) s.p_world = s.p_world - q_wb * p_bs;
  if (has_rate) s.omega_body = omega_b;
  if (s.has(kBodyVelocity)) {
    s.v_body = r_bs * s.v_body;
    if (has_rate) s.v_body -= omega_b.cross(p_bs);
    if (s.has_v_cov) s.v_cov = r_bs * s.v_cov * r_bs.transpose();
  }
  // The lever arm along the world vertical: where the sensor is above or below the body origin.
  const Eigen::Vector3d lever_world = s.has(kAttitude) ? Eigen::Vector3d(q_wb * p_bs) : p_bs;
  if (s.has(kHeight)) s.height_m -= lever_world.z();
  if (s.has(kVerticalVelocity) && has_rate && s.has(kAttitude))
    s.vz_m_s -= (q_wb * omega_b.cross(p_bs)).z();

  if (s.has_pose_cov) {
    // p_WB = p_WS + R_WS p_SB; a small sensor-frame rotation error dtheta_S moves it by
    // -R_WS [p_SB]x dtheta_S and is the body-frame error R_BS dtheta_S.
    // With J = [I A; 0 R_BS], A = -R_WS [p_SB]x, the blocks of J P J^T:
    const Eigen::Vector3d p_sb = -(q_bs.conjugate() * p_bs);
    const Eigen::Matrix3d a = -q_ws.toRotationMatrix() * so3::skew(p_sb);
    const Eigen::Matrix3d ppp = s.pose_cov.topLeftCorner<3, 3>();
    const Eigen::Matrix3d ppr = s.pose_cov.topRightCorner<3, 3>();
    const Eigen::Matrix3d prr = s.pose_cov.bottomRightCorner<3, 3>();
    const Eigen::Matrix3d ar = a * ppr.transpose();
    const Eigen::Matrix3d pos = ppp + ar + ar.transpose() + a * prr * a.transpose();
    const Eigen::Matrix3d cross = (ppr + a * prr) * r_bs.transpose();
    s.pose_cov.topLeftCorner<3, 3>() = 0.5 * (pos + pos.transpose());
    s.pose_cov.topRightCorner<3, 3>() = cross;
    s.pose_cov.bottomLeftCorner<3, 3>() = cross.transpose();
    const Eigen::Matrix3d rot = r_bs * prr * r_bs.transpose();
    s.pose_cov.bottomRightCorner<3, 3>() = 0.5 * (rot + rot.transpose());
  }
}

}  // namespace hero::estimation
