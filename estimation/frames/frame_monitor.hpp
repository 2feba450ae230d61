#pragma once
// Checks and repairs the frames of every stream, so that what reaches the rest of the logic
// describes the body (= IMU frame) in a gravity-aligned world:
//  - Body. A stream's angular rate is compared with the IMU's gyro (or, without an IMU, with the
//    other streams': the frame most of them share, ties to the best-ranked, is the body). A stream
//    that moves as if its frame were rotated by a constant rotation (it publishes a camera's pose
//    and declared no sensor_to_body, or a wrong one) is named in an event, compared through that
//    rotation from then on, and never becomes the output.
//  - World. Its world tilt is measured against gravity over `level_window_s` (the accelerometer, or
//    the attitudes of gravity-aligned peers); a tilted world is levelled (an event reports the tilt
//    found); one whose attitude cannot be reconciled with gravity over three windows is failed.
//    A stream's world is checked again after every restart (a new origin).
// A stream may feed the output only when its world is verified (or, with nothing to verify it
// against, declared gravity_aligned) and its body frame was not found rotated.
// Pure of clocks and I/O; fixed-size state allocated at construction (events allocate when they
// happen). Not thread-safe.
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "estimation/check_result.hpp"
#include "estimation/event_log.hpp"
#include "estimation/frames/imu_trace.hpp"
#include "estimation/frames/rotation_alignment.hpp"
#include "estimation/odometry_sample.hpp"
#include "estimation/pose_history.hpp"
#include "estimation/stream_config.hpp"

namespace hero::estimation {

enum class BodyFrameCheck : std::uint8_t { Unverified, Verified, Rotated };
enum class WorldFrameCheck : std::uint8_t { Unverified, Aligned, Levelled, Unreconcilable };

// "unverified", "verified", "rotated"; "unverified", "aligned", "levelled", "unreconcilable".
const char* toString(BodyFrameCheck c);
const char* toString(WorldFrameCheck c);

struct StreamFrame {
  BodyFrameCheck body = BodyFrameCheck::Unverified;
  WorldFrameCheck world = WorldFrameCheck::Unverified;
  // Applied to every sample after sensor_to_body: q <- q_level * q * q_body_fix, p <- q_level * p.
  Eigen::Quaterniond q_body_fix = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_level = Eigen::Quaterniond::Identity();
  double tilt_rad = 0.0;  // the tilt found (0 until measured)
  // Tilted beyond max_tilt_rad with nothing yet to tell a tilted world from another sensor's pose.
  bool ambiguous = false;
};

// A correction that changed: the caller re-expresses the stream's stored poses with it
// (PoseHistory::reexpress) and treats the stream's frame as new for anchoring.
struct FrameChange {
  int stream = -1;
  Eigen::Quaterniond q_world = Eigen::Quaterniond::Identity();  // p <- q p, q <- q q
  Eigen::Quaterniond q_body = Eigen::Quaterniond::Identity();   // q <- q q_body
};

class FrameMonitor {
 public:
  FrameMonitor(const ResiliencyConfig& config, double history_span_s);

  void addImu(const ImuSample& s) {
    if (imu_enabled_) imu_.add(s);
  }
  // The stream restarted at a new origin (or sent its first sample): its world is unknown again.
  void restarted(int stream);
  // Brings a sample (already in the body frame of its declared sensor_to_body) into the frames
  // the logic uses.
  void correct(int stream, OdometrySample& sample) const;

  // One round, at the consistency cadence. `histories[i]` is nullptr for a stream that must not
  // take part. Changed corrections go to `changes` (returns how many, at most one per stream);
  // a stream whose attitude cannot be reconciled with gravity gets a failed `failures[i]`.
  std::size_t evaluate(TimeUs now_us, std::span<const PoseHistory* const> histories, bool imu_ok,
                       EventLog& log, std::span<FrameChange> changes,
                       std::span<CheckResult> failures);

  const StreamFrame& frame(int stream) const { return frames_[static_cast<std::size_t>(stream)]; }
  // May feed the output (and sit on the consensus jury).
  bool eligible(int stream) const;
  // Its body frame is known (declared, verified, or rotated and corrected): increments that differ
  // from a peer's by a rotation are a disagreement, not a frame mismatch still to be named.
  bool bodyKnown(int stream) const;

 private:
  struct Pair {
    RotationAlignment rotation;
    enum class Relation : std::uint8_t { Unknown, Same, Rotated } relation = Relation::Unknown;
    Eigen::Quaterniond q_a_b = Eigen::Quaterniond::Identity();
  };
  Pair& pair(std::size_t a, std::size_t b);  // a < b; participant n is the IMU
  void updateBodies(TimeUs now_us, EventLog& log, std::span<FrameChange> changes,
                    std::size_t& changed, std::span<const PoseHistory* const> histories);
  void nameRotated(std::size_t k, const Eigen::Quaterniond& q_body_stream, const char* reference,
                   TimeUs now_us, EventLog& log, std::span<FrameChange> changes,
                   std::size_t& changed);
  void checkWorld(std::size_t k, TimeUs now_us, std::span<const PoseHistory* const> histories,
                  EventLog& log, std::span<FrameChange> changes, std::size_t& changed,
                  std::span<CheckResult> failures);
  void addChange(std::span<FrameChange> changes, std::size_t& changed, int stream,
                 const Eigen::Quaterniond& q_world, const Eigen::Quaterniond& q_body);

  const ResiliencyConfig& cfg_;
  FrameSettings s_;
  std::size_t n_;
  bool imu_enabled_;
  bool imu_ok_ = false;
  ImuTrace imu_;
  TimeUs window_us_;
  std::vector<StreamFrame> frames_;
  std::vector<TimeUs> level_start_us_;  // start of the current levelling window, -1 none yet
  std::vector<int> bad_windows_;
  std::vector<Pair> pairs_;             // upper triangle over n + 1 participants
  std::vector<Eigen::Vector3d> omega_;  // this round's angular rates, participant n the gyro
  std::vector<bool> has_omega_;
  std::vector<const PoseHistory*> voters_;
  std::vector<int> component_;
  int rounds_ = 0;
};

}  // namespace hero::estimation
