#pragma once
// Runs the resiliency logic over recorded streams in time order, exactly as it runs onboard (one
// addOdometry/addImu then update per message), and evaluates the result against ground truth.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/replay/replay_config.hpp"
#include "apps/stop_request.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/recorded/trajectory_file.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "estimation/stamped_pose.hpp"

namespace hero::replay {

struct ReplayInputs {
  std::vector<std::vector<estimation::StampedPose>> streams;  // parallel to the configured streams
  // What each stream's file held before a `derive:` re-expressed it (its ATE is the stream's).
  std::vector<std::vector<estimation::StampedPose>> recordings;
  std::vector<std::string> derived_text;  // the derived file, "" for a stream without derive
  std::vector<estimation::TrajectoryFile> files;  // format, unit, duplicates of what was replayed
  std::vector<estimation::ImuSample> imu;
  std::vector<estimation::StampedPose> ground_truth;
};

// Reads every file the configuration names; errors name the file and line.
ReplayInputs loadReplayInputs(const ReplayConfig& config);

struct StreamFigures {
  std::string name;
  std::optional<double> ate_rmse_m;  // of the recording itself, before faults
  // The same over the time the output spans (what the output is compared with).
  std::optional<double> ate_over_output_m;
  double healthy_fraction = 0.0;  // of the time from its first to its last sample
  std::size_t samples = 0;
  std::size_t delivered = 0;
  std::uint32_t resets = 0;
  std::uint32_t reinit_requests = 0;
  std::string final_state;
  double selected_s = 0.0;  // time it fed the output
  // What was replayed: its file's format and unit, and the duplicated stamps dropped.
  std::string format;
  std::string time_unit;
  std::size_t duplicates_dropped = 0;
  // What the frame checks found (estimation/frames/frame_monitor.hpp).
  std::string body_frame;   // unverified, verified, rotated
  std::string world_frame;  // unverified, aligned, levelled, unreconcilable
  double tilt_deg = 0.0;
  double body_rotation_deg = 0.0;  // the rotation it was found to publish, when rotated
};

struct Detection {
  std::string stream;
  FaultSpec fault;
  std::optional<TimeUs> first_affected_us;  // the first sample the fault altered or dropped
  std::optional<TimeUs> detected_us;        // the first failed check on that stream after it
  std::string check;                        // which check caught it
  std::optional<double> latency_s() const {
    if (!first_affected_us || !detected_us) return std::nullopt;
    return toSeconds(*detected_us - *first_affected_us);
  }
};

struct ReplayResult {
  TimeUs start_us = 0;
  TimeUs end_us = 0;
  std::vector<estimation::StampedPose> output;
  std::vector<estimation::ResiliencyEvent> events;
  std::vector<estimation::ReinitRequest> requests;
  std::vector<StreamFigures> streams;
  std::vector<Detection> detections;
  std::optional<double> output_ate_rmse_m;
  // At the output steps that followed a switch or a restart of the selected stream: the output's
  // displacement minus the motion of that step as the newly followed stream measured it (mapped
  // into the output frame); where the stream has no earlier pose in its frame (a restart), minus
  // the ground-truth motion. This is the discontinuity HeRO itself puts into the output.
  double max_switch_jump_m = 0.0;
  // Output displacement minus ground-truth displacement: the largest at those steps, and the 99th
  // percentile over all other steps (the streams' own step noise, for comparison).
  double max_switch_step_error_vs_gt_m = 0.0;
  double step_error_p99_m = 0.0;
  std::size_t anchor_steps = 0;
  int switches = 0;  // changes of the selected stream (not the first selection)
  int reinit_requests = 0;
  // The stream selected longest. The followed streams' error: at each output pose, the error of the
  // recording of the stream selected then, each aligned as for its own ATE over the output's span
  // (what the selection alone would have given, before anchoring and consensus). The median of
  // the streams' ATEs over that span. The output should be no worse than either.
  int followed_stream = -1;
  std::optional<double> followed_ate_rmse_m;
  std::optional<double> median_stream_ate_rmse_m;
  // Non-zero: stopped early by this request (the signal number from hero's commands).
  int stop_request = 0;
};

// `progress(fraction)` is called now and then with the share of messages processed. A non-zero
// *stop (polled at every message) ends the replay early; the result covers what was replayed and
// holds the value in stop_request.
ReplayResult runReplay(const ReplayConfig& config, const ReplayInputs& inputs,
                       const std::function<void(double)>& progress = {},
                       const StopFlag* stop = nullptr);

}  // namespace hero::replay
