#pragma once
// Configuration of the resiliency logic and of each supervised stream, loaded from YAML.
// Every threshold has a default that suits a 10-30 Hz VIO/LIO on a small drone; the YAML keys are
// documented in docs/configuration.md. Loading errors name the file, the line and the key.
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimation/frames/sensor_to_body.hpp"
#include "estimation/odometry_sample.hpp"

namespace YAML {
class Node;
}

namespace hero::estimation {

// Thrown for any configuration problem; what() reads "FILE:LINE: KEY: what was expected".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ValidityThresholds {
  double max_abs_position_m = 1e4;
  double max_speed_m_s = 20.0;
  double max_angular_rate_rad_s = 20.0;
  double quaternion_norm_tolerance = 1e-3;
  double covariance_symmetry_tolerance = 1e-6;  // relative to the largest entry
};

struct RateThresholds {
  double min_fraction = 0.5;    // fail when the windowed rate drops below this x nominal
  double window_s = 1.0;        // window over which the rate is measured
  double gap_periods = 2.5;     // fail when no sample came for this many nominal periods
  double recover_hold_s = 1.0;  // pass again only after the rate was fine for this long
};

struct JumpThresholds {
  double max_speed_m_s = 4.0;  // kinematic limits of the vehicle
  double max_accel_m_s2 = 15.0;
  double max_angular_rate_rad_s = 4.0;
  double position_margin_m = 0.05;  // noise allowance per sample
  double velocity_margin_m_s = 0.2;
  // A stream that reports its velocity covariance is also allowed this many of its own standard
  // deviations of the step (sqrt of the two samples' summed traces): a stream that says its
  // velocity is noisy (optical flow over dust, high above the floor) is not failed for the noise
  // it admits; 0 leaves only the fixed margin.
  double velocity_sigmas = 4.0;
  double attitude_margin_rad = 0.05;
};

struct DivergenceThresholds {
  double max_position_cov_trace_m2 = 1.0;  // trace of the 3x3 position covariance
  double max_trace_growth_m2_s = 0.5;      // its growth rate
};

// Thresholds on stream-reported health figures; NaN disables a check.
struct MetricThresholds {
  double min_tracked_features = std::numeric_limits<double>::quiet_NaN();
  double min_inliers = std::numeric_limits<double>::quiet_NaN();
  double max_fitness = std::numeric_limits<double>::quiet_NaN();
  double max_degeneracy = std::numeric_limits<double>::quiet_NaN();
};

// Noise of the stream's pose increments over the consistency window (added to the covariance
// growth when the stream reports a covariance): a floor plus an optional share of the increment's
// length. The default is a floor only: measured on the EuRoC VISLAM runs, the disagreement of two
// streams' increments does not grow with speed, and a per-metre share opens the gate so wide at
// speed that a 0.3 m/s drift hides in it (docs/configuration.md, "consistency").
struct ConsistencyNoise {
  double increment_sigma_m = 0.075;
  double increment_sigma_per_m = 0.0;
  double increment_sigma_rad = 0.02;
};

struct ReinitPolicy {
  std::uint32_t max_attempts = 3;
  double backoff_s = 0.5;       // wait before the first request after a failure
  double backoff_factor = 2.0;  // each further request waits this much longer
  double timeout_s = 5.0;       // Reinitializing -> Failed when the stream does not come back
  double probation_s = 2.0;     // passing checks needed before Probation -> Healthy
  // true: after a request, wait for the stream to show a reset (counter bump); false (streams that
  // cannot report resets): any valid sample after the request counts as the restart.
  bool expect_reset = true;
};

// What a stream's world frame is. GravityAligned: z up (VIO, LIO, anything with an IMU); HeRO
// still checks it against gravity when it can. Tilted: not gravity-aligned (e.g. a visual SLAM
// whose world is its first camera pose); HeRO levels it before the stream may feed the output.
// Auto: HeRO measures the tilt and levels the stream when it is tilted.
enum class WorldFrame : std::uint8_t { GravityAligned = 0, Tilted = 1, Auto = 2 };

const char* toString(WorldFrame w);

struct StreamConfig {
  std::string name;
  int rank = 0;  // 0 is the most preferred
  double nominal_rate_hz = 20.0;
  FieldMask provides = kPosition | kAttitude;
  ValidityThresholds validity;
  RateThresholds rate;
  JumpThresholds jump;
  DivergenceThresholds divergence;
  MetricThresholds metrics;
  ConsistencyNoise consistency;
  ReinitPolicy reinit;
  // The sensor whose pose the stream publishes (absent: the body itself, unverified).
  bool has_sensor_to_body = false;
  SensorToBody sensor_to_body;
  WorldFrame world = WorldFrame::GravityAligned;
};

enum class SelectionPolicy : std::uint8_t { Ranked = 0, QualityWeighted = 1 };

struct ConsistencySettings {
  double window_s = 2.0;            // increments are compared over this common window
  double period_s = 0.1;            // how often the comparison runs
  double gate_probability = 0.999;  // chi-square gate (3 DoF) for translation and rotation
};

struct ImuThresholds {
  bool enabled = false;
  double nominal_rate_hz = 200.0;
  double gyro_saturation_rad_s = 7.0;    // ADIS16448: +-1000 deg/s is 17.4; keep a margin
  double accel_saturation_m_s2 = 176.0;  // ADIS16448: +-18 g
  RateThresholds rate{0.5, 0.5, 5.0, 0.5};
  // The IMUs HeRO reads (addImu's source index is the position in this list). Empty: one IMU,
  // named "imu". With several, HeRO uses one at a time and votes (docs/resiliency_logic.md, "IMU
  // vote"): an IMU that fails its own checks is left, and with three or more one whose readings
  // leave the others' is voted out.
  std::vector<std::string> sources;
  // An IMU whose low-passed gyro or accelerometer is this far from the median of the others for
  // vote_hold_s is voted out; back in after agreeing for vote_hold_s x 4.
  double vote_gyro_rad_s = 0.1;
  double vote_accel_m_s2 = 1.5;
  double vote_hold_s = 0.5;
  // Time constant of the running estimate of each pair's bias difference, which the IMU filter's
  // bias estimates move by when HeRO changes IMU.
  double offset_time_constant_s = 2.0;
  // When the selected stream fails, the IMU filter's bias estimates go back to what they were
  // this long before (0: kept as they are): the failing stream's last window pulled them.
  double bias_rollback_s = 2.0;
};
inline constexpr std::size_t kMaxImuSources = 4;

// The stream gives a full pose (position and attitude): it can feed the output and be compared.
inline bool providesPose(const StreamConfig& c) {
  return (c.provides & kPosition) && (c.provides & kAttitude);
}

// How HeRO checks and repairs the streams' frames (docs/resiliency_logic.md, "Frames").
struct FrameSettings {
  // With an IMU, a stream's world tilt is measured over this window of its poses against the
  // accelerometer (its two halves must agree); without one, over this window of attitudes against
  // the majority's.
  double level_window_s = 1.5;
  double level_agreement_rad = 0.05;    // the halves' gravity directions may differ by this
  double gravity_tolerance_m_s2 = 1.0;  // |measured gravity| may differ from g by this
  // A gravity_aligned stream is levelled (with an event) when its world is tilted beyond this.
  double max_tilt_rad = 0.087;
  // A stream whose motion matches the body's after a constant rotation larger than this is named
  // as a frame mismatch; smaller rotations are a stream's ordinary attitude error.
  double min_mismatch_rad = 0.175;
  // Frames are compared on angular rates until the constant rotation between them is pinned
  // down: the rates' standard deviation about their second-most-excited axis reaches this
  // (frames/rotation_alignment.hpp). Hovering without turning pins nothing down.
  double min_rate_spread_rad_s = 0.1;
};

struct ResiliencyConfig {
  std::vector<StreamConfig> streams;
  SelectionPolicy selection = SelectionPolicy::Ranked;
  double quality_switch_margin = 0.2;  // QualityWeighted: a candidate must score this much better
  // Ranked: returns to a better-ranked stream once it has been Healthy this long (0: never).
  double return_hold_s = 5.0;
  // From the moment the first stream could be selected, the selection waits this long for the
  // best-ranked pose stream before it takes a worse one (no wait once that one is eligible).
  double startup_s = 5.0;
  bool gravity_aligned_frames = true;  // streams' world frames have z up: anchor on heading only
  // Pull the output towards the median of what the Healthy streams predict (consensus_anchors.hpp);
  // needs at least `consensus_min_jurors` of them, and gravity-aligned frames.
  bool consensus_correction = true;
  // With a good IMU (imu section) the output pose and velocity are the pose + IMU filter's,
  // propagated to the latest IMU sample, instead of the selected stream's last (delayed) sample:
  // what a flight controller needs between 10-30 Hz stream updates. Off by default: replay
  // evaluates the streams' own poses.
  bool imu_rate_output = false;
  std::uint32_t consensus_min_jurors = 3;
  // Without any velocity source, a dead-reckoned output's velocity decays to zero with this time
  // constant (s) instead of being held.
  double dead_reckoning_decay_s = 2.0;
  // A Healthy stream's velocity counts as a source for the quality vector (vxy, vz) and for a
  // dead-reckoned output only while the standard deviation it reports for it (the largest of its
  // velocity covariance's diagonal, square-rooted) is at most this (m/s; 0: no ceiling). Optical
  // flow degrading in dust and darkness stays Healthy while its velocity scatters by a metre per
  // second from one sample to the next, and says so.
  double max_velocity_sigma_m_s = 0.3;
  double correction_rate_m_s = 0.1;     // how fast a rewind's position correction is applied
  double correction_rate_rad_s = 0.05;  // and its attitude correction
  ConsistencySettings consistency;
  ImuThresholds imu;
  FrameSettings frames;
};

// Parses one stream entry. `keys_for_caller` lists extra keys the caller owns (e.g. replay's `file`
// and `faults`); any other unknown key is an error, so typos do not pass silently.
// Files a stream names (a EuRoC sensor.yaml for `sensor_to_body`) are resolved against `data_dir`,
// or the configuration file's folder when it is empty.
StreamConfig parseStreamConfig(const YAML::Node& node, const std::string& file,
                               const std::vector<std::string>& keys_for_caller = {},
                               const std::string& data_dir = "");

// A sensor pose on the vehicle, T_BS, as {T_BS: [16 numbers, row-major 4x4]}, {translation:
// [x, y, z] (m), quaternion_xyzw: [qx, qy, qz, qw]} or {euroc_sensor_yaml: PATH} (PATH relative
// to `data_dir`). `key_path` names the map in error messages.
SensorToBody parseSensorToBody(const YAML::Node& node, const std::string& file,
                               const std::string& key_path, const std::string& data_dir);

// Parses a whole configuration: a `resiliency:` map (optional) and a `streams:` list (required).
ResiliencyConfig parseResiliencyConfig(const YAML::Node& root, const std::string& file,
                                       const std::vector<std::string>& stream_keys_for_caller = {},
                                       const std::vector<std::string>& root_keys_for_caller = {},
                                       const std::string& data_dir = "");

// Reads and parses a YAML file; errors name the file.
ResiliencyConfig loadResiliencyConfig(const std::string& path);

// Merges the root's `stream_defaults:` map (when present) under every entry of `streams:`, so many
// streams need not repeat the same thresholds; a stream's own keys win, maps merge key by key.
// Merged nodes stay as they were read, so errors keep their line numbers (a default's error names
// the stream_defaults line). `per_stream_keys` (e.g. name) may not appear in the defaults.
void applyStreamDefaults(YAML::Node root, const std::string& file,
                         const std::vector<std::string>& per_stream_keys);

}  // namespace hero::estimation
