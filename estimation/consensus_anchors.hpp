#pragma once
// The streams as a jury over the output. Each Healthy pose stream is anchored into the output frame
// when it becomes Healthy (its pose then is mapped onto the output then, heading and position only,
// the frames being gravity-aligned); from then on it predicts where the output should be. The
// median of those predictions, against the output, is a residual the transform manager removes at
// a bounded rate. The output keeps the selected stream's smooth motion, while its slow drift is
// pulled towards the consensus of all trusted streams — and a stream that fails, or is replaced,
// leaves behind no more error than the jury tolerates.
#include <span>
#include <vector>

#include "estimation/pose_history.hpp"

namespace hero::estimation {

class ConsensusAnchors {
 public:
  explicit ConsensusAnchors(std::size_t streams);

  bool joined(int i) const { return joined_[static_cast<std::size_t>(i)]; }
  // Anchors stream i so that its pose at a common time maps onto the output's. False when the two
  // histories have no common time yet.
  bool join(int i, const PoseHistory& stream, const PoseHistory& output);
  void leave(int i) { joined_[static_cast<std::size_t>(i)] = false; }

  // Weighted median over the joined streams (at least `min_jurors`) of where they put the output
  // minus where it is, at each stream's latest common time: position (m, output frame) and heading
  // (rad). Juror k weighs 1 / (1 + disagreement[k]), its low-passed median squared distance to its
  // peers in the consistency check, so that the streams that agree best carry the verdict.
  // False when too few streams can take part. Does not allocate.
  bool residual(std::span<const PoseHistory* const> streams, const PoseHistory& output,
                std::size_t min_jurors, std::span<const double> disagreement, Eigen::Vector3d& dp,
                double& dyaw);

 private:
  std::vector<bool> joined_;
  std::vector<Eigen::Quaterniond> q_out_src_;
  std::vector<Eigen::Vector3d> p_out_src_;
  std::vector<double> scratch_x_, scratch_y_, scratch_z_, scratch_yaw_, scratch_w_;
  std::vector<std::size_t> scratch_order_;
};

}  // namespace hero::estimation
