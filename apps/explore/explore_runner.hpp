#pragma once
// The lockstep run behind `hero explore`: the mission tree flies the simulated vehicle through the
// real mobility services. SimLoop (apps/fly/sim_loop.hpp) runs the mine, the quadrotor, its
// sensors, the emulated odometry and the resiliency logic; each LiDAR scan (10 Hz) goes to the
// MobilityStack at HeRO's pose (mapped only while the position is Good); every tick period the
// HeroBlackboardWriter hands HeRO's state to the tree and the tree is ticked, its actions
// commanding the stack (GlobalNavigator, LocalBehavior, Lander) and the resiliency logic
// (LogicReinitRequester); every controller period the stack's step() gives the setpoint the flight
// controller flies. One simulated clock for all of it: the same mission and seed give the same run.
#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/explore/explore_mission.hpp"
#include "apps/stop_request.hpp"
#include "estimation/hero_state.hpp"
#include "planners/services/mobility_stack.hpp"
#include "sim/vehicle/quadrotor.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::explore {

// One row of state.csv: truth and estimate (mission frame), what the tree flew.
struct ExploreRow {
  double t_s = 0.0;
  Eigen::Vector3d p_true = Eigen::Vector3d::Zero(), p_est = Eigen::Vector3d::Zero();
  double yaw_true_rad = 0.0, yaw_est_rad = 0.0;  // mission frame, (-pi, pi]
  bool est_valid = false;
  estimation::QualityVector quality;
  int selected = -1;
  std::string best_service;  // the best service the quality vector allows
  std::string action;        // the tree's running action ("" when none)
  double dust_density = 0.0;
  bool on_floor = false;
  const char* control_mode = "";
};

// A period during which one action of the tree was running.
struct ActionSpan {
  std::string action;  // node type (ExploreGlobal, WallFollow, AttitudeLand, ...)
  std::string name;    // its instance name in the tree
  double start_s = 0.0, end_s = 0.0;
  std::string status;  // how it ended: SUCCESS, FAILURE, IDLE (halted), RUNNING (still at the end)
};

struct ExploreResult {
  double sim_time_s = 0.0;
  bool crashed = false;
  std::optional<sim::Crash> crash;  // world frame
  bool landed = false;              // at the end: on the floor, at rest, motors off
  // The tree: its status at the end (SUCCESS: explored and home; FAILURE: landed for good;
  // RUNNING: max_duration_s ran out first; ERROR: a TickError), when it finished, how many ticks.
  std::string tree_status = "IDLE";
  // A TickError of the tree (a run-time value it could not use) ended the run: its message.
  std::string tree_error;
  std::optional<double> tree_end_s;
  std::uint64_t ticks = 0;
  // Every action the tree ran, in order, and the seconds each action type ran in total.
  std::vector<ActionSpan> actions;
  std::map<std::string, double> action_seconds;
  std::vector<sim::Touchdown> touchdowns;  // world frame
  int takeoffs = 0;
  int recoveries = 0;  // the tree's `recoveries` counter at the end (-1: the tree has none)
  int tree_reinit_requests = 0;  // RequestReinit calls that reached the resiliency logic
  // The map: known voxels, and how many known-free voxel centres are free in the true world.
  std::size_t map_free_voxels = 0, map_occupied_voxels = 0;
  double map_free_m3 = 0.0;
  double map_free_true_fraction = 0.0;
  // Where the map has rock at flight height, seen from above (mission frame): one point per 0.4 m
  // cell holding an occupied voxel within 0.4 m of the height flown nearby (for report.svg).
  std::vector<Eigen::Vector2f> map_occupied_xy;
  // The flight (truth): its length, and the farthest it went from the start.
  double path_length_m = 0.0;
  double max_distance_from_start_m = 0.0;
  double max_position_error_m = 0.0;  // estimate vs truth while HeRO called the position Good
  int switches = 0;
  int reinit_requests = 0;  // all of the resiliency logic's requests to streams
  // Times HeRO's position lost its tie to the one before (HeroState::frame_breaks); the stack
  // began a new map at each (stack.map_restarts).
  std::uint32_t frame_breaks = 0;
  planners::MobilityStackStats stack;
  std::size_t lcm_messages = 0;  // written to the LCM log
  // events.csv rows: "t_s,kind,subject,from,to,\"reason\"" — the resiliency logic's events and
  // the tree's action transitions (kind "bt").
  std::vector<std::string> event_log;
  std::vector<std::string> stream_names;
  std::vector<ExploreRow> rows;
  // The battery's state of charge at the end (NaN without a `battery:` model).
  double battery_fraction = std::numeric_limits<double>::quiet_NaN();
  // Non-zero: the run was stopped early by this request (the signal number from hero's commands);
  // everything above covers the run up to then.
  int stop_request = 0;
};

// Files a run writes as it goes (none when a path is empty).
struct ExploreOutputs {
  std::filesystem::path btlog;    // the tree's Groot2 log
  std::filesystem::path lcm_log;  // the bus of the run (apps/explore/run_lcm_log.hpp)
};

class ExploreRun {
 public:
  // The world must outlive the run. Throws MissionError (start not free, a component refusing its
  // configuration), bt::LoadFailure (a tree that does not load) and std::runtime_error (an output
  // that cannot be written).
  ExploreRun(const ExploreMission& mission, const sim::MineWorld& world,
             const ExploreOutputs& outputs = {});
  ~ExploreRun();
  ExploreRun(const ExploreRun&) = delete;
  ExploreRun& operator=(const ExploreRun&) = delete;

  // Advances by up to dt_us (whole 1 ms steps); stops early when the run is over. A TickError of
  // the tree ends the run (result().tree_status "ERROR", tree_error its message).
  void advance(TimeUs dt_us);
  // Runs to the end: the tree finished (and end_hold_s passed), a crash, or max_duration_s.
  // `progress` is called about once per simulated second. A non-zero *stop (polled every step)
  // ends the run early; result().stop_request then holds its value.
  void runToEnd(const std::function<void(const ExploreRun&)>& progress = {},
                const StopFlag* stop = nullptr);
  bool finished() const;

  TimeUs now() const;
  const sim::QuadrotorState& truth() const;
  const estimation::HeroState& estimate() const;
  const planners::MobilityStack& stack() const;
  // The tree's running action now ("" when none), for progress lines.
  std::string runningAction() const;
  // The result so far; the map figures are computed here (the map is walked once).
  ExploreResult result() const;
  // Saves the map (.bt, mission frame).
  void saveMap(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::explore
