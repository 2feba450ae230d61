// The emulated streams' motion, error and failure models (docs/sim_odometry.md).
#include "sim/odometry/emulated_stream.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "estimation/imu/so3.hpp"
#include "sim/odometry/emulated_spec_check.hpp"

namespace hero::sim {
namespace {

using estimation::OdometrySample;

// A factor of the quality: 1 at or above `full`, 0 at or below `min` (disabled when full is 0).
double ramp(double value, double min, double full) {
  if (full <= 0.0) return 1.0;
  if (full <= min) return value >= full ? 1.0 : 0.0;
  return std::clamp((value - min) / (full - min), 0.0, 1.0);
}

// Share of the tracked features that are inliers in a healthy VIO (RANSAC on the stereo matches).
constexpr double kInlierShare = 0.8;
// Relative scatter of the reported feature count from frame to frame.
constexpr double kFeatureScatter = 0.05;
// LIO fitness at quality 0, as a multiple of the nominal.
constexpr double kWorstFitnessFactor = 10.0;

}  // namespace

const char* emulatedKindName(EmulatedKind kind) {
  switch (kind) {
    case EmulatedKind::Vio:
      return "vio";
    case EmulatedKind::Lio:
      return "lio";
    case EmulatedKind::Flow:
      return "flow";
  }
  return "unknown";
}

const char* emulatedStatusName(EmulatedStatus status) {
  switch (status) {
    case EmulatedStatus::Tracking:
      return "tracking";
    case EmulatedStatus::Degraded:
      return "degraded";
    case EmulatedStatus::Lost:
      return "lost";
    case EmulatedStatus::Initializing:
      return "initializing";
  }
  return "unknown";
}

EmulatedStream::EmulatedStream(EmulatedStreamSpec spec, std::uint64_t seed)
    : spec_(std::move(spec)), rng_(seed) {
  const std::string problem = checkEmulatedSpec(spec_);
  if (!problem.empty()) throw EnvironmentError("emulated stream '" + spec_.name + "': " + problem);
  period_us_ = std::max<TimeUs>(1, fromSeconds(1.0 / spec_.rate_hz));
  switch (spec_.kind) {
    case EmulatedKind::Vio:
      primary_ = SensorId::StereoCamera;
      uses_imu_ = true;
      break;
    case EmulatedKind::Lio:
      primary_ = SensorId::Lidar;
      uses_imu_ = true;
      break;
    case EmulatedKind::Flow:
      primary_ = SensorId::RangeFinder;
      uses_imu_ = false;
      break;
  }
  queue_.resize(static_cast<std::size_t>(spec_.latency_us / period_us_) + 2);
}

double EmulatedStream::gauss(double sigma) {
  return sigma * normal_(rng_);
}

double EmulatedStream::qualityOf(const EnvironmentConditions& c, double height_m) const {
  const EmulatedFailure& f = spec_.failure;
  if (f.max_height_m > 0.0 && height_m > f.max_height_m) return 0.0;
  const double dust =
      std::clamp((f.dust_opaque - c.dust_density) / (f.dust_opaque - f.dust_clear), 0.0, 1.0);
  return dust * ramp(c.light_scale, f.light_min, f.light_full) *
         ramp(c.texture_scale, f.texture_min, f.texture_full);
}

double EmulatedStream::imuRate(const Environment& env) const {
  return spec_.imu.empty() ? env.sensorRateFactor(SensorId::Imu) : env.imuRateFactor(spec_.imu);
}

bool EmulatedStream::sensorsDeliver(const Environment& env, TimeUs stamp_us) const {
  if (uses_imu_ && imuRate(env) <= 0.0) return false;
  return env.delivers(primary_, stamp_us);
}

bool EmulatedStream::initAllowed(const EmulatedTruth& truth, const EnvironmentConditions& c,
                                 const Environment& env) const {
  const EmulatedReinit& r = spec_.reinit;
  const bool slow = truth.landed || truth.v_world.norm() <= r.max_speed_m_s;
  return slow && c.dust_density <= r.max_dust && c.light_scale >= r.min_light &&
         c.texture_scale >= r.min_texture && quality_ >= spec_.failure.degraded_quality &&
         env.sensorRateFactor(primary_) > 0.0 && (!uses_imu_ || imuRate(env) > 0.0);
}

void EmulatedStream::initialise(const EmulatedTruth& truth) {
  if (initialised_once_) ++reset_counter_;
  initialised_once_ = true;
  status_ = EmulatedStatus::Tracking;
  q_frame_world_ = Eigen::Quaterniond(
      Eigen::AngleAxisd(-estimation::so3::headingOf(truth.q_world_body), Eigen::Vector3d::UnitZ()));
  p_est_.setZero();
  p_true_prev_ = truth.p_world;
  prev_us_ = truth.stamp_us;
  yaw_error_rad_ = 0.0;
  scale_ = 1.0 + gauss(spec_.drift.scale_sigma);
  position_var_m2_ = 0.0;
  yaw_var_rad2_ = 0.0;
  bad_since_us_ = -1;
  init_ok_since_us_ = -1;
  last_delivered_us_ = truth.stamp_us;
}

void EmulatedStream::step(const EmulatedTruth& truth, const EnvironmentConditions& at_vehicle,
                          const Environment& env, std::vector<OdometrySample>& out) {
  const TimeUs now = truth.stamp_us;
  if (stepped_ && now < last_step_us_) {
    throw std::invalid_argument("EmulatedStream::step: time went backwards");
  }
  if (!stepped_) {
    next_measure_us_ = now;
    last_delivered_us_ = now;
    stepped_ = true;
  }
  last_step_us_ = now;
  if (now >= next_measure_us_) {
    measure(truth, at_vehicle, env);
    // Stay on the measurement grid; skip grid points a coarse step jumped over.
    next_measure_us_ += period_us_ * (1 + (now - next_measure_us_) / period_us_);
  }
  while (queue_size_ > 0 && queue_[queue_head_].publish_us <= now) {
    out.push_back(queue_[queue_head_].sample);
    queue_head_ = (queue_head_ + 1) % queue_.size();
    --queue_size_;
  }
}

void EmulatedStream::measure(const EmulatedTruth& truth, const EnvironmentConditions& c,
                             const Environment& env) {
  const TimeUs t = truth.stamp_us;
  quality_ = qualityOf(c, truth.height_above_floor_m);
  const bool delivered = sensorsDeliver(env, t);

  if (status_ == EmulatedStatus::Lost) {
    if (!spec_.reinit.auto_reinit) return;
    status_ = EmulatedStatus::Initializing;
  }
  if (status_ == EmulatedStatus::Initializing) {
    if (!initAllowed(truth, c, env)) {
      init_ok_since_us_ = -1;
      return;
    }
    if (init_ok_since_us_ < 0) init_ok_since_us_ = t;
    if (toSeconds(t - init_ok_since_us_) < spec_.reinit.init_time_s || !delivered) return;
    initialise(truth);
  }

  const EmulatedFailure& f = spec_.failure;
  if (delivered) last_delivered_us_ = t;
  bool lost = toSeconds(t - last_delivered_us_) > f.max_sensor_gap_s;
  if (quality_ < f.lost_quality) {
    if (bad_since_us_ < 0) bad_since_us_ = t;
    lost = lost || toSeconds(t - bad_since_us_) >= f.lost_after_s;
  } else {
    bad_since_us_ = -1;
  }
  if (lost) {
    status_ = EmulatedStatus::Lost;
    bad_since_us_ = -1;
    return;
  }
  status_ = quality_ < f.degraded_quality ? EmulatedStatus::Degraded : EmulatedStatus::Tracking;
  const double degrade =
      quality_ >= 1.0 ? 1.0 : std::pow(std::max(quality_, f.lost_quality), -f.drift_exponent);
  propagate(truth, degrade);
  if (delivered) push(makeSample(truth, std::sqrt(degrade)));
}

void EmulatedStream::propagate(const EmulatedTruth& truth, double degrade) {
  const double dt_s = toSeconds(truth.stamp_us - prev_us_);
  prev_us_ = truth.stamp_us;
  if (spec_.kind == EmulatedKind::Flow || dt_s <= 0.0) return;
  const EmulatedDrift& d = spec_.drift;
  const double sqrt_dt = std::sqrt(dt_s);
  const double sigma_p = d.position_m_per_sqrt_s * degrade;
  const double sigma_yaw = d.yaw_rad_per_sqrt_s * degrade;
  const Eigen::Quaterniond q_est_world =
      Eigen::AngleAxisd(yaw_error_rad_, Eigen::Vector3d::UnitZ()) * q_frame_world_;
  p_est_ += q_est_world * (scale_ * (truth.p_world - p_true_prev_)) +
            Eigen::Vector3d(gauss(sigma_p), gauss(sigma_p), gauss(sigma_p)) * sqrt_dt;
  p_true_prev_ = truth.p_world;
  yaw_error_rad_ += gauss(sigma_yaw) * sqrt_dt;
  // Reported variance: grows at the drift's rate, forgets over the horizon (exact update).
  const double tau = d.covariance_horizon_s;
  const double keep = std::exp(-dt_s / tau);
  position_var_m2_ = sigma_p * sigma_p * tau + (position_var_m2_ - sigma_p * sigma_p * tau) * keep;
  yaw_var_rad2_ =
      sigma_yaw * sigma_yaw * tau + (yaw_var_rad2_ - sigma_yaw * sigma_yaw * tau) * keep;
}

OdometrySample EmulatedStream::makeSample(const EmulatedTruth& truth, double noise_factor) {
  const EmulatedNoise& n = spec_.noise;
  OdometrySample s;
  s.stamp_us = truth.stamp_us;
  s.reset_counter = reset_counter_;
  const Eigen::Vector3d v_body_true = truth.q_world_body.conjugate() * truth.v_world;
  double sigma_v = n.velocity_m_s * noise_factor;
  if (spec_.kind == EmulatedKind::Flow) {
    // Flow measures angles; the range finder turns them into metres, so the noise grows with
    // height.
    sigma_v *= std::max(1.0, truth.height_above_floor_m);
    s.fields = estimation::kBodyVelocity | estimation::kHeight | estimation::kVerticalVelocity;
    const double sigma_h = n.height_m * noise_factor;
    s.height_m = std::max(0.0, truth.height_above_floor_m + gauss(sigma_h));
    s.vz_m_s = truth.v_world.z() + gauss(sigma_v);
    s.metrics.tracked_features = spec_.metrics.nominal_features * quality_;
  } else {
    s.fields = estimation::kPosition | estimation::kAttitude | estimation::kBodyVelocity |
               estimation::kAngularRate;
    const double sigma_p = n.position_m * noise_factor;
    const double sigma_a = n.attitude_rad * noise_factor;
    s.p_world = p_est_ + Eigen::Vector3d(gauss(sigma_p), gauss(sigma_p), gauss(sigma_p));
    const Eigen::Vector3d rot_noise(gauss(sigma_a), gauss(sigma_a), gauss(sigma_a));
    const double angle = rot_noise.norm();
    const Eigen::Quaterniond q_noise =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot_noise / angle))
                    : Eigen::Quaterniond::Identity();
    s.q_world_body = (Eigen::AngleAxisd(yaw_error_rad_, Eigen::Vector3d::UnitZ()) * q_frame_world_ *
                      truth.q_world_body * q_noise)
                         .normalized();
    s.omega_body =
        truth.omega_body + Eigen::Vector3d(gauss(n.angular_rate_rad_s), gauss(n.angular_rate_rad_s),
                                           gauss(n.angular_rate_rad_s));
    s.has_pose_cov = true;
    s.pose_cov.diagonal() << Eigen::Vector3d::Constant(sigma_p * sigma_p + position_var_m2_),
        sigma_a * sigma_a, sigma_a * sigma_a, sigma_a * sigma_a + yaw_var_rad2_;
    if (spec_.kind == EmulatedKind::Vio) {
      const double features = std::max(0.0, std::round(spec_.metrics.nominal_features * quality_ *
                                                       (1.0 + gauss(kFeatureScatter))));
      s.metrics.tracked_features = features;
      s.metrics.inliers = std::round(kInlierShare * features);
    } else {
      const EmulatedMetrics& m = spec_.metrics;
      s.metrics.fitness =
          m.nominal_fitness * (1.0 + (kWorstFitnessFactor - 1.0) * (1.0 - quality_));
      s.metrics.degeneracy = m.nominal_degeneracy + (1.0 - m.nominal_degeneracy) * (1.0 - quality_);
    }
  }
  s.v_body = scale_ * v_body_true + Eigen::Vector3d(gauss(sigma_v), gauss(sigma_v), gauss(sigma_v));
  s.has_v_cov = true;
  s.v_cov = Eigen::Matrix3d::Identity() * (sigma_v * sigma_v);
  return s;
}

void EmulatedStream::push(const OdometrySample& sample) {
  if (queue_size_ == queue_.size()) {  // cannot happen with the sized queue; keep the newest
    queue_head_ = (queue_head_ + 1) % queue_.size();
    --queue_size_;
  }
  Pending& p = queue_[(queue_head_ + queue_size_) % queue_.size()];
  p.publish_us = sample.stamp_us + spec_.latency_us;
  p.sample = sample;
  ++queue_size_;
}

void EmulatedStream::requestReinit(TimeUs /*now_us*/) {
  if (status_ == EmulatedStatus::Initializing) return;
  status_ = EmulatedStatus::Initializing;
  init_ok_since_us_ = -1;
  queue_size_ = 0;
}

}  // namespace hero::sim
