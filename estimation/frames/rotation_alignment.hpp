#pragma once
// The constant rotation between two frames that turn together, from their angular rates: two
// streams (or a stream and the gyro) that measure the same rigid motion in frames A and B, with B
// rotated from A by a fixed R (a camera on the body), see omega_A = R omega_B + c, where c is a
// constant offset (the gyro's bias). Centring both rate series removes c, and R is the rotation
// that best maps the centred B rates onto the centred A rates (Kabsch / Wahba, through the SVD of
// their 3x3 cross-covariance). Turning about a single axis leaves R unobservable: the solve says
// so. Running sums only: fixed size, no allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace hero::estimation {

struct RotationAlignmentResult {
  bool observable = false;  // enough turning about two axes, and R explains the rates
  Eigen::Quaterniond q_a_b = Eigen::Quaterniond::Identity();  // R: maps B vectors into A
  double angle_rad = 0.0;                                     // of R
  // Standard deviation of the centred rates about their second-best-excited axis, rad/s: how well
  // R is pinned down.
  double spread_rad_s = 0.0;
  double residual_rad_s = 0.0;  // RMS of omega_A - R omega_B - c
};

class RotationAlignment {
 public:
  // One pair of simultaneous angular rates (rad/s), each in its own frame. Pairs whose magnitudes
  // differ by more than `max_rate_difference_rad_s` are skipped (no rotation explains that: one of
  // the two is wrong, or the offset is large) and false is returned.
  bool add(const Eigen::Vector3d& omega_a, const Eigen::Vector3d& omega_b,
           double max_rate_difference_rad_s);
  // R from the pairs so far; observable with at least `min_pairs` pairs, a spread of at least
  // `min_spread_rad_s` and a residual below `max_residual_share` of the A rates' spread.
  RotationAlignmentResult solve(int min_pairs, double min_spread_rad_s,
                                double max_residual_share) const;
  void reset() { *this = RotationAlignment(); }
  int pairs() const { return pairs_; }

 private:
  int pairs_ = 0;
  Eigen::Vector3d sum_a_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_b_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_b_a_ = Eigen::Matrix3d::Zero();  // sum of omega_b omega_a^T
  Eigen::Matrix3d sum_b_b_ = Eigen::Matrix3d::Zero();
  double sum_aa_ = 0.0;
};

// The axis of a rotation named the way a user reads it: "x", "-y", ... when within 15 deg of a
// frame axis, else "(0.12, -0.70, 0.70)".
std::string describeRotationAxis(const Eigen::Quaterniond& q);

}  // namespace hero::estimation
