#include "estimation/imu/pose_imu_filter.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "estimation/imu/so3.hpp"

namespace hero::estimation {

namespace {

using Vector15d = Eigen::Matrix<double, 15, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix15x6d = Eigen::Matrix<double, 15, 6>;
using Matrix15x3d = Eigen::Matrix<double, 15, 3>;

// Quaternions off unit by more than this are not a rounding artefact but bad data.
constexpr double kUnitNormTolerance = 1e-2;

void requirePositive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("PoseImuFilterConfig.") + name + " is " +
                                std::to_string(value) + ", expected a positive finite number");
  }
}

// The pose measurement seen from the filter: residual [dp (filter frame), dtheta (body)], its
// covariance, and the innovation covariance factorised.
struct PoseInnovation {
  Vector6d r = Vector6d::Zero();
  Eigen::Matrix<double, 6, 6> R = Eigen::Matrix<double, 6, 6>::Zero();
  Matrix15x6d PHt = Matrix15x6d::Zero();
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> S_llt;
  double chi2 = 0.0;
};

}  // namespace

namespace {
// Room for every IMU sample of max_pose_delay_s (at up to twice the nominal rate) and the poses
// among them.
std::size_t historyCapacity(const PoseImuFilterConfig& c) {
  const double delay_s =
      std::isfinite(c.max_pose_delay_s) ? std::max(0.0, c.max_pose_delay_s) : 0.0;
  const double rate_hz = std::isfinite(c.noise.rate_hz) ? std::max(1.0, c.noise.rate_hz) : 200.0;
  return static_cast<std::size_t>(std::ceil(delay_s * rate_hz * 2.5)) + 8;
}
}  // namespace

PoseImuFilter::PoseImuFilter(const PoseImuFilterConfig& config)
    : config_(config), history_(historyCapacity(config)) {
  replay_.reserve(history_.capacity());
  requirePositive(config.max_imu_gap_s, "max_imu_gap_s");
  requirePositive(config.zero_velocity_sigma_m_s, "zero_velocity_sigma_m_s");
  if (!std::isfinite(config.max_pose_delay_s) || config.max_pose_delay_s < 0.0) {
    throw std::invalid_argument("PoseImuFilterConfig.max_pose_delay_s must be >= 0 and finite");
  }
  requirePositive(config.noise.gyro_noise_density, "noise.gyro_noise_density");
  requirePositive(config.noise.gyro_random_walk, "noise.gyro_random_walk");
  requirePositive(config.noise.accel_noise_density, "noise.accel_noise_density");
  requirePositive(config.noise.accel_random_walk, "noise.accel_random_walk");
  requirePositive(config.noise.rate_hz, "noise.rate_hz");
  requirePositive(config.accel_noise_inflation, "accel_noise_inflation");
  requirePositive(config.gyro_noise_inflation, "gyro_noise_inflation");
  requirePositive(config.random_walk_inflation, "random_walk_inflation");
  requirePositive(config.gravity_m_s2, "gravity_m_s2");
  requirePositive(config.init_accel_average_s, "init_accel_average_s");
  requirePositive(config.init_velocity_sigma_m_s, "init_velocity_sigma_m_s");
  requirePositive(config.init_attitude_sigma_rad, "init_attitude_sigma_rad");
  requirePositive(config.init_accel_bias_sigma_m_s2, "init_accel_bias_sigma_m_s2");
  requirePositive(config.init_gyro_bias_sigma_rad_s, "init_gyro_bias_sigma_rad_s");
  requirePositive(config.discontinuity_chi2, "discontinuity_chi2");
  requirePositive(config.discontinuity_min_step_m, "discontinuity_min_step_m");
  requirePositive(config.discontinuity_min_step_rad, "discontinuity_min_step_rad");
  requirePositive(config.gravity_update_after_s, "gravity_update_after_s");
  requirePositive(config.gravity_update_tolerance_m_s2, "gravity_update_tolerance_m_s2");
  requirePositive(config.gravity_update_sigma_m_s2, "gravity_update_sigma_m_s2");
  requirePositive(config.angular_accel_time_constant_s, "angular_accel_time_constant_s");
  // White noise integrates to density^2 * dt over a step, and so do the bias random walks.
  const auto squared = [](double x) { return x * x; };
  const ImuNoise& n = config.noise;
  accel_var_per_s_ = squared(config.accel_noise_inflation * n.accel_noise_density);
  gyro_var_per_s_ = squared(config.gyro_noise_inflation * n.gyro_noise_density);
  accel_bias_var_per_s_ = squared(config.random_walk_inflation * n.accel_random_walk);
  gyro_bias_var_per_s_ = squared(config.random_walk_inflation * n.gyro_random_walk);
}

bool PoseImuFilter::reject(std::string_view reason) {
  rejection_ = reason;
  return false;
}

bool PoseImuFilter::addImu(const ImuSample& sample) {
  if (!processImu(sample)) return false;
  if (initialized_) {
    HistoryEntry e;
    e.imu = sample;
    record(e);
  }
  return true;
}

void PoseImuFilter::record(HistoryEntry entry) {
  entry.after = capture();
  history_.push(entry);
}

PoseImuFilter::Snapshot PoseImuFilter::capture() const {
  Snapshot s;
  s.state_us = state_us_;
  s.last_imu_us = last_imu_us_;
  s.last_gyro_rad_s = last_gyro_rad_s_;
  s.last_accel_m_s2 = last_accel_m_s2_;
  s.p = p_;
  s.v = v_;
  s.ba = ba_;
  s.bg = bg_;
  s.p_filter_odom = p_filter_odom_;
  s.q = q_;
  s.q_filter_odom = q_filter_odom_;
  s.P = P_;
  s.reset_counter = reset_counter_;
  s.alpha_body = out_.alpha_body;
  s.last_pose_stamp_us = out_.last_pose_stamp_us;
  s.reanchor_count = out_.reanchor_count;
  return s;
}

void PoseImuFilter::restore(const Snapshot& s) {
  state_us_ = s.state_us;
  last_imu_us_ = s.last_imu_us;
  last_gyro_rad_s_ = s.last_gyro_rad_s;
  last_accel_m_s2_ = s.last_accel_m_s2;
  p_ = s.p;
  v_ = s.v;
  ba_ = s.ba;
  bg_ = s.bg;
  p_filter_odom_ = s.p_filter_odom;
  q_ = s.q;
  q_filter_odom_ = s.q_filter_odom;
  P_ = s.P;
  reset_counter_ = s.reset_counter;
  out_.alpha_body = s.alpha_body;
  out_.last_pose_stamp_us = s.last_pose_stamp_us;
  out_.reanchor_count = s.reanchor_count;
  refreshOutput();
}

bool PoseImuFilter::rewindTo(TimeUs stamp_us) {
  std::size_t keep = history_.size();
  while (keep > 0 && history_[keep - 1].after.state_us > stamp_us) --keep;
  if (keep == 0) return false;
  replay_.clear();
  for (std::size_t i = keep; i < history_.size(); ++i) replay_.push_back(history_[i]);
  restore(history_[keep - 1].after);
  history_.truncate(keep);
  return true;
}

bool PoseImuFilter::processImu(const ImuSample& sample) {
  if (!sample.gyro_rad_s.allFinite() || !sample.accel_m_s2.allFinite()) {
    return reject("IMU sample has a non-finite gyro or accel value");
  }
  // A pose may have brought the state to this very stamp: that sample is still new.
  if (has_imu_ && (sample.stamp_us <= last_imu_us_ || sample.stamp_us < state_us_)) {
    return reject("IMU sample is not newer than the filter state (inputs must be in time order)");
  }
  rejection_ = {};
  if (has_imu_ && toSeconds(sample.stamp_us - last_imu_us_) > config_.max_imu_gap_s) {
    restartAfterImuGap();
  }
  const double dt_imu_s = has_imu_ ? toSeconds(sample.stamp_us - last_imu_us_) : 0.0;
  if (!initialized_) {
    // Roll and pitch come from this average at the first pose; an exponential window forgets a
    // take-off that happened before the odometry started.
    const double k = has_imu_ ? dt_imu_s / (config_.init_accel_average_s + dt_imu_s) : 1.0;
    accel_average_m_s2_ += k * (sample.accel_m_s2 - accel_average_m_s2_);
  } else {
    // Trapezoidal: the mean of the readings that bracket the interval.
    propagate(sample.stamp_us, 0.5 * (last_gyro_rad_s_ + sample.gyro_rad_s),
              0.5 * (last_accel_m_s2_ + sample.accel_m_s2));
    // The bias cancels in the difference of raw readings.
    const Eigen::Vector3d derivative = (sample.gyro_rad_s - last_gyro_rad_s_) / dt_imu_s;
    const double k = dt_imu_s / (config_.angular_accel_time_constant_s + dt_imu_s);
    out_.alpha_body += k * (derivative - out_.alpha_body);
  }
  has_imu_ = true;
  state_us_ = sample.stamp_us;
  last_imu_us_ = sample.stamp_us;
  last_gyro_rad_s_ = sample.gyro_rad_s;
  last_accel_m_s2_ = sample.accel_m_s2;
  if (initialized_) {
    if (toSeconds(sample.stamp_us - out_.last_pose_stamp_us) > config_.gravity_update_after_s) {
      gravityUpdate(sample.accel_m_s2);
    }
    if (at_rest_) zeroVelocityUpdate();
    refreshOutput();
  }
  return true;
}

void PoseImuFilter::restartAfterImuGap() {
  initialized_ = false;
  has_imu_ = false;
  history_.clear();
  replay_.clear();
}

void PoseImuFilter::propagate(TimeUs stamp_us, const Eigen::Vector3d& gyro_rad_s,
                              const Eigen::Vector3d& accel_m_s2) {
  const double dt = toSeconds(stamp_us - state_us_);
  state_us_ = stamp_us;
  if (dt <= 0.0) return;
  const Eigen::Vector3d omega = gyro_rad_s - bg_;
  const Eigen::Vector3d accel = accel_m_s2 - ba_;
  const Eigen::Matrix3d R = q_.toRotationMatrix();
  const Eigen::Vector3d accel_world = R * accel - Eigen::Vector3d(0.0, 0.0, config_.gravity_m_s2);
  const Eigen::Quaterniond dq = so3::exp(omega * dt);

  p_ += v_ * dt + 0.5 * accel_world * dt * dt;
  v_ += accel_world * dt;
  q_ = (q_ * dq).normalized();

  // Error-state transition (Solà eq. 269, local attitude error). F is the identity but for five
  // 3x3 blocks, so P' = F P F^T is computed block-wise: only the p, v and theta rows, then the
  // same columns, change. Same result as the dense product at a fifth of the cost.
  //   F rows: p = [I, I dt, 0, 0, 0]; v = [0, I, A, B, 0]; theta = [0, 0, D, 0, -I dt].
  const Eigen::Matrix3d A = -R * so3::skew(accel) * dt;
  const Eigen::Matrix3d B = -R * dt;
  const Eigen::Matrix3d D = dq.toRotationMatrix().transpose();
  Matrix15d& FP = scratch_;
  FP = P_;
  FP.middleRows<3>(kP) += dt * P_.middleRows<3>(kV);
  FP.middleRows<3>(kV) += A * P_.middleRows<3>(kTheta) + B * P_.middleRows<3>(kBa);
  FP.middleRows<3>(kTheta) = D * P_.middleRows<3>(kTheta) - dt * P_.middleRows<3>(kBg);
  P_ = FP;
  P_.middleCols<3>(kP) += dt * FP.middleCols<3>(kV);
  P_.middleCols<3>(kV) +=
      FP.middleCols<3>(kTheta) * A.transpose() + FP.middleCols<3>(kBa) * B.transpose();
  P_.middleCols<3>(kTheta) = FP.middleCols<3>(kTheta) * D.transpose() - dt * FP.middleCols<3>(kBg);

  // Isotropic, so the world-frame velocity noise needs no rotation.
  P_.block<3, 3>(kV, kV).diagonal().array() += accel_var_per_s_ * dt;
  P_.block<3, 3>(kTheta, kTheta).diagonal().array() += gyro_var_per_s_ * dt;
  P_.block<3, 3>(kBa, kBa).diagonal().array() += accel_bias_var_per_s_ * dt;
  P_.block<3, 3>(kBg, kBg).diagonal().array() += gyro_bias_var_per_s_ * dt;
}

bool PoseImuFilter::updatePose(TimeUs stamp_us, const Eigen::Vector3d& p_odom,
                               const Eigen::Quaterniond& q_odom_body, const Matrix6d& cov,
                               std::uint32_t reset_counter) {
  if (!p_odom.allFinite() || !q_odom_body.coeffs().allFinite() || !cov.allFinite()) {
    return reject("pose has a non-finite position, quaternion or covariance");
  }
  if (std::abs(q_odom_body.norm() - 1.0) > kUnitNormTolerance) {
    return reject("pose quaternion is not unit (norm off by more than 1e-2)");
  }
  const Matrix6d cov_sym = 0.5 * (cov + cov.transpose());
  if (cov_sym.llt().info() != Eigen::Success) {
    return reject("pose covariance is not positive definite");
  }
  if (has_imu_ && toSeconds(stamp_us - last_imu_us_) > config_.max_imu_gap_s) {
    restartAfterImuGap();
    return reject("no IMU sample within max_imu_gap_s before the pose: the filter restarts");
  }
  if (!has_imu_) return reject("pose before any IMU sample: roll and pitch are unknown");
  // A late pose (the odometry's latency) is fused at its own time: back to the state then, fuse,
  // and replay what came after. Before the first pose there is no state to go back to: the
  // filter starts at the pose's time and the next IMU sample propagates from there.
  if (initialized_ && stamp_us < state_us_ &&
      (toSeconds(state_us_ - stamp_us) > config_.max_pose_delay_s || !rewindTo(stamp_us))) {
    return reject(
        "pose is older than the filter's history (PoseImuFilterConfig::max_pose_delay_s)");
  }
  rejection_ = {};
  const Eigen::Quaterniond q_ob = q_odom_body.normalized();
  fusePose(stamp_us, p_odom, q_ob, cov_sym, reset_counter);
  HistoryEntry e;
  e.is_pose = true;
  e.pose_us = stamp_us;
  e.pose_p = p_odom;
  e.pose_q = q_ob;
  e.pose_cov = cov_sym;
  e.pose_reset_counter = reset_counter;
  record(e);
  for (const HistoryEntry& later : replay_) {
    if (later.is_pose) {
      fusePose(later.pose_us, later.pose_p, later.pose_q, later.pose_cov, later.pose_reset_counter);
    } else {
      processImu(later.imu);
    }
    record(later);
  }
  replay_.clear();
  return true;
}

void PoseImuFilter::fusePose(TimeUs stamp_us, const Eigen::Vector3d& p_odom,
                             const Eigen::Quaterniond& q_ob, const Matrix6d& cov_sym,
                             std::uint32_t reset_counter) {
  if (!initialized_) {
    initialize(stamp_us, p_odom, q_ob, cov_sym, reset_counter);
  } else {
    // Between IMU samples: hold the last reading up to the pose's stamp.
    propagate(stamp_us, last_gyro_rad_s_, last_accel_m_s2_);
  }
  if (reset_counter != reset_counter_) {
    reanchor(p_odom, q_ob);
    reset_counter_ = reset_counter;
  }

  const auto innovation = [&](PoseInnovation& in) {
    const Eigen::Matrix3d R_fo = q_filter_odom_.toRotationMatrix();
    in.r.head<3>() = R_fo * p_odom + p_filter_odom_ - p_;
    in.r.tail<3>() = so3::log(q_.conjugate() * (q_filter_odom_ * q_ob));
    Matrix6d rot = Matrix6d::Identity();
    rot.topLeftCorner<3, 3>() = R_fo;
    in.R = rot * cov_sym * rot.transpose();
    in.PHt.leftCols<3>() = P_.middleCols<3>(kP);
    in.PHt.rightCols<3>() = P_.middleCols<3>(kTheta);
    Matrix6d S;
    S.topRows<3>() = in.PHt.middleRows<3>(kP);
    S.bottomRows<3>() = in.PHt.middleRows<3>(kTheta);
    S += in.R;
    in.S_llt.compute(S);
    in.chi2 = in.r.dot(in.S_llt.solve(in.r));
  };
  PoseInnovation in;
  innovation(in);
  const bool large_step = in.r.head<3>().norm() > config_.discontinuity_min_step_m ||
                          in.r.tail<3>().norm() > config_.discontinuity_min_step_rad;
  if (in.chi2 > config_.discontinuity_chi2 && large_step) {
    reanchor(p_odom, q_ob);
    innovation(in);
  }

  const Matrix15x6d K = in.S_llt.solve(in.PHt.transpose()).transpose();
  // Joseph form: stays symmetric positive semi-definite whatever the rounding.
  Matrix15d IKH = Matrix15d::Identity();
  IKH.middleCols<3>(kP) -= K.leftCols<3>();
  IKH.middleCols<3>(kTheta) -= K.rightCols<3>();
  P_ = (IKH * P_ * IKH.transpose() + K * in.R * K.transpose()).eval();
  inject(K * in.r);
  out_.last_pose_stamp_us = std::max(out_.last_pose_stamp_us, stamp_us);
  if (bias_snapshots_.empty() ||
      toSeconds(stamp_us - bias_snapshots_.back().stamp_us) >= kBiasSnapshotPeriodS) {
    bias_snapshots_.push(BiasSnapshot{stamp_us, ba_, bg_});
  }
  refreshOutput();
}

bool PoseImuFilter::restoreBiases(TimeUs stamp_us) {
  if (bias_snapshots_.empty()) return false;
  // Newest first; the oldest kept when none is old enough.
  std::size_t i = bias_snapshots_.size() - 1;
  while (i > 0 && bias_snapshots_[i].stamp_us > stamp_us) --i;
  ba_ = bias_snapshots_[i].ba;
  bg_ = bias_snapshots_[i].bg;
  refreshOutput();
  return true;
}

void PoseImuFilter::initialize(TimeUs stamp_us, const Eigen::Vector3d& p_odom,
                               const Eigen::Quaterniond& q_odom_body, const Matrix6d& cov,
                               std::uint32_t reset_counter) {
  // Tilt: the rotation taking the measured "up" (specific force at rest) onto the filter's z.
  const Eigen::Quaterniond q_tilt =
      Eigen::Quaterniond::FromTwoVectors(accel_average_m_s2_, Eigen::Vector3d::UnitZ());
  // Heading: the one of the odometry's attitude; the filter frame starts as the odometry frame.
  const double yaw_rad =
      so3::closestYaw(q_odom_body.toRotationMatrix() * q_tilt.toRotationMatrix().transpose());
  q_ = (so3::yawRotation(yaw_rad) * q_tilt).normalized();
  p_ = p_odom;
  v_.setZero();
  ba_.setZero();
  bias_snapshots_.clear();
  bg_.setZero();
  q_filter_odom_.setIdentity();
  p_filter_odom_.setZero();

  const auto variance = [](double sigma) { return sigma * sigma; };
  P_.setZero();
  P_.block<3, 3>(kP, kP) = cov.topLeftCorner<3, 3>();
  P_.block<3, 3>(kV, kV).diagonal().setConstant(variance(config_.init_velocity_sigma_m_s));
  P_.block<3, 3>(kTheta, kTheta).diagonal().setConstant(variance(config_.init_attitude_sigma_rad));
  P_.block<3, 3>(kBa, kBa).diagonal().setConstant(variance(config_.init_accel_bias_sigma_m_s2));
  P_.block<3, 3>(kBg, kBg).diagonal().setConstant(variance(config_.init_gyro_bias_sigma_rad_s));

  state_us_ = stamp_us;
  reset_counter_ = reset_counter;
  out_.alpha_body.setZero();
  out_.reanchor_count = 0;
  initialized_ = true;
}

void PoseImuFilter::reanchor(const Eigen::Vector3d& p_odom, const Eigen::Quaterniond& q_odom_body) {
  // Both frames are gravity-aligned, so only the heading and the origin are re-estimated; the
  // tilt difference that remains is fused as an ordinary attitude residual.
  const double yaw_rad =
      so3::closestYaw(q_.toRotationMatrix() * q_odom_body.toRotationMatrix().transpose());
  q_filter_odom_ = so3::yawRotation(yaw_rad);
  p_filter_odom_ = p_ - q_filter_odom_ * p_odom;
  ++out_.reanchor_count;
}

void PoseImuFilter::gravityUpdate(const Eigen::Vector3d& accel_m_s2) {
  const Eigen::Vector3d specific_force = accel_m_s2 - ba_;
  if (std::abs(specific_force.norm() - config_.gravity_m_s2) >
      config_.gravity_update_tolerance_m_s2) {
    return;  // the vehicle is accelerating: the reading says little about "up"
  }
  // At rest the accelerometer reads R^T (0, 0, g); the error rotation moves it by
  // [R^T g]x dtheta. Yaw is in the null space: only roll and pitch are corrected.
  const Eigen::Vector3d up_body = q_.conjugate() * Eigen::Vector3d(0.0, 0.0, config_.gravity_m_s2);
  const Eigen::Vector3d r = specific_force - up_body;
  const Eigen::Matrix3d H = so3::skew(up_body);
  const Matrix15x3d PHt = P_.middleCols<3>(kTheta) * H.transpose();
  const double sigma2 = config_.gravity_update_sigma_m_s2 * config_.gravity_update_sigma_m_s2;
  const Eigen::Matrix3d S = H * PHt.middleRows<3>(kTheta) + sigma2 * Eigen::Matrix3d::Identity();
  const Eigen::LLT<Eigen::Matrix3d> S_llt(S);
  // A suboptimal gain that corrects only what gravity observes: the tilt and the gyro bias about
  // the horizontal body axes. Through correlations the optimal gain would also move yaw, and with
  // the yaw-axis bias unknown (no pose for long) the yaw variance is far outside the linear range,
  // so those moves are degrees of noise. The Joseph form keeps P right for any gain.
  const Eigen::Vector3d u = up_body.normalized();
  const Eigen::Matrix3d horizontal = Eigen::Matrix3d::Identity() - u * u.transpose();
  const Matrix15x3d K_opt = S_llt.solve(PHt.transpose()).transpose();
  Matrix15x3d K = Matrix15x3d::Zero();
  K.middleRows<3>(kTheta) = horizontal * K_opt.middleRows<3>(kTheta);
  K.middleRows<3>(kBg) = horizontal * K_opt.middleRows<3>(kBg);
  Matrix15d IKH = Matrix15d::Identity();
  IKH.middleCols<3>(kTheta) -= K * H;
  P_ = (IKH * P_ * IKH.transpose() + sigma2 * K * K.transpose()).eval();
  inject(K * r);
}

void PoseImuFilter::zeroVelocityUpdate() {
  // z = 0 = v + noise: H selects the velocity block.
  const double sigma2 = config_.zero_velocity_sigma_m_s * config_.zero_velocity_sigma_m_s;
  const Matrix15x3d PHt = P_.middleCols<3>(kV);
  const Eigen::Matrix3d S = PHt.middleRows<3>(kV) + sigma2 * Eigen::Matrix3d::Identity();
  const Matrix15x3d K = Eigen::LLT<Eigen::Matrix3d>(S).solve(PHt.transpose()).transpose();
  Matrix15d IKH = Matrix15d::Identity();
  IKH.middleCols<3>(kV) -= K;
  P_ = (IKH * P_ * IKH.transpose() + sigma2 * K * K.transpose()).eval();
  inject(K * (-v_));
}

void PoseImuFilter::inject(const Vector15d& dx) {
  p_ += dx.segment<3>(kP);
  v_ += dx.segment<3>(kV);
  q_ = (q_ * so3::exp(dx.segment<3>(kTheta))).normalized();
  ba_ += dx.segment<3>(kBa);
  bg_ += dx.segment<3>(kBg);
  // The error is reset to zero about the corrected attitude; its covariance follows (Solà 6.3).
  Matrix15d G = Matrix15d::Identity();
  G.block<3, 3>(kTheta, kTheta) -= so3::skew(0.5 * dx.segment<3>(kTheta));
  P_ = (G * P_ * G.transpose()).eval();
  P_ = (0.5 * (P_ + P_.transpose())).eval();
}

void PoseImuFilter::changeImu(const Eigen::Vector3d& gyro_bias_delta_rad_s,
                              const Eigen::Vector3d& accel_bias_delta_m_s2) {
  if (!gyro_bias_delta_rad_s.allFinite() || !accel_bias_delta_m_s2.allFinite()) return;
  bg_ += gyro_bias_delta_rad_s;
  ba_ += accel_bias_delta_m_s2;
  last_gyro_rad_s_ += gyro_bias_delta_rad_s;
  last_accel_m_s2_ += accel_bias_delta_m_s2;
  accel_average_m_s2_ += accel_bias_delta_m_s2;
  for (std::size_t i = 0; i < bias_snapshots_.size(); ++i) {
    bias_snapshots_[i].ba += accel_bias_delta_m_s2;
    bias_snapshots_[i].bg += gyro_bias_delta_rad_s;
  }
  history_.clear();
  replay_.clear();
  refreshOutput();
}

void PoseImuFilter::refreshOutput() {
  const Eigen::Quaterniond q_body_world = q_.conjugate();
  out_.stamp_us = state_us_;
  out_.p_world = p_;
  out_.q_world_body = q_;
  out_.v_world = v_;
  out_.v_body = q_body_world * v_;
  out_.omega_body = last_gyro_rad_s_ - bg_;
  out_.a_body =
      (last_accel_m_s2_ - ba_) - q_body_world * Eigen::Vector3d(0.0, 0.0, config_.gravity_m_s2);
  out_.accel_bias = ba_;
  out_.gyro_bias = bg_;
  out_.P = P_;
  out_.q_filter_odom = q_filter_odom_;
  out_.p_filter_odom = p_filter_odom_;
}

}  // namespace hero::estimation
