#pragma once
// A loosely coupled pose + IMU error-state Kalman filter (Solà, "Quaternion kinematics for the
// error-state Kalman filter", 2017). It turns a pose-only odometry (VO, LiDAR odometry: position
// and attitude, no velocity) into the full state HeRO needs, p, v, R, omega, a, alpha, with the
// IMU biases learnt while poses arrive, and keeps attitude, rates and accelerations going from the
// IMU alone when they stop.
//
// Frames. The filter frame F is gravity-aligned (z up, gravity (0, 0, -g)); it is the odometry's
// world frame at the first pose. The odometry frame O is assumed gravity-aligned too (EuRoC's VIO
// frames and the vicon frame are): F and O differ only by a yaw and a translation,
// T_filter_odom, identity until the odometry restarts. Body = IMU frame.
//
// Resets. When reset_counter changes, or a pose disagrees with the prediction far beyond its
// uncertainty (a discontinuity the odometry did not announce), T_filter_odom is recomputed so that
// the new pose maps onto the current estimate: the output does not jump, and later poses correct
// it relative to that anchor.
//
// Timing. Inputs must come in stamp order across both calls (an IMU sample or pose older than the
// filter's state is rejected; equal stamps are fine in either order); a pose between two IMU
// samples is applied at its own stamp, the last IMU reading held up to it.
// No heap allocation in addImu/updatePose. Not thread-safe: one owner calls it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string_view>

#include "estimation/imu/imu_noise.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/ring_buffer.hpp"
#include "estimation/time.hpp"

namespace hero::estimation {

struct PoseImuFilterConfig {
  ImuNoise noise;  // continuous-time densities (readEurocImuNoise, or the ADIS16448 defaults)
  // Kalibr-style densities are measured at rest; in flight, vibration and the scale, axis and
  // timing errors this filter does not model add to them. These factors multiply the densities;
  // the defaults are the best measured on EuRoC V1_01 (docs/pose_imu_filter.md).
  double accel_noise_inflation = 10.0;
  double gyro_noise_inflation = 20.0;
  double random_walk_inflation = 10.0;
  double gravity_m_s2 = 9.81;
  // Time constant of the accelerometer average that gives roll and pitch at the first pose.
  double init_accel_average_s = 0.5;
  // Initial 1-sigma uncertainties: velocity is unknown at the first pose, attitude has the
  // accelerometer's tilt error, the biases are the sensor's turn-on biases.
  double init_velocity_sigma_m_s = 1.0;
  double init_attitude_sigma_rad = 0.05;
  double init_accel_bias_sigma_m_s2 = 0.2;
  double init_gyro_bias_sigma_rad_s = 0.1;
  // A pose is a discontinuity when its squared Mahalanobis distance to the prediction exceeds
  // discontinuity_chi2 AND it is off by more than one of the steps (so that a measurement with a
  // too-small covariance is not mistaken for a restart).
  double discontinuity_chi2 = 1000.0;
  double discontinuity_min_step_m = 0.2;
  double discontinuity_min_step_rad = 0.1;
  // Without poses for gravity_update_after_s, each IMU sample whose specific force is within
  // gravity_update_tolerance_m_s2 of g corrects roll and pitch, as a measurement of gravity with
  // gravity_update_sigma_m_s2 (large: it also carries the vehicle's own acceleration).
  double gravity_update_after_s = 0.5;
  double gravity_update_tolerance_m_s2 = 0.5;
  double gravity_update_sigma_m_s2 = 1.0;
  // While the vehicle is at rest on the ground (setAtRest), every IMU sample is also a
  // measurement of zero velocity with this sigma (a zero-velocity update): the velocity, and so
  // the dead-reckoned position, stop drifting, and the accelerometer bias is learnt.
  double zero_velocity_sigma_m_s = 0.1;
  // Low-pass time constant of the differentiated gyro that gives the angular acceleration.
  double angular_accel_time_constant_s = 0.05;
  // Odometry arrives late (its latency: tens of ms for VIO/LIO) while the IMU is current. A pose
  // up to this much older than the newest IMU sample is fused at its own time: the filter goes
  // back to its state at the IMU sample just before the pose, fuses it there, and replays the IMU
  // samples since. Older poses are refused. The history this needs is allocated at construction.
  double max_pose_delay_s = 0.3;
  // An IMU that has been silent longer than this (> 0) leaves the state stale: nothing propagated
  // it meanwhile, and holding the last reading over the gap would integrate it for seconds. The
  // filter then starts again: not initialised, until a pose after the IMU's return initialises it
  // (roll and pitch from the readings since the return); poses while the IMU is away are refused.
  double max_imu_gap_s = 0.5;
};

class PoseImuFilter {
 public:
  using Matrix15d = Eigen::Matrix<double, 15, 15>;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;

  // Error-state order of P: [dp (m), dv (m/s), dtheta (rad, body), db_a (m/s^2), db_g (rad/s)].
  static constexpr int kP = 0;
  static constexpr int kV = 3;
  static constexpr int kTheta = 6;
  static constexpr int kBa = 9;
  static constexpr int kBg = 12;

  struct Output {
    TimeUs stamp_us = 0;  // time of the state: the latest IMU sample or pose
    Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  // filter frame, m
    Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
    Eigen::Vector3d v_world = Eigen::Vector3d::Zero();     // m/s
    Eigen::Vector3d v_body = Eigen::Vector3d::Zero();      // m/s
    Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();  // rad/s, bias-corrected gyro
    Eigen::Vector3d a_body = Eigen::Vector3d::Zero();      // m/s^2, specific force minus gravity
    Eigen::Vector3d alpha_body = Eigen::Vector3d::Zero();  // rad/s^2, low-passed d(omega)/dt
    Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();  // m/s^2
    Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();   // rad/s
    Matrix15d P = Matrix15d::Zero();                       // error-state covariance, order above
    // T_filter_odom: p_filter = q_filter_odom * p_odom + p_filter_odom.
    Eigen::Quaterniond q_filter_odom = Eigen::Quaterniond::Identity();
    Eigen::Vector3d p_filter_odom = Eigen::Vector3d::Zero();
    TimeUs last_pose_stamp_us = 0;     // last pose fused; older than a while means dead reckoning
    std::uint32_t reanchor_count = 0;  // resets and discontinuities absorbed so far
  };

  // Throws std::invalid_argument naming the field when a config value is not positive and finite.
  explicit PoseImuFilter(const PoseImuFilterConfig& config);

  // Propagates the nominal state and the error covariance to the sample's stamp (before the first
  // pose it only feeds the gravity average). False, with no state change, when the sample is
  // non-finite, older than the state, or not newer than the previous IMU sample.
  bool addImu(const ImuSample& sample);

  // Fuses a pose of the odometry in ITS OWN world frame; cov is over [position (m, odometry
  // frame), rotation (rad, small angle in the body frame)] and must be positive definite;
  // reset_counter changes when the odometry restarts at a new origin. The first accepted pose
  // initialises the filter (it needs an IMU sample before it). False, with no state change, when
  // the input is non-finite, the quaternion is far from unit, cov is not positive definite, the
  // stamp is older than the state, or no IMU sample has arrived yet.
  bool updatePose(TimeUs stamp_us, const Eigen::Vector3d& p_odom,
                  const Eigen::Quaterniond& q_odom_body, const Matrix6d& cov,
                  std::uint32_t reset_counter);

  // The vehicle stands on the ground with its motors stopped (the autopilot's landed state), or
  // no longer does. Applies from the next IMU sample on.
  void setAtRest(bool at_rest) { at_rest_ = at_rest; }
  bool atRest() const { return at_rest_; }

  bool initialized() const { return initialized_; }
  const Output& output() const { return out_; }
  // Why the last addImu/updatePose returned false (a static string), empty after a success.
  std::string_view rejectionReason() const { return rejection_; }

  // The readings come from another IMU from the next sample on, one whose biases differ from the
  // last one's by these (new minus old): the bias estimates and the held reading move with it, and
  // the replay history (the old IMU's readings) is dropped, so a pose stamped before the change
  // is refused. Non-finite deltas change nothing.
  void changeImu(const Eigen::Vector3d& gyro_bias_delta_rad_s,
                 const Eigen::Vector3d& accel_bias_delta_m_s2);

  // The bias estimates go back to what they were at or before stamp_us (the newest of the
  // snapshots taken every kBiasSnapshotPeriodS of fused poses, kBiasSnapshots kept; the oldest
  // when none is that old). For a pose source that turned out to have failed: its last window
  // pulled the biases with it (a VIO pulled the z accelerometer bias by 0.06 m/s^2 in the second
  // before its failure was detected, and an attitude landing integrating that descended ever
  // faster). False, with no change, when no snapshot exists.
  bool restoreBiases(TimeUs stamp_us);
  static constexpr double kBiasSnapshotPeriodS = 0.1;
  static constexpr std::size_t kBiasSnapshots = 64;

 private:
  void propagate(TimeUs stamp_us, const Eigen::Vector3d& gyro_rad_s,
                 const Eigen::Vector3d& accel_m_s2);
  void initialize(TimeUs stamp_us, const Eigen::Vector3d& p_odom,
                  const Eigen::Quaterniond& q_odom_body, const Matrix6d& cov,
                  std::uint32_t reset_counter);
  // Re-anchors T_filter_odom so that the given odometry pose maps onto the current estimate.
  void reanchor(const Eigen::Vector3d& p_odom, const Eigen::Quaterniond& q_odom_body);
  void gravityUpdate(const Eigen::Vector3d& accel_m_s2);
  void zeroVelocityUpdate();
  // Injects the error estimate into the nominal state and resets the error (Solà 6.2, 6.3).
  void inject(const Eigen::Matrix<double, 15, 1>& dx);
  void refreshOutput();
  bool reject(std::string_view reason);
  // Forgets the state after an IMU gap (max_imu_gap_s): the next pose initialises it afresh.
  void restartAfterImuGap();

  // Everything addImu and updatePose change, so the filter can go back to an earlier IMU sample.
  struct Snapshot {
    TimeUs state_us = 0, last_imu_us = 0;
    Eigen::Vector3d last_gyro_rad_s = Eigen::Vector3d::Zero(),
                    last_accel_m_s2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    Eigen::Vector3d ba = Eigen::Vector3d::Zero(), bg = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_filter_odom = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond q_filter_odom = Eigen::Quaterniond::Identity();
    Matrix15d P = Matrix15d::Zero();
    std::uint32_t reset_counter = 0;
    // The output is a function of the above but for these (refreshOutput rebuilds the rest).
    Eigen::Vector3d alpha_body = Eigen::Vector3d::Zero();
    TimeUs last_pose_stamp_us = 0;
    std::uint32_t reanchor_count = 0;
  };
  // An input the filter processed (an IMU sample or an accepted pose) and the state after it.
  struct HistoryEntry {
    bool is_pose = false;
    ImuSample imu;
    TimeUs pose_us = 0;
    Eigen::Vector3d pose_p = Eigen::Vector3d::Zero();
    Eigen::Quaterniond pose_q = Eigen::Quaterniond::Identity();
    Matrix6d pose_cov = Matrix6d::Zero();
    std::uint32_t pose_reset_counter = 0;
    Snapshot after;
  };
  Snapshot capture() const;
  void restore(const Snapshot& s);
  bool processImu(const ImuSample& sample);
  // The pose update proper, on validated input at or after the state's time.
  void fusePose(TimeUs stamp_us, const Eigen::Vector3d& p_odom, const Eigen::Quaterniond& q_ob,
                const Matrix6d& cov_sym, std::uint32_t reset_counter);
  void record(HistoryEntry entry);
  // Brings the state back to the last history entry at or before stamp_us and moves the later
  // entries to replay_; false when the history does not reach back that far.
  bool rewindTo(TimeUs stamp_us);

  PoseImuFilterConfig config_;
  // Inflated noise variances per second of propagation: [accel, gyro, accel bias, gyro bias].
  double accel_var_per_s_ = 0.0;
  double gyro_var_per_s_ = 0.0;
  double accel_bias_var_per_s_ = 0.0;
  double gyro_bias_var_per_s_ = 0.0;
  bool initialized_ = false;
  bool has_imu_ = false;
  bool at_rest_ = false;
  std::uint32_t reset_counter_ = 0;
  TimeUs state_us_ = 0;
  TimeUs last_imu_us_ = 0;
  Eigen::Vector3d last_gyro_rad_s_ = Eigen::Vector3d::Zero();  // raw, for the next propagation
  Eigen::Vector3d last_accel_m_s2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_average_m_s2_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d ba_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg_ = Eigen::Vector3d::Zero();
  Matrix15d P_ = Matrix15d::Zero();
  Matrix15d scratch_ = Matrix15d::Zero();  // F P during propagation
  Eigen::Quaterniond q_filter_odom_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_filter_odom_ = Eigen::Vector3d::Zero();
  Output out_;
  std::string_view rejection_;
  RingBuffer<HistoryEntry> history_;
  std::vector<HistoryEntry> replay_;  // capacity reserved at construction
  struct BiasSnapshot {
    TimeUs stamp_us = 0;
    Eigen::Vector3d ba = Eigen::Vector3d::Zero();
    Eigen::Vector3d bg = Eigen::Vector3d::Zero();
  };
  RingBuffer<BiasSnapshot> bias_snapshots_{kBiasSnapshots};
};

}  // namespace hero::estimation
