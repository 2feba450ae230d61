#pragma once
// Agreement between streams. Streams live in their own frames, so what is compared is each stream's
// motion over a common window [t1 - window, t1], expressed in its body frame at the window start
// (frame-independent). Each pair is gated with a chi-square test on the Mahalanobis distance of the
// translation and rotation differences; increment covariance is the stream's own covariance growth
// over the window when it reports one, plus its configured increment noise (a floor plus a share of
// the distance travelled).
// With three or more streams a vote isolates the outlier: a stream that disagrees with a strict
// majority of the others fails. With two streams a disagreement is only detected.
// Frames before votes: while one of a pair has a body frame not yet known
// (frames/frame_monitor.hpp), a disagreement the pair's frames could explain — rotations of equal
// angle about different axes, translations of equal length — is not a vote against either: the
// frame monitor names it.
#include <span>
#include <vector>

#include "estimation/check_result.hpp"
#include "estimation/pose_history.hpp"
#include "estimation/stream_config.hpp"

namespace hero::estimation {

struct ConsistencyVerdict {
  bool judged = false;  // the stream took part (it had an increment and at least one peer)
  CheckResult result;
  double median_d2 = 0.0;  // median squared distance to its peers: how well it agrees in general
  // It agreed with its peers this round (false for both of two disagreeing streams, which still
  // pass: nothing says which one is wrong, but neither can be vouched for).
  bool agrees = false;
  // Not judged: every peer it was compared with may simply be in another frame (the frame monitor
  // names that); nothing contradicts it.
  bool frames_differ = false;
};

class ConsistencyCheck {
 public:
  // `max_bracket_s[i]`: stream i's pose is not interpolated between samples further apart than
  // this (empty: no limit); a window end in such a hole leaves the stream out of that round.
  ConsistencyCheck(const ConsistencySettings& settings, const std::vector<ConsistencyNoise>& noise,
                   const std::vector<double>& max_bracket_s = {});

  // True when a comparison is due at `now_us` (every `period_s`).
  bool due(TimeUs now_us) const { return !ran_ || now_us - last_run_us_ >= period_us_; }

  // `histories[i]` is nullptr for a stream that must not take part (Failed, Reinitializing).
  // `body_known[i]` (empty: all known) says whether stream i's body frame is known. Fills `out`
  // (one per stream). Returns true when two streams disagree and no vote could tell which one is
  // wrong.
  bool evaluate(TimeUs now_us, std::span<const PoseHistory* const> histories,
                std::span<ConsistencyVerdict> out, std::span<const char> body_known = {});

  double gate() const { return gate_; }
  // At the last evaluation, some pair of stream i's was left out because their frames may differ.
  bool frameSuspect(std::size_t i) const { return suspect_any_[i] != 0; }

 private:
  struct Increment {
    bool valid = false;
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
    Eigen::Matrix3d cov_p = Eigen::Matrix3d::Zero();
    double var_rot = 0.0;
  };

  ConsistencySettings s_;
  std::vector<ConsistencyNoise> noise_;
  std::vector<TimeUs> max_bracket_us_;
  double gate_;
  double gate1_;  // the same probability, one degree of freedom
  TimeUs window_us_;
  TimeUs period_us_;
  bool ran_ = false;
  TimeUs last_run_us_ = 0;
  std::vector<Increment> inc_;
  std::vector<int> disagreements_;
  std::vector<int> frame_skips_;  // pairs left out this round because their frames may differ
  std::vector<int> peers_;
  std::vector<double> worst_d2_;
  std::vector<double> pair_d2_;      // n x n, row i = distances of stream i to its peers
  std::vector<char> frame_suspect_;  // n x n upper triangle: the pair's frames may differ
  std::vector<char> suspect_any_;    // per stream: one of its pairs is frame-suspect
  std::vector<double> row_;          // scratch for the median
};

}  // namespace hero::estimation
