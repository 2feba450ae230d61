#include "estimation/frames/rotation_alignment.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>

namespace hero::estimation {

bool RotationAlignment::add(const Eigen::Vector3d& omega_a, const Eigen::Vector3d& omega_b,
                            double max_rate_difference_rad_s) {
  if (std::abs(omega_a.norm() - omega_b.norm()) > max_rate_difference_rad_s) return false;
  ++pairs_;
  sum_a_ += omega_a;
  sum_b_ += omega_b;
  sum_b_a_.noalias() += omega_b * omega_a.transpose();
  sum_b_b_.noalias() += omega_b * omega_b.transpose();
  sum_aa_ += omega_a.squaredNorm();
  return true;
}

RotationAlignmentResult RotationAlignment::solve(int min_pairs, double min_spread_rad_s,
                                                 double max_residual_share) const {
  RotationAlignmentResult r;
  if (pairs_ < 2) return r;
  const double n = pairs_;
  const Eigen::Vector3d mean_a = sum_a_ / n;
  const Eigen::Vector3d mean_b = sum_b_ / n;
  const Eigen::Matrix3d cov_b = sum_b_b_ / n - mean_b * mean_b.transpose();
  // The spread first (closed form, cheap): without it there is nothing to solve.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov_b, Eigen::EigenvaluesOnly);
  r.spread_rad_s = std::sqrt(std::max(0.0, eig.eigenvalues()[1]));  // ascending: the middle one
  if (pairs_ < min_pairs || r.spread_rad_s < min_spread_rad_s) return r;
  const Eigen::Matrix3d h = sum_b_a_ / n - mean_b * mean_a.transpose();  // cov(b, a)
  const double var_a = sum_aa_ / n - mean_a.squaredNorm();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rot = v * d * u.transpose();  // a ~ rot b
  r.q_a_b = Eigen::Quaterniond(rot).normalized();
  r.angle_rad = Eigen::AngleAxisd(r.q_a_b).angle();
  // Residual variance: E|a~ - R b~|^2 = var_a + tr(cov_b) - 2 tr(R cov(b, a)).
  const double res2 = var_a + cov_b.trace() - 2.0 * (rot * h).trace();
  r.residual_rad_s = std::sqrt(std::max(0.0, res2));
  r.observable = res2 <= max_residual_share * max_residual_share * std::max(var_a, 1e-12);
  return r;
}

std::string describeRotationAxis(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.normalized());
  const Eigen::Vector3d axis = aa.axis();
  static const char* kNames[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(axis[i]) >= std::cos(15.0 * M_PI / 180.0)) {
      return std::string(axis[i] < 0.0 ? "-" : "") + kNames[i];
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", axis.x(), axis.y(), axis.z());
  return buf;
}

}  // namespace hero::estimation
