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

double median(std::vector<double>& v, std::size_t n) {
  const auto mid = v.begin() + static_cast<long>(n / 2);
  std::nth_element(v.begin(), mid, v.begin() + static_cast<long>(n));
  if (n % 2 == 1) return *mid;
  const double upper = *mid;
  return 0.5 * (upper + *std::max_element(v.begin(), mid));
}

}  // namespace

ConsensusAnchors::ConsensusAnchors(std::size_t streams)
    : joined_(streams, false),
      q_out_src_(streams, Eigen::Quaterniond::Identity()),
      p_out_src_(streams, Eigen::Vector3d::Zero()),
      scratch_x_(streams),
      scratch_y_(streams),
      scratch_z_(streams),
      scratch_yaw_(streams) {}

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
                                Eigen::Vector3d& dp, double& dyaw) {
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
    ++n;
  }
  if (n < std::max<std::size_t>(min_jurors, 1)) return false;
  dp = Eigen::Vector3d(median(scratch_x_, n), median(scratch_y_, n), median(scratch_z_, n));
  dyaw = median(scratch_yaw_, n);
  return true;
}

}  // namespace hero::estimation
