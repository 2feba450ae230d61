#include "estimation/lcm_edge/lcm_conversions.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace hero::estimation {
namespace {

void toArray(const Eigen::Vector3d& v, double (&a)[3]) {
  for (int i = 0; i < 3; ++i) a[i] = v[i];
}

Eigen::Vector3d vectorFrom(const double (&a)[3]) {
  return {a[0], a[1], a[2]};
}

// The wire order is w x y z, as in hero_lcm; Eigen stores x y z w.
void toArray(const Eigen::Quaterniond& q, double (&a)[4]) {
  a[0] = q.w();
  a[1] = q.x();
  a[2] = q.y();
  a[3] = q.z();
}

Eigen::Quaterniond quaternionFrom(const double (&a)[4]) {
  return Eigen::Quaterniond(a[0], a[1], a[2], a[3]);
}

// Row-major on the wire, whatever Eigen's storage order.
template <int N>
void toRowMajor(const Eigen::Matrix<double, N, N>& m, double (&a)[N * N]) {
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) a[r * N + c] = m(r, c);
}

template <int N>
void fromRowMajor(const double (&a)[N * N], bool present, Eigen::Matrix<double, N, N>& m) {
  if (!present) {
    m.setZero();
    return;
  }
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) m(r, c) = a[r * N + c];
}

std::int8_t wireState(StreamState s) {
  return static_cast<std::int8_t>(s);
}

StreamState stateFrom(std::int8_t v) {
  return static_cast<StreamState>(static_cast<std::uint8_t>(v));
}

}  // namespace

void toLcm(const OdometrySample& in, hero_lcm::odometry_t& out) {
  out.utime = in.stamp_us;
  out.fields = static_cast<std::int8_t>(in.fields);
  toArray(in.p_world, out.position);
  toArray(in.q_world_body, out.orientation);
  toArray(in.v_body, out.velocity_body);
  toArray(in.omega_body, out.angular_velocity_body);
  out.height_m = in.height_m;
  out.vertical_velocity_m_s = in.vz_m_s;
  out.has_pose_covariance = in.has_pose_cov;
  toRowMajor<6>(in.pose_cov, out.pose_covariance);
  out.has_velocity_covariance = in.has_v_cov;
  toRowMajor<3>(in.v_cov, out.velocity_covariance);
  out.reset_counter = in.reset_counter;
  out.tracked_features = in.metrics.tracked_features;
  out.inliers = in.metrics.inliers;
  out.fitness = in.metrics.fitness;
  out.degeneracy = in.metrics.degeneracy;
}

void fromLcm(const hero_lcm::odometry_t& in, OdometrySample& out) {
  out.stamp_us = in.utime;
  out.fields = static_cast<FieldMask>(in.fields);
  out.p_world = vectorFrom(in.position);
  out.q_world_body = quaternionFrom(in.orientation);
  out.v_body = vectorFrom(in.velocity_body);
  out.omega_body = vectorFrom(in.angular_velocity_body);
  out.height_m = in.height_m;
  out.vz_m_s = in.vertical_velocity_m_s;
  out.has_pose_cov = in.has_pose_covariance;
  fromRowMajor<6>(in.pose_covariance, in.has_pose_covariance, out.pose_cov);
  out.has_v_cov = in.has_velocity_covariance;
  fromRowMajor<3>(in.velocity_covariance, in.has_velocity_covariance, out.v_cov);
  // The contract's range is that of uint32; anything outside it is a publisher bug that the
  // logic then sees as a reset.
  out.reset_counter = static_cast<std::uint32_t>(in.reset_counter);
  out.metrics.tracked_features = in.tracked_features;
  out.metrics.inliers = in.inliers;
  out.metrics.fitness = in.fitness;
  out.metrics.degeneracy = in.degeneracy;
}

void toLcm(const ImuSample& in, hero_lcm::imu_t& out) {
  out.utime = in.stamp_us;
  toArray(in.gyro_rad_s, out.gyro);
  toArray(in.accel_m_s2, out.accel);
}

void fromLcm(const hero_lcm::imu_t& in, ImuSample& out) {
  out.stamp_us = in.utime;
  out.gyro_rad_s = vectorFrom(in.gyro);
  out.accel_m_s2 = vectorFrom(in.accel);
}

void toLcm(const QualityVector& in, hero_lcm::quality_t& out) {
  out.p = in.p;
  out.gpz = in.gpz;
  out.vxy = in.vxy;
  out.vz = in.vz;
  out.att = in.att;
}

void fromLcm(const hero_lcm::quality_t& in, QualityVector& out) {
  out.p = in.p;
  out.gpz = in.gpz;
  out.vxy = in.vxy;
  out.vz = in.vz;
  out.att = in.att;
}

void toLcm(const HeroState& in, std::span<const std::string> stream_names,
           hero_lcm::hero_state_t& out) {
  static const std::string kNone;
  const auto nameOf = [&](int i) -> const std::string& {
    return i >= 0 && static_cast<std::size_t>(i) < stream_names.size()
               ? stream_names[static_cast<std::size_t>(i)]
               : kNone;
  };
  out.utime = in.stamp_us;
  out.valid = in.valid;
  toArray(in.p_world, out.position);
  toArray(in.q_world_body, out.orientation);
  toArray(in.v_body, out.velocity_body);
  toArray(in.omega_body, out.angular_velocity_body);
  toArray(in.a_body, out.acceleration_body);
  toArray(in.alpha_body, out.angular_acceleration_body);
  out.height_m = in.height_m;
  toLcm(in.quality, out.quality);
  out.selected = nameOf(in.selected);
  out.frame_breaks = in.frame_breaks;
  // The generated encoder trusts num_streams to match the array, so both come from one size.
  out.streams.resize(in.streams.size());
  out.num_streams = static_cast<std::int32_t>(out.streams.size());
  for (std::size_t i = 0; i < in.streams.size(); ++i) {
    const StreamStatus& s = in.streams[i];
    hero_lcm::stream_status_t& o = out.streams[i];
    o.name = nameOf(static_cast<int>(i));
    o.state = wireState(s.state);
    o.reinit_attempts = static_cast<std::int32_t>(s.reinit_attempts);
    o.gave_up = s.gave_up;
    o.last_reset_counter = s.last_reset_counter;
  }
}

void fromLcm(const hero_lcm::hero_state_t& in, HeroState& out,
             std::vector<std::string>& stream_names) {
  out.stamp_us = in.utime;
  out.valid = in.valid;
  out.p_world = vectorFrom(in.position);
  out.q_world_body = quaternionFrom(in.orientation);
  out.v_body = vectorFrom(in.velocity_body);
  out.omega_body = vectorFrom(in.angular_velocity_body);
  out.a_body = vectorFrom(in.acceleration_body);
  out.alpha_body = vectorFrom(in.angular_acceleration_body);
  out.height_m = in.height_m;
  fromLcm(in.quality, out.quality);
  out.frame_breaks = static_cast<std::uint32_t>(std::max<std::int64_t>(in.frame_breaks, 0));
  const std::size_t count =
      std::min(static_cast<std::size_t>(std::max(in.num_streams, 0)), in.streams.size());
  out.streams.resize(count);
  stream_names.resize(count);
  out.selected = -1;
  for (std::size_t i = 0; i < count; ++i) {
    const hero_lcm::stream_status_t& s = in.streams[i];
    StreamStatus& o = out.streams[i];
    o.state = stateFrom(s.state);
    o.reinit_attempts = static_cast<std::uint32_t>(s.reinit_attempts);
    o.gave_up = s.gave_up;
    o.last_reset_counter = static_cast<std::uint32_t>(s.last_reset_counter);
    stream_names[i] = s.name;
    if (out.selected < 0 && !in.selected.empty() && s.name == in.selected)
      out.selected = static_cast<int>(i);
  }
}

void toLcm(const ReinitRequest& in, hero_lcm::reinit_request_t& out) {
  out.utime = in.stamp_us;
  out.stream = in.stream;
  out.attempt = static_cast<std::int32_t>(in.attempt);
  out.reason = in.reason;
}

void fromLcm(const hero_lcm::reinit_request_t& in, ReinitRequest& out) {
  out.stamp_us = in.utime;
  out.stream = in.stream;
  out.attempt = static_cast<std::uint32_t>(in.attempt);
  out.reason = in.reason;
}

void toLcm(const ResiliencyEvent& in, hero_lcm::resiliency_event_t& out) {
  out.utime = in.stamp_us;
  out.kind = static_cast<std::int8_t>(in.kind);
  out.stream = in.stream;
  out.from_state = wireState(in.from);
  out.to_state = wireState(in.to);
  out.reason = in.reason;
}

void fromLcm(const hero_lcm::resiliency_event_t& in, ResiliencyEvent& out) {
  out.stamp_us = in.utime;
  out.kind = static_cast<EventKind>(static_cast<std::uint8_t>(in.kind));
  out.stream = in.stream;
  out.from = stateFrom(in.from_state);
  out.to = stateFrom(in.to_state);
  out.reason = in.reason;
}

}  // namespace hero::estimation
