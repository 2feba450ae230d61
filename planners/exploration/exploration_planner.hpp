#pragma once
// Exploration: which frontier to fly to next, or when to go home. Each decision ranks the
// viewpoints of the map's frontier clusters (maps/occupancy/frontiers.hpp) by information gain
// against path cost, plans to the most promising few through the collision world, and returns the
// best reachable one — unless the exploration budget (time, battery) only leaves enough to fly
// home, or nothing reachable is left (docs/exploration.md).
//
//   utility = gain_unknown_voxels * exp(-distance_decay_per_m * path_length_m)
//
// Viewpoints the collision world does not accept (FrontierParams::vehicle_radius_m should be the
// collision world's radius plus margin) are passed over without planning.
//
// Pure: time and the battery come in as arguments, nothing is read from a clock. Not thread-safe.
// The caller owns the map, the frontier tracker and the snapshot the collision world was built
// from; the planner keeps only its home, its start time and the targets that proved unreachable.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "estimation/time.hpp"
#include "maps/collision/collision_world.hpp"
#include "maps/occupancy/frontiers.hpp"
#include "planners/global/global_planner.hpp"

namespace hero::planners {

struct ExplorationParams {
  // Utility decay with path length (1/m, >= 0): 0.05 halves a viewpoint's worth every ~14 m.
  double distance_decay_per_m = 0.05;
  // Viewpoints with less gain are not worth a flight (unknown voxels, >= 0).
  double min_gain_voxels = 50.0;
  // How many of the best straight-line-ranked viewpoints get a planned path per decision (>= 1).
  int candidates_planned = 4;
  // Exploration budget from start(): 0 = none. The vehicle turns home when the time left would not
  // cover the flight home (its planned length at nominal_speed_m_s, or the straight line x 1.5)
  // plus home_reserve_s; and a leg in flight is cut short once the time left no longer covers the
  // flight home from where the vehicle is (budgetCovers, which the mobility stack checks every
  // step of a frontier leg).
  double max_duration_s = 0.0;
  double nominal_speed_m_s = 0.5;  // > 0
  double home_reserve_s = 30.0;    // >= 0
  // Battery: turn home at or below this fraction (0 .. 1; 0 = never).
  double battery_return_fraction = 0.25;
  // A target the navigator could not reach (or that had no path) is skipped this long (s, >= 0),
  // and so is anything within unreachable_radius_m of it (m, >= 0).
  double unreachable_forget_s = 120.0;
  double unreachable_radius_m = 1.0;
};

// Throws std::invalid_argument naming the field and its expected range.
void validate(const ExplorationParams& params);

struct ExplorationDecision {
  // Done: no frontier with enough gain is left. NoneReachable: some are, but no path to any.
  enum class Kind { Frontier, ReturnHome, Done, NoneReachable };
  Kind kind = Kind::Done;
  std::string reason;  // why this decision (for events and logs)
  // Frontier: the chosen viewpoint (its position and yaw) and the planned path to it.
  // ReturnHome: the path home when one was found (else empty: the navigator plans again).
  Eigen::Vector3d target_world = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  int cluster_id = -1;
  double gain_voxels = 0.0;
  double utility = 0.0;
  GlobalPlan plan;
  std::size_t candidates_considered = 0;  // viewpoints above min_gain and not skipped
  std::size_t plans_made = 0;
};

const char* toString(ExplorationDecision::Kind kind);

class ExplorationPlanner {
 public:
  // Throws std::invalid_argument on bad params.
  ExplorationPlanner(const ExplorationParams& params, GlobalPlanner planner);

  // The mission starts: where home is and when the budget starts counting.
  void start(const Eigen::Vector3d& home_world, TimeUs now_us);
  bool started() const { return started_; }
  const Eigen::Vector3d& home() const { return home_world_; }

  // The next thing to do from p_world. battery_fraction: remaining charge 0 .. 1, NaN if unknown.
  // Throws std::logic_error before start().
  ExplorationDecision next(TimeUs now_us, const Eigen::Vector3d& p_world,
                           std::span<const maps::FrontierCluster> clusters,
                           const maps::CollisionWorld& world,
                           double battery_fraction = std::nan(""));

  // Whether the time budget still covers the flight home from p_world (straight line x 1.5 at
  // nominal_speed_m_s) plus home_reserve_s; always true without a budget. For a leg in flight.
  bool budgetCovers(TimeUs now_us, const Eigen::Vector3d& p_world) const;

  // The navigator failed to reach target_world: skip it (and its surroundings) for a while.
  void markUnreachable(const Eigen::Vector3d& target_world, TimeUs now_us);

  const ExplorationParams& params() const { return params_; }

 private:
  struct Skipped {
    Eigen::Vector3d p_world;
    TimeUs until_us;
  };
  bool skipped(const Eigen::Vector3d& p, TimeUs now_us) const;

  ExplorationParams params_;
  GlobalPlanner planner_;
  bool started_ = false;
  Eigen::Vector3d home_world_ = Eigen::Vector3d::Zero();
  TimeUs start_us_ = 0;
  std::vector<Skipped> skipped_;
};

}  // namespace hero::planners
