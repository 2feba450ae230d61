#include "estimation/consensus_anchors.hpp"
#include "estimation/imu/so3.hpp"

#include <algorithm>
#include <cmath>

namespace hero::estimation {
namespace {

double wrap(double a) {
  return std::atan2(std::sin(a), std::cos(a));
}

// The latest time both histories cover, if any.
bool commonTime(const PoseHistory& a, const PoseHistory& b, TimeUs& t) {
  if (a.empty() || b.empty()) return false;
  t = std::min(a.latest().pose.stamp_us, b.latest().pose.stamp_us);
  return a.covers(t) && b.covers(t);
}

// Weighted median of v[0, n) with weights w (the lower one where the cumulative weight reaches half
// exactly, averaged with the next). Insertion sort of an index array: n is the number of streams.
double weightedMedian(const std::vector<double>& v, const std::vector<double>& w,
                      std::vector<std::size_t>& order, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = i;
    for (; j > 0 && v[order[j - 1]] > v[i]; --j) order[j] = order[j - 1];
    order[j] = i;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += w[i];
  double acc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    acc += w[order[i]];
    if (acc >= 0.5 * total) {
      if (acc == 0.5 * total && i + 1 < n) return 0.5 * (v[order[i]] + v[order[i + 1]]);
      return v[order[i]];
    }
  }
  return v[order[n - 1]];
}

}  // namespace

ConsensusAnchors::ConsensusAnchors(std::size_t streams)
    : joined_(streams, false),
      q_out_src_(streams, Eigen::Quaterniond::Identity()),
      p_out_src_(streams, Eigen::Vector3d::Zero()),
      scratch_x_(streams),
      scratch_y_(streams),
      scratch_z_(streams),
      scratch_yaw_(streams),
      scratch_w_(streams),
      scratch_order_(streams) {}

bool ConsensusAnchors::join(int i, const PoseHistory& stream, const PoseHistory& output) {
  TimeUs t = 0;
  if (!commonTime(stream, output, t)) return false;
  const StampedPose src = stream.at(t)->pose;
  const StampedPose out = output.at(t)->pose;
  const auto k = static_cast<std::size_t>(i);
  q_out_src_[k] = Eigen::Quaterniond(Eigen::AngleAxisd(
      wrap(so3::headingOf(out.q) - so3::headingOf(src.q)), Eigen::Vector3d::UnitZ()));
  p_out_src_[k] = out.p - q_out_src_[k] * src.p;
  joined_[k] = true;
  return true;
}

bool ConsensusAnchors::residual(std::span<const PoseHistory* const> streams,
                                const PoseHistory& output, std::size_t min_jurors,
                                std::span<const double> disagreement, Eigen::Vector3d& dp,
                                double& dyaw) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < joined_.size(); ++k) {
    TimeUs t = 0;
    if (!joined_[k] || streams[k] == nullptr || !commonTime(*streams[k], output, t)) continue;
    const StampedPose src = streams[k]->at(t)->pose;
    const StampedPose out = output.at(t)->pose;
    const Eigen::Vector3d r = p_out_src_[k] + q_out_src_[k] * src.p - out.p;
    scratch_x_[n] = r.x();
    scratch_y_[n] = r.y();
    scratch_z_[n] = r.z();
    scratch_yaw_[n] = wrap(so3::headingOf(q_out_src_[k] * src.q) - so3::headingOf(out.q));
    scratch_w_[n] = 1.0 / (1.0 + std::max(0.0, disagreement[k]));
    ++n;
  }
  if (n < std::max<std::size_t>(min_jurors, 1)) return false;
  dp = Eigen::Vector3d(weightedMedian(scratch_x_, scratch_w_, scratch_order_, n),
                       weightedMedian(scratch_y_, scratch_w_, scratch_order_, n),
                       weightedMedian(scratch_z_, scratch_w_, scratch_order_, n));
  dyaw = weightedMedian(scratch_yaw_, scratch_w_, scratch_order_, n);
  return true;
}

}  // namespace hero::estimation
