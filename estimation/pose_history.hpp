#pragma once
// The recent poses of one stream in its current frame (cleared when the stream restarts at a new
// origin), with the position-covariance block when the stream reports one. Used to compare streams
// over a common window and to anchor the output when the selected stream changes.
#include <Eigen/Core>
#include <limits>
#include <optional>

#include "estimation/ring_buffer.hpp"
#include "estimation/stamped_pose.hpp"

namespace hero::estimation {

struct HistoryEntry {
  StampedPose pose;
  Eigen::Matrix3d position_cov = Eigen::Matrix3d::Zero();
  bool has_cov = false;
};

class PoseHistory {
 public:
  explicit PoseHistory(std::size_t capacity) : entries_(capacity) {}

  void push(const HistoryEntry& e) { entries_.push(e); }
  void clear() { entries_.clear(); }
  bool empty() const { return entries_.empty(); }
  std::size_t size() const { return entries_.size(); }
  const HistoryEntry& latest() const { return entries_.back(); }
  const HistoryEntry& oldest() const { return entries_.front(); }
  bool covers(TimeUs t) const {
    return !empty() && oldest().pose.stamp_us <= t && t <= latest().pose.stamp_us;
  }

  // Re-expresses every stored pose after a change of the stream's frames: p <- q_world p,
  // q <- q_world q q_body, the position covariance rotated with the world.
  void reexpress(const Eigen::Quaterniond& q_world, const Eigen::Quaterniond& q_body) {
    const Eigen::Matrix3d r = q_world.toRotationMatrix();
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      HistoryEntry& e = entries_[i];
      e.pose.p = q_world * e.pose.p;
      e.pose.q = (q_world * e.pose.q * q_body).normalized();
      e.position_cov = r * e.position_cov * r.transpose();
    }
  }

  // Pose (and covariance, linearly interpolated) at t, or nothing when t is outside the history
  // or falls in a hole between samples more than `max_bracket_us` apart (interpolating across a
  // hole guesses the motion in it).
  std::optional<HistoryEntry> at(TimeUs t,
                                 TimeUs max_bracket_us = std::numeric_limits<TimeUs>::max()) const {
    if (!covers(t)) return std::nullopt;
    std::size_t lo = 0, hi = entries_.size() - 1;  // entries_[lo] <= t <= entries_[hi]
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (entries_[mid].pose.stamp_us <= t) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const HistoryEntry& a = entries_[lo];
    const HistoryEntry& b = entries_[hi];
    if (b.pose.stamp_us - a.pose.stamp_us > max_bracket_us && a.pose.stamp_us != t &&
        b.pose.stamp_us != t)
      return std::nullopt;
    HistoryEntry out;
    out.pose = interpolatePose(a.pose, b.pose, t);
    out.has_cov = a.has_cov && b.has_cov;
    if (out.has_cov) {
      const double span = static_cast<double>(b.pose.stamp_us - a.pose.stamp_us);
      const double s = span > 0 ? static_cast<double>(t - a.pose.stamp_us) / span : 0.0;
      out.position_cov = (1.0 - s) * a.position_cov + s * b.position_cov;
    }
    return out;
  }

 private:
  RingBuffer<HistoryEntry> entries_;
};

}  // namespace hero::estimation
