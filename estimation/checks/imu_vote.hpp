#pragma once
// HeRO's vote over redundant IMUs (docs/resiliency_logic.md, "IMU vote"). Real vehicles carry two
// or three IMUs; HeRO integrates one at a time — the selected one — and keeps the others checked:
//
// - each IMU has its own ImuHealth (rate and gaps, non-finite readings, saturation, time going
//   backwards); an IMU that fails it is left;
// - with three or more healthy IMUs, one whose low-passed readings (fast_time_constant_s) leave
//   the per-axis median of all of them by more than vote_gyro_rad_s or vote_accel_m_s2 for
//   vote_hold_s is voted out (a stuck, biased or vibrating sensor that its own checks pass); it
//   comes back after agreeing for 4 x vote_hold_s. Two IMUs that disagree cannot tell which one is
//   wrong: that is reported once, and HeRO keeps the one it uses;
// - the bias difference of every pair of good IMUs is estimated all the time (a running mean of
//   the difference of their readings, offset_time_constant_s; frozen while either of them leaves
//   the others, so a drifting IMU's drift is not taken for its bias); when HeRO has to leave the
//   selected IMU it takes the first good one in list order, and the IMU filter's biases move by
//   that pair's difference, so the switch does not kick the attitude or the velocity.
//
// With one IMU this is exactly ImuHealth: the IMU is always the selected one and its readings go
// to the filter whenever they pass. Allocation-free after construction except for events.
#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

#include "estimation/checks/imu_health.hpp"
#include "estimation/event_log.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/stream_config.hpp"

namespace hero::estimation {

class ImuVote {
 public:
  static constexpr double kFastTimeConstantS = 0.05;

  explicit ImuVote(const ImuThresholds& t);

  std::size_t size() const { return sources_.size(); }
  const std::string& name(int source) const {
    return sources_[static_cast<std::size_t>(source)].name;
  }

  // Checks one reading of `source` (an index into ImuThresholds::sources). True when the reading
  // passed its IMU's checks and that IMU is the selected one: the caller integrates it.
  bool addSample(int source, const ImuSample& s);

  // What changed at an evaluate(): the selected IMU, and how far its biases are from the last
  // one's (new minus old; known once the pair was watched for offset_time_constant_s together).
  struct Change {
    bool changed = false;
    int from = -1, to = -1;
    bool offset_known = false;
    Eigen::Vector3d gyro_delta_rad_s = Eigen::Vector3d::Zero();
    Eigen::Vector3d accel_delta_m_s2 = Eigen::Vector3d::Zero();
  };
  // Advances to now_us: each IMU's health, the vote, the pair offsets, the selection. Health
  // changes, votes and switches go to the log (kind ImuHealth with the IMU's name; ImuSwitch).
  Change evaluate(TimeUs now_us, EventLog& log);

  // An IMU is selected and good.
  bool ok() const { return ok_; }
  int selected() const { return selected_; }
  // A source's health as the last evaluate() saw it (its checks and the vote).
  bool good(int source) const { return sources_[static_cast<std::size_t>(source)].good; }

 private:
  struct Source {
    std::string name;
    ImuHealth health;
    bool seen = false;
    bool good = false;      // checks pass and not voted out, at the last evaluate
    bool reported = false;  // its health was reported as good (events)
    bool voted_out = false;
    TimeUs off_since_us = -1;    // leaving the median since
    TimeUs agree_since_us = -1;  // agreeing again since (while voted out)
    TimeUs last_us = -1;         // last reading that passed
    bool has_fast = false;
    Eigen::Vector3d fast_gyro = Eigen::Vector3d::Zero();
    Eigen::Vector3d fast_accel = Eigen::Vector3d::Zero();
  };
  struct PairOffset {
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();  // reading of j minus reading of k
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();
    double watched_s = 0.0;
  };

  bool fresh(const Source& s, TimeUs now_us) const;
  void vote(TimeUs now_us, EventLog& log);
  PairOffset& pair(std::size_t j, std::size_t k) { return offsets_[j * kMaxImuSources + k]; }

  ImuThresholds t_;
  std::vector<Source> sources_;
  std::array<PairOffset, kMaxImuSources * kMaxImuSources> offsets_{};
  int selected_ = 0;
  bool ok_ = false;
  bool disagreement_reported_ = false;
  bool has_last_eval_ = false;
  TimeUs last_eval_us_ = 0;
  double sample_period_s_ = 0.005;
};

}  // namespace hero::estimation
