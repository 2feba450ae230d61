#include "planners/global/global_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace hero::planners {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

Eigen::Vector3d toVector(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Vector3d(r->values[0], r->values[1], r->values[2]);
}

void setState(ob::State* s, const Eigen::Vector3d& p) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (int a = 0; a < 3; ++a) r->values[a] = p[a];
}

// Uniform sampling of the bounds from a generator seeded per plan (not from OMPL's process-wide
// seed sequence, which depends on how many generators the process made before).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// The simplifier's random vertex picks, seeded per plan for the same reason.
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

// Motions checked by the collision world at a step in metres.
class WorldMotionValidator : public ob::MotionValidator {
 public:
  WorldMotionValidator(const ob::SpaceInformationPtr& si, const maps::CollisionWorld& world,
                       double resolution_m)
      : MotionValidator(si), world_(world), resolution_m_(resolution_m) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = world_.motionFree(toVector(s1), toVector(s2), resolution_m_);
    (ok ? valid_ : invalid_) += 1;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector3d a = toVector(s1), d = toVector(s2) - a;
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / resolution_m_)));
    for (int i = 1; i <= steps; ++i) {
      if (!world_.stateFree(a + d * (static_cast<double>(i) / steps))) {
        last_valid.second = static_cast<double>(i - 1) / steps;
        if (last_valid.first != nullptr) setState(last_valid.first, a + d * last_valid.second);
        invalid_ += 1;
        return false;
      }
    }
    valid_ += 1;
    return true;
  }

 private:
  const maps::CollisionWorld& world_;
  double resolution_m_;
};

void configureOmplOnce(std::uint32_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // Only takes effect if no OMPL generator exists yet; plans do not depend on it (see above).
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  });
}

std::string where(const Eigen::Vector3d& p) {
  return "(" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) +
         ")";
}

// Why a start or goal cannot be used, or "" when it can.
std::string endpointProblem(const maps::CollisionWorld& world, const Eigen::Vector3d& p) {
  if (!p.allFinite()) return "not finite";
  if (!world.inBounds(p)) return where(p) + " is outside the planning bounds";
  if (!world.stateFree(p)) return where(p) + " is in collision (or too close to unknown space)";
  return "";
}

// The free state nearest to p within radius_m: shells of step_m, 26 directions each (the cube's
// faces, edges and corners), nearest shell first.
std::optional<Eigen::Vector3d> nearestFreeState(const maps::CollisionWorld& world,
                                                const Eigen::Vector3d& p, double radius_m,
                                                double step_m) {
  for (double r = step_m; r <= radius_m + 1e-9; r += step_m) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3d q = p + r * Eigen::Vector3d(dx, dy, dz).normalized();
          if (world.inBounds(q) && world.stateFree(q)) return q;
        }
      }
    }
  }
  return std::nullopt;
}

bool pathFree(const maps::CollisionWorld& world, const std::vector<Eigen::Vector3d>& path,
              double resolution_m) {
  return path.size() >= 2 && !world.firstInvalidSegment(path, 0, resolution_m).has_value();
}

std::vector<Eigen::Vector3d> waypointsOf(const og::PathGeometric& path) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toVector(path.getState(i)));
  return out;
}

void fillGeometry(GlobalPlan& plan) {
  const auto& w = plan.waypoints_m;
  plan.yaw_rad.assign(w.size(), 0.0);
  plan.length_m = 0.0;
  double yaw = 0.0;
  bool have_yaw = false;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector3d d = w[i + 1] - w[i];
    plan.length_m += d.norm();
    if (d.head<2>().norm() > 1e-6) {
      yaw = std::atan2(d.y(), d.x());
      if (!have_yaw) {  // vertical legs before the first horizontal one take its heading
        for (std::size_t j = 0; j < i; ++j) plan.yaw_rad[j] = yaw;
        have_yaw = true;
      }
    }
    plan.yaw_rad[i] = yaw;
  }
  if (w.size() >= 2) plan.yaw_rad.back() = plan.yaw_rad[w.size() - 2];
}

void requireRange(double v, double lo, double hi, bool lo_open, const std::string& field,
                  const std::string& expected) {
  if (!std::isfinite(v) || v > hi || (lo_open ? v <= lo : v < lo)) {
    throw std::invalid_argument("GlobalPlannerParams." + field + " must be " + expected + ", got " +
                                std::to_string(v));
  }
}

}  // namespace

void validate(const GlobalPlannerParams& params) {
  requireRange(params.time_budget_s, 0.0, 60.0, true, "time_budget_s", "in (0, 60] s");
  if (params.max_iterations > 1'000'000'000) {
    throw std::invalid_argument("GlobalPlannerParams.max_iterations must be in [0, 1e9], got " +
                                std::to_string(params.max_iterations));
  }
  requireRange(params.validity_resolution_m, 0.0, 1e3, true, "validity_resolution_m",
               "finite and > 0 m");
  requireRange(params.range_m, 0.0, 1e6, true, "range_m", "finite and > 0 m");
  requireRange(params.goal_recovery_radius_m, 0.0, 10.0, false, "goal_recovery_radius_m",
               "in [0, 10] m");
  requireRange(params.start_recovery_radius_m, 0.0, 10.0, false, "start_recovery_radius_m",
               "in [0, 10] m");
}

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "Solved";
    case PlanStatus::StartInvalid:
      return "StartInvalid";
    case PlanStatus::GoalInvalid:
      return "GoalInvalid";
    case PlanStatus::NoPath:
      return "NoPath";
  }
  return "?";
}

GlobalPlanner::GlobalPlanner(const GlobalPlannerParams& params) : params_(params) {
  validate(params_);
  configureOmplOnce(params_.seed);
}

GlobalPlan GlobalPlanner::plan(const maps::CollisionWorld& world, const Eigen::Vector3d& start,
                               const Eigen::Vector3d& requested_goal) const {
  Eigen::Vector3d goal = requested_goal;
  std::string goal_note;
  if (params_.goal_recovery_radius_m > 0.0 && goal.allFinite() && world.inBounds(goal) &&
      !world.stateFree(goal)) {
    if (const std::optional<Eigen::Vector3d> free = nearestFreeState(
            world, goal, params_.goal_recovery_radius_m, params_.validity_resolution_m)) {
      goal = *free;
      goal_note = "goal " + where(requested_goal) +
                  " too close to rock or unknown space: the path ends " +
                  std::to_string((goal - requested_goal).norm()) + " m from it at " + where(goal);
    }
  }
  GlobalPlan planned = planWithStartRecovery(world, start, goal);
  if (!goal_note.empty() && planned.status == PlanStatus::Solved) {
    planned.reason = planned.reason.empty() ? goal_note : planned.reason + "; " + goal_note;
  }
  return planned;
}

GlobalPlan GlobalPlanner::planWithStartRecovery(const maps::CollisionWorld& world,
                                                const Eigen::Vector3d& start,
                                                const Eigen::Vector3d& goal) const {
  GlobalPlan direct = planFrom(world, start, goal);
  if (direct.status != PlanStatus::StartInvalid || params_.start_recovery_radius_m <= 0.0 ||
      !start.allFinite() || !world.inBounds(start)) {
    return direct;
  }
  const std::optional<Eigen::Vector3d> free = nearestFreeState(
      world, start, params_.start_recovery_radius_m, params_.validity_resolution_m);
  if (!free) {
    direct.reason += "; no free state within " + std::to_string(params_.start_recovery_radius_m) +
                     " m to back off to";
    return direct;
  }
  GlobalPlan recovered = planFrom(world, *free, goal);
  recovered.planning_time_s += direct.planning_time_s;
  if (recovered.status != PlanStatus::Solved) {
    recovered.reason = "after backing off to " + where(*free) + ": " + recovered.reason;
    return recovered;
  }
  recovered.waypoints_m.insert(recovered.waypoints_m.begin(), start);
  fillGeometry(recovered);
  recovered.reason = "start " + where(start) + " too close to rock or unknown space: backed off " +
                     std::to_string((*free - start).norm()) + " m to " + where(*free);
  return recovered;
}

GlobalPlan GlobalPlanner::planFrom(const maps::CollisionWorld& world, const Eigen::Vector3d& start,
                                   const Eigen::Vector3d& goal) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  GlobalPlan result;
  const auto finish = [&](PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    if (status != PlanStatus::Solved) {
      result.waypoints_m.clear();
      result.yaw_rad.clear();
      result.length_m = 0.0;
    }
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };

  if (const std::string why = endpointProblem(world, start); !why.empty()) {
    return finish(PlanStatus::StartInvalid, "start " + why);
  }
  if (const std::string why = endpointProblem(world, goal); !why.empty()) {
    return finish(PlanStatus::GoalInvalid, "goal " + why);
  }
  const double res = params_.validity_resolution_m;
  if (world.motionFree(start, goal, res)) {  // line of sight: nothing to search
    result.waypoints_m = {start, goal};
    fillGeometry(result);
    return finish(PlanStatus::Solved, "");
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int a = 0; a < 3; ++a) {
    bounds.setLow(static_cast<unsigned>(a), world.bounds().min_m[a]);
    bounds.setHigh(static_cast<unsigned>(a), world.bounds().max_m[a]);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = params_.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&world](const ob::State* s) { return world.stateFree(toVector(s)); });
  si->setMotionValidator(std::make_shared<WorldMotionValidator>(si, world, res));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  setState(s.get(), start);
  setState(g.get(), goal);
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner;
  switch (params_.algorithm) {
    case GlobalAlgorithm::RRTConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      p->setRange(params_.range_m);
      planner = p;
      break;
    }
    case GlobalAlgorithm::InformedRRTstar: {
      auto p = std::make_shared<og::InformedRRTstar>(si);
      p->setRange(params_.range_m);
      planner = p;
      break;
    }
    case GlobalAlgorithm::BITstar:
      planner = std::make_shared<og::BITstar>(si);
      break;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  // The iteration cap ends the search the same way on any machine and under any load; the
  // wall-time budget (from the start of the call) is the real-time safety limit behind it.
  const Clock::time_point deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(params_.time_budget_s));
  bool out_of_time = false;
  planner->solve(ob::PlannerTerminationCondition([&] {
    ++result.iterations;
    if (params_.max_iterations > 0 && result.iterations > params_.max_iterations) return true;
    out_of_time = Clock::now() >= deadline;
    return out_of_time;
  }));
  if (!pdef->hasExactSolution()) {
    return finish(
        PlanStatus::NoPath,
        out_of_time
            ? "no path found within " + std::to_string(params_.time_budget_s) + " s (time budget)"
            : "no path found within " + std::to_string(params_.max_iterations) + " iterations");
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  const std::vector<Eigen::Vector3d> raw = waypointsOf(*path);
  if (params_.simplify) {
    SeededSimplifier simplifier(si, seed);
    simplifier.reduceVertices(*path);
    simplifier.shortcutPath(*path);
    if (params_.smooth_bspline) simplifier.smoothBSpline(*path);
    simplifier.reduceVertices(*path);
  }
  result.waypoints_m = waypointsOf(*path);
  // The re-check that backs the guarantee: the simplified path, else the planner's own.
  if (!pathFree(world, result.waypoints_m, res)) {
    result.waypoints_m = raw;
    if (!pathFree(world, raw, res)) {
      return finish(PlanStatus::NoPath, "the planner's path failed the collision re-check");
    }
  }
  fillGeometry(result);
  return finish(PlanStatus::Solved, "");
}

std::optional<std::size_t> GlobalPlanner::firstInvalidSegment(const maps::CollisionWorld& world,
                                                              const GlobalPlan& plan,
                                                              std::size_t from_index) const {
  return world.firstInvalidSegment(plan.waypoints_m, from_index, params_.validity_resolution_m);
}

}  // namespace hero::planners
