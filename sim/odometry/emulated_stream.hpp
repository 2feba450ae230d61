#pragma once
// Emulated odometry streams for fast runs: VIO, LIO and optical flow + range finder outputs made
// from the TRUE motion, with the errors and failures of the real algorithms (random-walk drift of
// position and yaw, scale error, noise, rate, latency; loss of tracking in dust and darkness, drift
// on featureless walls, gaps under sensor dropouts; re-initialisation only when conditions allow).
// They publish estimation::OdometrySample exactly as a real stream would: in their own world frame,
// with covariances, health metrics, the fields they provide and a reset counter bumped on every
// restart. Models, defaults and YAML format: docs/sim_odometry.md.
//
// Deterministic for a given spec, seed and sequence of calls. step() does not allocate once the
// output vector has capacity (the latency queue is sized at construction). Not thread-safe.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "estimation/odometry_sample.hpp"
#include "estimation/time.hpp"
#include "sim/environment/conditions.hpp"
#include "sim/environment/environment.hpp"

namespace hero::sim {

enum class EmulatedKind : std::uint8_t { Vio, Lio, Flow };
// Names in mission files: vio, lio, flow.
const char* emulatedKindName(EmulatedKind kind);

// White noise on each published value (1 sigma), before degradation.
struct EmulatedNoise {
  double position_m = 0.005;
  double attitude_rad = 0.002;
  double velocity_m_s = 0.02;
  double angular_rate_rad_s = 0.005;
  double height_m = 0.02;  // flow: the range finder
};

// Drift of the estimate, before degradation. The position and yaw errors are random walks; the
// scale error (VIO and flow) is drawn once per (re)initialisation, N(1, scale_sigma).
struct EmulatedDrift {
  double position_m_per_sqrt_s = 0.01;  // per axis
  double yaw_rad_per_sqrt_s = 0.001;
  double scale_sigma = 0.01;
  // The reported position and yaw variance follow the drift's growth and forget it over this
  // horizon (a sliding-window estimator reports the uncertainty of its window, not of the whole
  // run), so a healthy stream's covariance settles at about sigma^2 x horizon.
  double covariance_horizon_s = 30.0;
};

// How the environment degrades the stream. A quality in [0, 1] is the product of three factors:
// dust (1 at or below dust_clear, 0 at or above dust_opaque, linear in between), light (0 at or
// below light_min, 1 at or above light_full) and texture (likewise); a factor whose *_full is 0 is
// always 1 (LIO ignores light and texture). The drift rate grows by
// max(quality, lost_quality)^-drift_exponent (its variance by the square) and the white noise by
// the square root of that; below degraded_quality the status is Degraded. Below lost_quality for
// lost_after_s, or without data from one of its sensors for max_sensor_gap_s, it is Lost and
// publishes nothing until it re-initialises.
struct EmulatedFailure {
  double dust_clear = 0.0;
  double dust_opaque = 0.5;
  double light_min = 0.1;
  double light_full = 0.4;
  double texture_min = 0.05;
  double texture_full = 0.5;
  double degraded_quality = 0.4;
  double lost_quality = 0.12;
  double lost_after_s = 0.3;
  double max_sensor_gap_s = 0.5;
  double drift_exponent = 2.0;
  double max_height_m = 0.0;  // flow: above this the range finder and flow see no ground (0: none)
};

// Health figures of a fully healthy stream; they fall with the quality.
struct EmulatedMetrics {
  double nominal_features = 150.0;  // VIO and flow: tracked_features (VIO also inliers, 80 %)
  double nominal_fitness = 0.02;    // LIO: scan-match residual (m), grows 10x towards quality 0
  double nominal_degeneracy = 0.1;  // LIO: rises to 1 towards quality 0
};

// When a (re)initialisation succeeds: the conditions at the vehicle must allow it continuously
// for init_time_s. A stream initialises at start and after a request; with auto_reinit a Lost
// stream also restarts by itself once conditions allow.
struct EmulatedReinit {
  double init_time_s = 1.0;
  double max_dust = 0.1;
  double min_light = 0.5;
  double min_texture = 0.3;
  double max_speed_m_s = 0.3;
  bool auto_reinit = false;
};

struct EmulatedStreamSpec {
  std::string name;
  EmulatedKind kind = EmulatedKind::Vio;
  double rate_hz = 20.0;
  TimeUs latency_us = 40'000;  // publication time - measurement time
  EmulatedNoise noise;
  EmulatedDrift drift;
  EmulatedFailure failure;
  EmulatedMetrics metrics;
  EmulatedReinit reinit;
  // The IMU an inertial kind (vio, lio) integrates, by name, when the vehicle has several: a fault
  // on it stops the stream. Empty: faults on every IMU do.
  std::string imu;
};

// The defaults of a kind (docs/sim_odometry.md says where the numbers come from).
EmulatedStreamSpec defaultSpec(EmulatedKind kind, std::string name);

// Parses the mission's top-level `emulated_streams:` list (absent: none): each entry a name, a
// kind and overrides of that kind's defaults. Throws EnvironmentError naming file:line: key.
std::vector<EmulatedStreamSpec> parseEmulatedStreams(const std::string& mission_yaml_text,
                                                     const std::string& file);

// The true state of the vehicle at one sim step.
struct EmulatedTruth {
  TimeUs stamp_us = 0;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();
  double height_above_floor_m = 0.0;
  bool landed = false;
};

enum class EmulatedStatus : std::uint8_t { Tracking, Degraded, Lost, Initializing };
const char* emulatedStatusName(EmulatedStatus status);

// One emulated stream. Its own world frame is fixed at each (re)initialisation: origin at the body
// position then, z up (VIO and LIO know gravity), x along the body's heading then; so the first
// pose is position zero, yaw zero, with the true roll and pitch.
class EmulatedStream {
 public:
  // Throws EnvironmentError when the spec is out of range.
  EmulatedStream(EmulatedStreamSpec spec, std::uint64_t seed);

  const EmulatedStreamSpec& spec() const { return spec_; }

  // Call every sim step (1 kHz, or at least at the stream's rate) with the truth, the conditions
  // at the vehicle and the environment (for sensor dropouts). Measures at the stream's rate and
  // appends to `out` the samples whose publication time (stamp + latency) has come, each stamped
  // with its measurement time. Throws std::invalid_argument when time goes backwards.
  void step(const EmulatedTruth& truth, const EnvironmentConditions& at_vehicle,
            const Environment& env, std::vector<estimation::OdometrySample>& out);

  // Starts a re-initialisation: the stream drops what it has not published, stops publishing and
  // initialises again once conditions allow (it keeps trying; a request in bad conditions does not
  // fail, it waits). A request while already initialising changes nothing.
  void requestReinit(TimeUs now_us);

  EmulatedStatus status() const { return status_; }
  std::uint32_t resetCounter() const { return reset_counter_; }
  // The quality (0 .. 1) the stream saw at its last measurement.
  double quality() const { return quality_; }

 private:
  struct Pending {
    TimeUs publish_us = 0;
    estimation::OdometrySample sample;
  };

  double qualityOf(const EnvironmentConditions& c, double height_m) const;
  bool initAllowed(const EmulatedTruth& truth, const EnvironmentConditions& c,
                   const Environment& env) const;
  bool sensorsDeliver(const Environment& env, TimeUs stamp_us) const;
  // Rate factor of the IMU this stream integrates (spec().imu; every IMU when unnamed).
  double imuRate(const Environment& env) const;
  void initialise(const EmulatedTruth& truth);
  void measure(const EmulatedTruth& truth, const EnvironmentConditions& c, const Environment& env);
  void propagate(const EmulatedTruth& truth, double degrade);
  estimation::OdometrySample makeSample(const EmulatedTruth& truth, double noise_factor);
  void push(const estimation::OdometrySample& sample);
  double gauss(double sigma);

  EmulatedStreamSpec spec_;
  TimeUs period_us_;
  SensorId primary_;
  bool uses_imu_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};

  EmulatedStatus status_ = EmulatedStatus::Initializing;
  std::uint32_t reset_counter_ = 0;
  bool initialised_once_ = false;
  bool stepped_ = false;
  TimeUs last_step_us_ = 0;
  TimeUs next_measure_us_ = 0;
  TimeUs init_ok_since_us_ = -1;  // -1: conditions do not allow initialising
  TimeUs bad_since_us_ = -1;      // -1: quality above lost_quality
  TimeUs last_delivered_us_ = 0;  // last measurement time all sensors delivered
  double quality_ = 0.0;

  // The estimate, in the stream's frame.
  Eigen::Quaterniond q_frame_world_ = Eigen::Quaterniond::Identity();  // frame at (re)init
  Eigen::Vector3d p_est_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_true_prev_ = Eigen::Vector3d::Zero();
  TimeUs prev_us_ = 0;
  double yaw_error_rad_ = 0.0;
  double scale_ = 1.0;
  double position_var_m2_ = 0.0;  // reported, per axis
  double yaw_var_rad2_ = 0.0;

  std::vector<Pending> queue_;  // ring buffer, fixed capacity
  std::size_t queue_head_ = 0;
  std::size_t queue_size_ = 0;
};

}  // namespace hero::sim
