#include "planners/exploration/exploration_planner.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hero::planners {

namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok) {
    throw std::invalid_argument(std::string("ExplorationParams.") + field + ": expected " +
                                expected);
  }
}

// How much longer than the straight line a path home through a mine is assumed to be when no path
// could be planned.
constexpr double kDetourFactor = 1.5;

struct Candidate {
  Eigen::Vector3d p_world;
  double yaw_rad;
  int cluster_id;
  double gain;
  double estimate;  // utility with the straight-line distance (an upper bound of the real one)
};

}  // namespace

void validate(const ExplorationParams& p) {
  require(std::isfinite(p.distance_decay_per_m) && p.distance_decay_per_m >= 0.0,
          "distance_decay_per_m", ">= 0");
  require(std::isfinite(p.min_gain_voxels) && p.min_gain_voxels >= 0.0, "min_gain_voxels", ">= 0");
  require(p.candidates_planned >= 1 && p.candidates_planned <= 64, "candidates_planned", "1 .. 64");
  require(std::isfinite(p.max_duration_s) && p.max_duration_s >= 0.0, "max_duration_s",
          ">= 0 (0: no limit)");
  require(std::isfinite(p.nominal_speed_m_s) && p.nominal_speed_m_s > 0.0, "nominal_speed_m_s",
          "> 0");
  require(std::isfinite(p.home_reserve_s) && p.home_reserve_s >= 0.0, "home_reserve_s", ">= 0");
  require(p.battery_return_fraction >= 0.0 && p.battery_return_fraction <= 1.0,
          "battery_return_fraction", "0 .. 1");
  require(std::isfinite(p.unreachable_forget_s) && p.unreachable_forget_s >= 0.0,
          "unreachable_forget_s", ">= 0");
  require(std::isfinite(p.unreachable_radius_m) && p.unreachable_radius_m >= 0.0,
          "unreachable_radius_m", ">= 0");
}

const char* toString(ExplorationDecision::Kind kind) {
  switch (kind) {
    case ExplorationDecision::Kind::Frontier:
      return "Frontier";
    case ExplorationDecision::Kind::ReturnHome:
      return "ReturnHome";
    case ExplorationDecision::Kind::Done:
      return "Done";
    case ExplorationDecision::Kind::NoneReachable:
      return "NoneReachable";
  }
  return "?";
}

ExplorationPlanner::ExplorationPlanner(const ExplorationParams& params, GlobalPlanner planner)
    : params_(params), planner_(std::move(planner)) {
  validate(params_);
}

void ExplorationPlanner::start(const Eigen::Vector3d& home_world, TimeUs now_us) {
  if (!home_world.allFinite()) throw std::invalid_argument("ExplorationPlanner: home not finite");
  home_world_ = home_world;
  start_us_ = now_us;
  started_ = true;
  skipped_.clear();
}

bool ExplorationPlanner::budgetCovers(TimeUs now_us, const Eigen::Vector3d& p_world) const {
  if (params_.max_duration_s <= 0.0 || !started_) return true;
  const double home_s = kDetourFactor * (home_world_ - p_world).norm() / params_.nominal_speed_m_s;
  return toSeconds(now_us - start_us_) + home_s + params_.home_reserve_s < params_.max_duration_s;
}

void ExplorationPlanner::markUnreachable(const Eigen::Vector3d& target_world, TimeUs now_us) {
  skipped_.push_back({target_world, now_us + fromSeconds(params_.unreachable_forget_s)});
}

bool ExplorationPlanner::skipped(const Eigen::Vector3d& p, TimeUs now_us) const {
  return std::any_of(skipped_.begin(), skipped_.end(), [&](const Skipped& s) {
    return s.until_us > now_us && (s.p_world - p).norm() <= params_.unreachable_radius_m;
  });
}

ExplorationDecision ExplorationPlanner::next(TimeUs now_us, const Eigen::Vector3d& p_world,
                                             std::span<const maps::FrontierCluster> clusters,
                                             const maps::CollisionWorld& world,
                                             double battery_fraction) {
  if (!started_) throw std::logic_error("ExplorationPlanner::next before start()");
  std::erase_if(skipped_, [&](const Skipped& s) { return s.until_us <= now_us; });

  ExplorationDecision d;
  const auto goHome = [&](std::string reason, GlobalPlan home_plan) {
    d.kind = ExplorationDecision::Kind::ReturnHome;
    d.reason = std::move(reason);
    d.target_world = home_world_;
    d.plan = std::move(home_plan);
    return d;
  };

  if (std::isfinite(battery_fraction) && battery_fraction <= params_.battery_return_fraction) {
    return goHome("battery at " + std::to_string(battery_fraction) + " (return at " +
                      std::to_string(params_.battery_return_fraction) + ")",
                  planner_.plan(world, p_world, home_world_));
  }
  if (params_.max_duration_s > 0.0) {
    GlobalPlan home_plan = planner_.plan(world, p_world, home_world_);
    ++d.plans_made;
    const double home_m = home_plan.status == PlanStatus::Solved
                              ? home_plan.length_m
                              : kDetourFactor * (home_world_ - p_world).norm();
    const double needed_s = home_m / params_.nominal_speed_m_s + params_.home_reserve_s;
    const double elapsed_s = toSeconds(now_us - start_us_);
    // (budgetCovers too: the test a leg in flight is cut short by, so that a cut leg is not
    // followed by another frontier)
    if (elapsed_s + needed_s >= params_.max_duration_s || !budgetCovers(now_us, p_world)) {
      return goHome("time budget: " + std::to_string(elapsed_s) + " s flown, " +
                        std::to_string(needed_s) + " s needed home, budget " +
                        std::to_string(params_.max_duration_s) + " s",
                    std::move(home_plan));
    }
  }

  std::vector<Candidate> candidates;
  for (const maps::FrontierCluster& c : clusters) {
    for (const maps::FrontierViewpoint& v : c.viewpoints) {
      const double gain = static_cast<double>(v.gain_unknown_voxels);
      if (gain < params_.min_gain_voxels || skipped(v.p_world, now_us)) continue;
      if (!world.stateFree(v.p_world)) continue;  // not where this vehicle fits (no plan needed)
      const double dist = (v.p_world - p_world).norm();
      candidates.push_back({v.p_world, v.yaw_rad, c.id, gain,
                            gain * std::exp(-params_.distance_decay_per_m * dist)});
    }
  }
  d.candidates_considered = candidates.size();
  if (candidates.empty()) {
    d.kind = ExplorationDecision::Kind::Done;
    d.reason = "no frontier viewpoint with a gain of at least " +
               std::to_string(params_.min_gain_voxels) + " unknown voxels";
    return d;
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.estimate > b.estimate; });

  // Plan to the most promising candidates until candidates_planned have a path, or the next one's
  // straight-line estimate cannot beat the best planned utility (a path is never shorter). (A leg
  // need not fit the time budget whole: the mobility stack cuts it short, budgetCovers.)
  int solved = 0;
  bool found = false;
  for (const Candidate& c : candidates) {
    if (solved >= params_.candidates_planned || (found && c.estimate <= d.utility)) break;
    if (d.plans_made >= static_cast<std::size_t>(3 * params_.candidates_planned) + 1) break;
    GlobalPlan plan = planner_.plan(world, p_world, c.p_world);
    ++d.plans_made;
    if (plan.status != PlanStatus::Solved) {
      markUnreachable(c.p_world, now_us);
      continue;
    }
    ++solved;
    const double utility = c.gain * std::exp(-params_.distance_decay_per_m * plan.length_m);
    if (!found || utility > d.utility) {
      found = true;
      d.kind = ExplorationDecision::Kind::Frontier;
      d.target_world = c.p_world;
      d.yaw_rad = c.yaw_rad;
      d.cluster_id = c.cluster_id;
      d.gain_voxels = c.gain;
      d.utility = utility;
      d.plan = std::move(plan);
    }
  }
  if (!found) {
    d.kind = ExplorationDecision::Kind::NoneReachable;
    d.reason = std::to_string(d.plans_made) + " frontier viewpoints planned, none reachable";
    return d;
  }
  d.reason = "frontier cluster " + std::to_string(d.cluster_id) + ": gain " +
             std::to_string(static_cast<long>(d.gain_voxels)) + " voxels, path " +
             std::to_string(d.plan.length_m) + " m";
  return d;
}

}  // namespace hero::planners
