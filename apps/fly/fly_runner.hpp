#pragma once
// The lockstep simulation behind `hero fly`: the mine, the quadrotor, the IMU, the scripted
// environment and the emulated odometry streams feed the real resiliency logic; the flight
// controller closes its loops on the HeroState it outputs (never on the truth) and flies the
// mission's setpoint segments. One process, one simulation clock, seeded randomness: the same
// mission and seed give the same run, as fast as the CPU allows.
//
// The vehicle, its sensors and HeRO run in SimLoop (apps/fly/sim_loop.hpp); FlyRun is its client:
// the segment logic picks each controller period's setpoint. Missions with wall_follow segments
// also scan the simulated LiDAR at its rate (10 Hz) and estimate the corridor from each scan with
// the estimate's attitude.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/fly/fly_mission.hpp"
#include "apps/stop_request.hpp"
#include "estimation/hero_state.hpp"
#include "sim/vehicle/quadrotor.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::fly {

// One row of the true vs estimated state, mission frame.
struct StateRow {
  double t_s = 0.0;
  int segment = -1;
  Eigen::Vector3d p_true = Eigen::Vector3d::Zero(), p_est = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_true = Eigen::Vector3d::Zero(), v_est = Eigen::Vector3d::Zero();  // world axes
  // The position reference of Takeoff (horizontal), Hover and Waypoints segments; NaN otherwise.
  Eigen::Vector3d p_ref = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double yaw_true_rad = 0.0, yaw_est_rad = 0.0;
  double height_true_m = 0.0, height_est_m = 0.0;  // est: NaN when no stream measures it
  bool est_valid = false;
  estimation::QualityVector quality;
  int selected = -1;
  double dust_density = 0.0;
  bool on_floor = false;
  const char* control_mode = "";  // what the controller flew (controllers::toString)
  const char* input_fault = "";   // why it refused its input, if it did
  // Missions with wall_follow segments: the latest corridor estimate (offset from the centre line,
  // + left; free distance ahead), the wall follower's status in a wall_follow segment, and the true
  // offset from the nearest tunnel centre line of the world (+ left of the direction the vehicle
  // faces).
  const char* local_status = "";
  double offset_est_m = std::numeric_limits<double>::quiet_NaN();
  double free_ahead_est_m = std::numeric_limits<double>::quiet_NaN();
  double offset_true_m = std::numeric_limits<double>::quiet_NaN();
};

struct SegmentResult {
  std::string label;
  SegmentType type = SegmentType::Hover;
  double start_s = 0.0, end_s = 0.0;
  bool completed = false;  // goal met (or its duration flown) before the timeout
  // What is tracked: position (Takeoff, Hover, Waypoints: true position vs reference, m), velocity
  // (Velocity: true vs commanded heading-frame velocity, m/s), height (AltitudeHold, m), the true
  // lateral offset from the line the wall follower holds (WallFollow: the tunnel centre line, or
  // wall_distance_m from a wall, from the world's geometry, m), the horizontal drift from where it
  // started (LocalHover, m); landings track nothing (NaN).
  std::string tracked;
  double rms_error = 0.0;
  double max_error = 0.0;
  double mean_speed_m_s = 0.0;  // true horizontal speed, averaged over the segment
  std::string local_status;     // WallFollow: the follower's status when the segment ended
};

struct FlyResult {
  double sim_time_s = 0.0;
  bool crashed = false;
  std::optional<sim::Crash> crash;  // world frame
  bool landed = false;              // at the end: on the floor, at rest, motors off
  std::optional<sim::Touchdown> last_touchdown;
  // Largest distance between the estimate and the truth (mission frame) while HeRO called the
  // position Good (dead reckoning, flagged Bad, is not counted).
  double max_position_error_m = 0.0;
  std::vector<SegmentResult> segments;
  int switches = 0;
  int reinit_requests = 0;
  int events = 0;
  // events.csv rows: "t_s,kind,stream,from,to,\"reason\"".
  std::vector<std::string> event_log;
  std::vector<std::string> stream_names;
  std::vector<StateRow> rows;
  // Non-zero: the flight was stopped early by this request (the signal number from hero's
  // commands); everything above covers the flight up to then.
  int stop_request = 0;
};

class FlyRun {
 public:
  // The world must outlive the run. Throws MissionError when the start is not free space or a
  // component refuses its configuration.
  FlyRun(const FlyMission& mission, const sim::MineWorld& world);
  ~FlyRun();
  FlyRun(const FlyRun&) = delete;
  FlyRun& operator=(const FlyRun&) = delete;

  // Advances the simulation by up to dt_us (whole 1 ms steps); stops early when the flight is over.
  void advance(TimeUs dt_us);
  // Flies to the end: all segments done, a crash, or max_duration_s.
  // A non-zero *stop (polled every step) ends the flight early; result().stop_request then holds
  // its value.
  void runToEnd(const std::function<void(double fraction)>& progress = {},
                const StopFlag* stop = nullptr);
  bool finished() const;

  TimeUs now() const;
  const sim::QuadrotorState& truth() const;
  const estimation::HeroState& estimate() const;
  // The result so far (segments still running are reported up to now).
  FlyResult result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::fly
