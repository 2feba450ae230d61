#pragma once
// The recent IMU readings with the gyro integrated into an attitude (of the body, in an arbitrary
// frame fixed at the start of a segment): the body's own rotation increments and specific forces,
// to check streams' frames against. A gap longer than `max_gap_s` starts a new segment (the
// integration cannot bridge it); increments across segments are refused. Gyro bias is not
// removed: over the few seconds compared it adds about bias x seconds of error (ADIS16448:
// < 0.01 rad/s). Capacity fixed at construction; no allocation after it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "estimation/imu_sample.hpp"
#include "estimation/ring_buffer.hpp"

namespace hero::estimation {

struct ImuTraceEntry {
  TimeUs stamp_us = 0;
  std::uint32_t segment = 0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // integrated gyro
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();   // specific force, body frame
};

class ImuTrace {
 public:
  ImuTrace(std::size_t capacity, double max_gap_s);

  // Readings must come in stamp order; an older or equal stamp is ignored.
  void add(const ImuSample& s);

  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  const ImuTraceEntry& operator[](std::size_t i) const { return entries_[i]; }
  // The body's rotation from t0 to t1 in its frame at t0, when both lie in one segment.
  std::optional<Eigen::Quaterniond> increment(TimeUs t0, TimeUs t1) const;
  // Index of the first entry at or after t (size() when none).
  std::size_t firstAtOrAfter(TimeUs t) const;

 private:
  std::optional<ImuTraceEntry> at(TimeUs t) const;

  RingBuffer<ImuTraceEntry> entries_;
  TimeUs max_gap_us_;
  std::uint32_t segment_ = 0;
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
};

}  // namespace hero::estimation
