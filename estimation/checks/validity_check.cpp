#include "estimation/checks/validity_check.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

namespace hero::estimation {

template <int N>
bool isSymmetricPsd(const Eigen::Matrix<double, N, N>& m, double relative_tolerance) {
  if (!m.allFinite()) return false;
  const double scale = std::max(m.cwiseAbs().maxCoeff(), 1e-300);
  if ((m - m.transpose()).cwiseAbs().maxCoeff() > relative_tolerance * scale) return false;
  // A Cholesky factorisation that succeeds proves the matrix positive definite, at a fraction of
  // an eigen-decomposition's cost; only the others (semi-definite or not PSD) need the eigenvalues.
  if (Eigen::LLT<Eigen::Matrix<double, N, N>>(m).info() == Eigen::Success) return true;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(m, Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() >= -1e-9 * scale;
}

template bool isSymmetricPsd<3>(const Eigen::Matrix<double, 3, 3>&, double);
template bool isSymmetricPsd<6>(const Eigen::Matrix<double, 6, 6>&, double);

CheckResult checkValidity(const OdometrySample& s, std::optional<TimeUs> previous_stamp_us,
                          FieldMask declared, const ValidityThresholds& t) {
  constexpr const char* kName = "validity";
  if (previous_stamp_us && s.stamp_us <= *previous_stamp_us) {
    return CheckResult::fail(kName, toSeconds(s.stamp_us - *previous_stamp_us), 0.0,
                             "timestamp not strictly increasing (value: step in s)");
  }
  if (s.fields == 0) return CheckResult::fail(kName, 0, 0, "sample provides no field");
  if ((s.fields & declared) != declared) {
    return CheckResult::fail(
        kName, s.fields, declared,
        "sample lacks a field the stream declares (value: fields, threshold: provides)");
  }
  if (s.has(kPosition)) {
    if (!s.p_world.allFinite()) return CheckResult::fail(kName, NAN, 0, "non-finite position");
    const double m = s.p_world.cwiseAbs().maxCoeff();
    if (m > t.max_abs_position_m) {
      return CheckResult::fail(kName, m, t.max_abs_position_m, "implausible position magnitude");
    }
  }
  if (s.has(kAttitude)) {
    if (!s.q_world_body.coeffs().allFinite()) {
      return CheckResult::fail(kName, NAN, 0, "non-finite quaternion");
    }
    const double err = std::abs(s.q_world_body.norm() - 1.0);
    if (err > t.quaternion_norm_tolerance) {
      return CheckResult::fail(kName, err, t.quaternion_norm_tolerance, "quaternion is not unit");
    }
  }
  if (s.has(kBodyVelocity)) {
    if (!s.v_body.allFinite()) return CheckResult::fail(kName, NAN, 0, "non-finite velocity");
    if (s.v_body.norm() > t.max_speed_m_s) {
      return CheckResult::fail(kName, s.v_body.norm(), t.max_speed_m_s, "implausible speed");
    }
  }
  if (s.has(kVerticalVelocity)) {
    if (!std::isfinite(s.vz_m_s))
      return CheckResult::fail(kName, NAN, 0, "non-finite vertical velocity");
    if (std::abs(s.vz_m_s) > t.max_speed_m_s) {
      return CheckResult::fail(kName, std::abs(s.vz_m_s), t.max_speed_m_s,
                               "implausible vertical speed");
    }
  }
  if (s.has(kAngularRate)) {
    if (!s.omega_body.allFinite())
      return CheckResult::fail(kName, NAN, 0, "non-finite angular rate");
    if (s.omega_body.norm() > t.max_angular_rate_rad_s) {
      return CheckResult::fail(kName, s.omega_body.norm(), t.max_angular_rate_rad_s,
                               "implausible angular rate");
    }
  }
  if (s.has(kHeight)) {
    if (!std::isfinite(s.height_m)) return CheckResult::fail(kName, NAN, 0, "non-finite height");
    if (std::abs(s.height_m) > t.max_abs_position_m) {
      return CheckResult::fail(kName, s.height_m, t.max_abs_position_m, "implausible height");
    }
  }
  if (s.has_pose_cov && !isSymmetricPsd<6>(s.pose_cov, t.covariance_symmetry_tolerance)) {
    return CheckResult::fail(kName, 0, 0, "pose covariance not symmetric positive semi-definite");
  }
  if (s.has_v_cov && !isSymmetricPsd<3>(s.v_cov, t.covariance_symmetry_tolerance)) {
    return CheckResult::fail(kName, 0, 0,
                             "velocity covariance not symmetric positive semi-definite");
  }
  return CheckResult::ok(kName);
}

}  // namespace hero::estimation
