#pragma once
// Configuration of `hero replay`: recorded odometry streams (TUM files), an optional EuRoC IMU CSV
// and ground truth, the resiliency configuration, and the faults to inject into each stream.
#include <optional>
#include <string>
#include <vector>

#include "apps/replay/derived_recording.hpp"
#include "estimation/recorded/trajectory_file.hpp"
#include "estimation/stream_config.hpp"

namespace hero::replay {

enum class FaultType { Gap, Jump, Drift, Divergence, Freeze, Nan };

const char* toString(FaultType t);

// One injected fault. Times are seconds from the start of the replay (the first sample of any
// stream). `magnitude` is in the fault's unit: jump m, drift m/s, divergence m/s^2 (quadratic
// position error, with a covariance that grows to match); gap, freeze and nan ignore it.
struct FaultSpec {
  FaultType type = FaultType::Gap;
  double start_s = 0.0;
  double duration_s = 0.0;  // jump: the offset stays until the stream restarts; duration unused
  double magnitude = 0.0;
  int axis = 0;  // 0 x, 1 y, 2 z of the stream's world frame (jump, drift, divergence)
};

struct ReplayStreamSpec {
  std::string file;                        // TUM or EuRoC CSV trajectory, absolute after loading
  estimation::TrajectoryReadOptions read;  // `format:` and `time_unit:` (unset: detected)
  std::optional<DerivedRecording> derive;  // re-express the recording before replaying it
  std::vector<FaultSpec> faults;
};

struct ReplayConfig {
  std::string source;  // the configuration file
  estimation::ResiliencyConfig resiliency;
  std::vector<ReplayStreamSpec> streams;    // parallel to resiliency.streams
  std::optional<std::string> ground_truth;  // TUM, absolute after loading
  std::optional<std::string> imu;           // EuRoC IMU CSV, absolute after loading
  double reinit_delay_s = 0.5;              // a replayed stream restarts this long after a request
  double pose_sigma_m = 0.02;  // position sigma attached to streams that report no covariance
  double pose_sigma_rad = 0.01;
};

// Loads the configuration. Relative data paths are resolved against `data_dir` when given (the
// --data-dir option or HERO_DATA_DIR), else against the file's `data_dir:` key (relative to the
// configuration file), else against the configuration file's folder.
ReplayConfig loadReplayConfig(const std::string& path, const std::optional<std::string>& data_dir);

}  // namespace hero::replay
