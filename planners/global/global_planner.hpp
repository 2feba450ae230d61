#pragma once
// Global path planning for the Global mobility service: a collision-free polyline from the
// vehicle's position to a goal through one collision-world snapshot, with OMPL in R^3
// (docs/global_planner.md).
//
// Guarantees: a Solved plan's every segment is free by CollisionWorld::motionFree at
// validity_resolution_m (re-checked after simplification, whatever the planner or the simplifier
// did). Motions are checked in metres, never as a fraction of the space's extent, so a thin wall
// is not stepped over at mine scale.
//
// Determinism: the default planner (RRTConnect + simplification) gives the same path for the same
// world, start, goal and seed whenever max_iterations ends a search before time_budget_s does: its
// sampler and the simplifier draw from generators seeded per plan with `seed` (OMPL's process-wide
// seed is not relied on; see the doc), and a search that finds nothing stops after a count of
// iterations, not of seconds. The default count is about 0.1-0.2 s of RRTConnect on one core and
// 30 times what the hardest plan of the deep_mine_calm mission took (687), so the outcome does not
// depend on the machine's load. InformedRRTstar and BITstar improve their path until the count (or
// the time) runs out.
//
// Time: plan() spends at most about time_budget_s of wall time (planning, then simplification in
// what is left): the real-time safety limit. This is the one place that reads a clock.
//
// Thread-safety: plan() is const and builds its own OMPL problem per call; concurrent calls are
// safe. OMPL headers stay in global_planner.cpp.
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "maps/collision/collision_world.hpp"

namespace hero::planners {

enum class GlobalAlgorithm {
  RRTConnect,       // bidirectional RRT, first solution, then simplified (the default: fast)
  InformedRRTstar,  // asymptotically optimal in length, anytime within the budget
  BITstar,          // batch informed trees, asymptotically optimal, anytime within the budget
};

struct GlobalPlannerParams {
  GlobalAlgorithm algorithm = GlobalAlgorithm::RRTConnect;
  double time_budget_s = 0.5;  // wall time for planning + simplification, (0, 60]
  // The search's iterations (termination checks), in [0, 1e9]; 0: the wall time alone.
  std::uint64_t max_iterations = 20'000;
  double validity_resolution_m = 0.1;  // longest unchecked step along a motion, > 0
  // Longest tree edge of the RRT family (RRTConnect, InformedRRTstar), > 0. Short edges grow
  // along tunnels and through doors; long ones mostly end in rock (docs/global_planner.md has the
  // measured trade-off).
  double range_m = 1.0;
  bool simplify = true;         // reduceVertices + shortcutPath on any algorithm's path
  bool smooth_bspline = false;  // also smoothBSpline (more vertices, rounder corners)
  std::uint32_t seed = 1;       // per-plan sampler and simplifier seed
  // A start the collision world refuses (too close to rock or to unknown space, where a vehicle
  // that got there may well be) is recovered: the plan begins with a short back-off to the nearest
  // free state within this distance (m, >= 0; 0: no recovery, StartInvalid as before). The
  // back-off segment itself is not checked: it stays within the vehicle's own clearance.
  double start_recovery_radius_m = 0.6;
  // Likewise a goal the collision world refuses (home, after a re-init left the map a little
  // inconsistent near it) is replaced by the nearest free state within this distance (m, >= 0;
  // 0: GoalInvalid as before); the plan ends there and its reason says how far from the goal.
  double goal_recovery_radius_m = 0.6;
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const GlobalPlannerParams& params);

enum class PlanStatus {
  Solved,
  StartInvalid,  // not finite, outside the world's bounds, or in collision
  GoalInvalid,   // ditto
  NoPath,        // no path found within the time budget (none may exist)
};

std::string_view toString(PlanStatus status);

struct GlobalPlan {
  PlanStatus status = PlanStatus::NoPath;
  std::string reason;                        // why, when not Solved
  std::vector<Eigen::Vector3d> waypoints_m;  // start ... goal, world frame; empty unless Solved
  // Heading for each waypoint: the direction of the segment leaving it (the last one keeps the
  // previous segment's), radians in (-pi, pi]; a vertical segment keeps the yaw before it.
  std::vector<double> yaw_rad;
  double length_m = 0.0;
  double planning_time_s = 0.0;  // wall time of the whole plan() call
  std::uint64_t iterations = 0;  // the planner's termination checks (about one per iteration)
};

class GlobalPlanner {
 public:
  // Throws std::invalid_argument for invalid params. Quietens OMPL's console (errors only).
  explicit GlobalPlanner(const GlobalPlannerParams& params = {});

  const GlobalPlannerParams& params() const { return params_; }

  // Plans from start to goal in `world` (bounds: world.bounds()). Never throws for unreachable or
  // invalid positions: the status says what happened. A start recovered by a back-off
  // (start_recovery_radius_m) is Solved with the back-off as the first segment and a reason that
  // says so.
  GlobalPlan plan(const maps::CollisionWorld& world, const Eigen::Vector3d& start,
                  const Eigen::Vector3d& goal) const;

  // For a navigator with a new snapshot: the first segment i >= from_index of the plan that is no
  // longer free at this planner's validity resolution (replan then), or nullopt.
  std::optional<std::size_t> firstInvalidSegment(const maps::CollisionWorld& world,
                                                 const GlobalPlan& plan,
                                                 std::size_t from_index) const;

 private:
  GlobalPlan planWithStartRecovery(const maps::CollisionWorld& world, const Eigen::Vector3d& start,
                                   const Eigen::Vector3d& goal) const;
  GlobalPlan planFrom(const maps::CollisionWorld& world, const Eigen::Vector3d& start,
                      const Eigen::Vector3d& goal) const;

  GlobalPlannerParams params_;
};

}  // namespace hero::planners
