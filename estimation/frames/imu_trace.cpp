#include "estimation/frames/imu_trace.hpp"

#include "estimation/imu/so3.hpp"

namespace hero::estimation {

ImuTrace::ImuTrace(std::size_t capacity, double max_gap_s)
    : entries_(capacity), max_gap_us_(fromSeconds(max_gap_s)) {}

void ImuTrace::add(const ImuSample& s) {
  ImuTraceEntry e;
  e.stamp_us = s.stamp_us;
  e.accel_m_s2 = s.accel_m_s2;
  if (!entries_.empty()) {
    const ImuTraceEntry& last = entries_.back();
    if (s.stamp_us <= last.stamp_us) return;
    if (s.stamp_us - last.stamp_us > max_gap_us_) {
      ++segment_;
    } else {
      // Midpoint rule: the mean of the two readings over the interval.
      const double dt = toSeconds(s.stamp_us - last.stamp_us);
      e.q = (last.q * so3::exp(0.5 * (last_gyro_ + s.gyro_rad_s) * dt)).normalized();
    }
  }
  e.segment = segment_;
  last_gyro_ = s.gyro_rad_s;
  entries_.push(e);
}

std::size_t ImuTrace::firstAtOrAfter(TimeUs t) const {
  std::size_t lo = 0, hi = entries_.size();
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (entries_[mid].stamp_us < t) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

std::optional<ImuTraceEntry> ImuTrace::at(TimeUs t) const {
  const std::size_t k = firstAtOrAfter(t);
  if (k >= entries_.size()) return std::nullopt;
  const ImuTraceEntry& b = entries_[k];
  if (b.stamp_us == t) return b;
  if (k == 0) return std::nullopt;
  const ImuTraceEntry& a = entries_[k - 1];
  if (a.segment != b.segment) return std::nullopt;
  const double s =
      static_cast<double>(t - a.stamp_us) / static_cast<double>(b.stamp_us - a.stamp_us);
  ImuTraceEntry e = a;
  e.stamp_us = t;
  e.q = a.q.slerp(s, b.q);
  return e;
}

std::optional<Eigen::Quaterniond> ImuTrace::increment(TimeUs t0, TimeUs t1) const {
  const auto a = at(t0);
  const auto b = at(t1);
  if (!a || !b || a->segment != b->segment) return std::nullopt;
  return a->q.conjugate() * b->q;
}

}  // namespace hero::estimation
