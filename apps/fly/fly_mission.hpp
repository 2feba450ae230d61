#pragma once
// A `hero fly` mission: a mine world, where the vehicle starts, the estimation stack (emulated
// odometry streams and the resiliency logic that supervises them), the scripted environment and a
// list of setpoint segments flown without the behavior tree. Format: docs/hero_fly.md.
//
// Frames. Setpoints are in the *mission frame*: the vehicle's body frame where it rests at the
// start (x forward along the start yaw, z up, origin at the body origin on the floor) — the frame
// an onboard estimator starts in, and the HeRO frame when the first stream initialises there.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/attitude_estimator.hpp"
#include "controllers/controller_params.hpp"
#include "estimation/stream_config.hpp"
#include "executive/domain/outside_inputs.hpp"
#include "planners/local/wall_follower.hpp"
#include "sim/environment/environment.hpp"
#include "sim/odometry/emulated_stream.hpp"
#include "sim/sensors/imu_model.hpp"
#include "sim/vehicle/battery_model.hpp"
#include "sim/vehicle/quadrotor_params.hpp"

namespace hero::fly {

// A mission file that cannot be flown; the message names file:line: key and what was expected.
class MissionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SegmentType {
  Takeoff,
  Hover,
  Waypoints,
  Velocity,
  AltitudeHold,
  AttitudeLand,
  OpenLoopLand,
  Wait,  // motors off for duration_s: on the floor, e.g. while dust settles and streams re-init
  // The Local service, no position used: follow the tunnel on the simulated LiDAR's corridor
  // estimate (planners::WallFollower), and hover in place at zero velocity.
  WallFollow,
  LocalHover,
};
const char* toString(SegmentType type);
// Hover, Velocity, AltitudeHold, Wait and LocalHover run for a duration; the others until their
// goal or a timeout (WallFollow: a duration or a distance, or a stop, see Segment).
bool isTimed(SegmentType type);

// One step of the scripted flight. A segment ends when its goal is met (take-off height reached,
// last waypoint within tolerance, touchdown) or its duration has passed; a goal not met within
// timeout_s ends it as not completed and the flight goes on with the next one.
struct Segment {
  SegmentType type = SegmentType::Hover;
  std::string label;        // "3 waypoints" (index and type), for reports
  int line = 0;             // in the mission file
  double duration_s = 0.0;  // Hover, Velocity, AltitudeHold, Wait, LocalHover: how long
  double timeout_s = 30.0;  // Takeoff, Waypoints, landings, WallFollow without duration: give up
  double height_m = 1.5;    // Takeoff, AltitudeHold: above the floor (range finder) or mission z
  double climb_rate_m_s = 0.0;  // Takeoff: 0 = the controller's default
  // Hover: where (mission frame); absent = where the estimate is when the segment starts.
  std::optional<Eigen::Vector3d> position_m;
  std::vector<Eigen::Vector3d> points_m;  // Waypoints, mission frame
  double speed_m_s = 1.0;                 // Waypoints, WallFollow: cruise speed
  double tolerance_m = 0.3;               // Waypoints: a point is reached within this distance
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // Velocity: heading frame
  double yaw_rate_rad_s = 0.0;                             // Velocity, AltitudeHold
  std::optional<double> yaw_rad;  // Hover, Waypoints: heading; absent = the current one
  // WallFollow: ends after duration_s (> 0), or distance_m (> 0) flown (on the estimated velocity:
  // no position in Local), or when stopped by an obstacle or a dead end for 1 s; at least one of
  // duration_s and distance_m is given. It holds hold_height_m above the floor when given and the
  // estimate has a height.
  planners::WallMode wall_mode = planners::WallMode::Centre;
  double wall_distance_m = 1.0;  // WallFollow, left/right modes
  double distance_m = 0.0;       // WallFollow: 0 = no distance goal
  double stop_distance_m = 1.5;  // WallFollow: stop this far before an obstacle
  std::optional<double> hold_height_m;
};

// One IMU of the vehicle (all at the body origin, aligned with the body axes; the noise model is
// the mission's, each IMU with its own random draws and turn-on biases).
struct ImuSpec {
  std::string name = "imu";
  Eigen::Vector3d initial_gyro_bias_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_accel_bias_m_s2 = Eigen::Vector3d::Zero();
};

// One scripted operator command of a mission.
struct OperatorEvent {
  double at_s = 0.0;
  bt::domain::OperatorCommand command = bt::domain::OperatorCommand::None;
};

struct FlyMission {
  std::string name;
  std::string source;      // the mission file
  std::string world_path;  // absolute
  std::uint64_t seed = 1;
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  double max_duration_s = 600.0;      // the flight stops here whatever the segments say
  double controller_rate_hz = 200.0;  // controller and resiliency logic update rate
  double csv_rate_hz = 50.0;          // rows of true vs estimated state
  // The vehicle has a landing-gear contact switch, passed to the controller as its contact hint
  // (the only way an open-loop landing learns of its touchdown). Without it touchdowns are found
  // from the IMU's acceleration signature.
  bool contact_sensor = false;
  estimation::ResiliencyConfig resiliency;
  std::vector<sim::EmulatedStreamSpec> emulated_streams;  // one per supervised stream, same names
  sim::EnvironmentSpec environment;
  sim::ImuNoiseParams imu;
  // The vehicle's IMUs (`imus:`; default one, named imu). HeRO reads those its resiliency.imu
  // names as sources (without names: the first); emulated inertial streams integrate the first
  // HeRO reads unless they name theirs.
  std::vector<ImuSpec> imus{ImuSpec{}};
  // `autopilot: {imu: NAME}`: the autopilot runs its own attitude estimator on that IMU and its
  // attitude loop on it (docs/hero_fly.md). Empty: the attitude loop runs on HeRO's attitude.
  std::string autopilot_imu;
  controllers::AttitudeEstimatorParams autopilot_estimator;
  sim::QuadrotorParams vehicle;
  controllers::ControllerParams controller;
  std::vector<Segment> segments;
  // `battery: {capacity_wh, ...}`: the vehicle's battery (sim/vehicle/battery_model.hpp), its state
  // of charge on the tree's blackboard (`battery_fraction`). Absent: unknown (NaN).
  std::optional<sim::BatteryParams> battery;
  // `operator: [{at_s, command}]`: an operator's commands (abort, return_home, resume) at these
  // simulated times, in order, on the tree's blackboard (`operator_command`).
  std::vector<OperatorEvent> operator_commands;
};

// Parses a mission; `file` labels messages and relative paths (the world) resolve against its
// directory.
FlyMission parseFlyMission(const std::string& yaml_text, const std::string& file);
FlyMission loadFlyMission(const std::string& path);

// The simulation set-up every simulated run shares (world, start, seed, durations and rates,
// vehicle, estimation stack, environment), for programs that fly it their own way (hero explore):
// the keys of a hero fly mission, without `setpoints` unless with_setpoints. `caller_keys` are
// top-level keys the caller reads itself from the same text (accepted here, not read); any other
// unknown key is an error.
FlyMission parseSimMission(const std::string& yaml_text, const std::string& file,
                           const std::vector<std::string>& caller_keys, bool with_setpoints);
// The text of a mission file; MissionError when it cannot be read.
std::string readMissionFile(const std::string& path);

}  // namespace hero::fly
