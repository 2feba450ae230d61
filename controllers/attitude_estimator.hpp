#pragma once
// The autopilot's own attitude estimate, on the autopilot's own IMU (docs/controllers.md,
// "Autopilot attitude"). Real autopilots keep their attitude loop on their own estimator, so that
// the vehicle stays level whatever the companion computer's estimator does; this is that
// estimator for the simulated vehicle: a complementary filter on SO(3) (Mahony, Hamel & Pflimlin,
// IEEE TAC 2008) —
//
//   omega = gyro - b + e,   e = accel_gain (f/|f| x R^T z) + aid_gain log(R^T R_hero),
//   b' = -bias_gain e,      R' = R [omega]x,
//
// where the accelerometer term (roll and pitch towards the measured gravity) applies only while
// |f| is within accel_gate_m_s2 of g and accel_after_s after the last aid (a multirotor's
// accelerometer measures its thrust, which leaves gravity whenever it accelerates, e.g. while a
// landing brakes), and the aiding term only while HeRO vouches for its attitude
// (aid() each control period; like an autopilot fusing an external-vision attitude). The first aid
// after start-up or after the IMU was lost sets the attitude outright. Without aiding the attitude
// carries on from the gyro with the bias it learnt, roll and pitch held by the accelerometer; the
// yaw drifts slowly.
//
// Velocity. While HeRO also vouches for its velocity, the estimator integrates its own
// accelerometer into a world velocity pulled towards HeRO's (velocity_gain), and learns its
// accelerometer's bias from HeRO's bias-corrected specific force (a running mean over
// force_bias_time_constant_s). Without aiding it dead-reckons that velocity for at most
// max_velocity_dead_reckoning_s: long enough to brake a landing from cruise.
//
// Pure (time comes from the samples), allocation-free, not thread-safe.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/imu_sample.hpp"
#include "estimation/time.hpp"

namespace hero::controllers {

struct AttitudeEstimatorParams {
  double accel_gain = 0.1;       // 1/s
  double aid_gain = 2.0;         // 1/s
  double bias_gain = 0.3;        // 1/s
  double accel_gate_m_s2 = 1.0;  // |f| within this of g for the accelerometer to correct
  double accel_after_s = 10.0;   // ... and only this long after the last aid
  double max_gap_s = 0.05;       // longer without a reading: not valid, started again
  double max_bias_rad_s = 0.2;   // the learnt gyro bias is clamped to this per axis
  double velocity_gain = 2.0;    // 1/s
  double force_bias_time_constant_s = 5.0;
  double max_velocity_dead_reckoning_s = 5.0;
  double gravity_m_s2 = 9.81;
};
// Throws std::invalid_argument naming the field when a value is out of range.
void validate(const AttitudeEstimatorParams& p);

// What the flight controller's attitude loop takes from the autopilot.
struct AutopilotAttitude {
  bool valid = false;
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();           // rad/s, bias-corrected
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();  // m/s^2, bias-corrected
  // The autopilot's world velocity: HeRO's while aided, then dead-reckoned (valid for
  // max_velocity_dead_reckoning_s after the last velocity aid).
  bool velocity_valid = false;
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
};

// What HeRO vouches for at one control period (absent fields: not Good).
struct AttitudeAid {
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  bool has_velocity = false;
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
  bool has_specific_force = false;
  Eigen::Vector3d specific_force_body = Eigen::Vector3d::Zero();  // HeRO's, bias-corrected
};

class AttitudeEstimator {
 public:
  explicit AttitudeEstimator(AttitudeEstimatorParams params = {});

  // One reading of the autopilot's IMU (stamps strictly increasing; others are ignored, as are
  // non-finite readings).
  void addImu(const estimation::ImuSample& sample);
  // HeRO's attitude (and velocity and specific force when Good), while its attitude quality is
  // Good; applied with the next reading.
  void aid(const AttitudeAid& aid);

  // The estimate at now_us: valid once started and while the IMU is not older than max_gap_s.
  AutopilotAttitude output(TimeUs now_us) const;
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  const Eigen::Vector3d& accelBias() const { return force_bias_; }

 private:
  AttitudeEstimatorParams p_;
  bool started_ = false;  // attitude initialised from the accelerometer
  bool aligned_ = false;  // attitude set by an aid since started
  TimeUs last_us_ = 0;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  bool has_aid_ = false;
  AttitudeAid aid_;
  Eigen::Vector3d force_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world_ = Eigen::Vector3d::Zero();
  bool has_velocity_ = false;
  TimeUs velocity_aid_us_ = 0;
  TimeUs unaided_since_us_ = 0;  // last aided reading
};

}  // namespace hero::controllers
