// The global planner over the test tunnel's ground-truth map (4 m wide, y in [-2, 2]; 3 m high,
// z in [0, 3]; along +x to x = 30, then 15 m at 30 degrees to (42.99, 7.5)), over hand-made maps
// (a thin wall, a sealed pocket) and over the recorded geb079 OctoMap.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "planners/global/global_planner.hpp"
#include "sim/ground_truth/ground_truth_octomap.hpp"
#include "tests/support/data_dir.hpp"

namespace hero::planners {
namespace {

const sim::MineWorld& tunnel() {
  static const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
  return world;
}

std::shared_ptr<const octomap::OcTree> tunnelMap() {
  static const std::shared_ptr<const octomap::OcTree> tree(sim::groundTruthOctree(tunnel()));
  return tree;
}

void addBox(octomap::OcTree& tree, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
            bool occupied) {
  const double r = tree.getResolution();
  for (double z = lo.z() + 0.5 * r; z < hi.z(); z += r) {
    for (double y = lo.y() + 0.5 * r; y < hi.y(); y += r) {
      for (double x = lo.x() + 0.5 * r; x < hi.x(); x += r) {
        if (occupied) {
          tree.setNodeValue(x, y, z, tree.getClampingThresMaxLog());
        } else {
          tree.setNodeValue(x, y, z, tree.getClampingThresMinLog());
        }
      }
    }
  }
}

// Inside the bent part of the tunnel, 10 m past the bend, mid-height.
const Eigen::Vector3d kStart(5.0, 0.0, 1.5);
const Eigen::Vector3d kGoalPastBend(38.66, 5.0, 1.5);

// Every segment free when checked on its own at a fine step, and the vehicle's centre farther
// from the true rock than its radius all along (the world's analytic signed distance).
void expectSafe(const GlobalPlan& plan, const maps::CollisionWorld& world,
                const sim::MineWorld* truth) {
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  ASSERT_GE(plan.waypoints_m.size(), 2u);
  ASSERT_EQ(plan.yaw_rad.size(), plan.waypoints_m.size());
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < plan.waypoints_m.size(); ++i) {
    const Eigen::Vector3d a = plan.waypoints_m[i], b = plan.waypoints_m[i + 1];
    EXPECT_TRUE(world.motionFree(a, b, 0.02)) << "segment " << i;
    length += (b - a).norm();
    const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / std::max(n, 1));
      ASSERT_TRUE(world.stateFreeExact(p)) << "segment " << i << " at " << p.transpose();
      if (truth != nullptr) {
        ASSERT_GT(truth->signedDistance(p), world.params().vehicle.radius_m) << p.transpose();
      }
    }
    if ((b - a).head<2>().norm() > 1e-6) {
      EXPECT_NEAR(plan.yaw_rad[i], std::atan2((b - a).y(), (b - a).x()), 1e-9) << i;
    }
  }
  EXPECT_NEAR(plan.length_m, length, 1e-9);
}

TEST(GlobalPlanner, PlansAroundTheBendWithEverySegmentFree) {
  const maps::CollisionWorld world(tunnelMap(), {});
  ASSERT_FALSE(world.motionFree(kStart, kGoalPastBend, 0.1));  // no line of sight
  const GlobalPlanner planner;
  const GlobalPlan plan = planner.plan(world, kStart, kGoalPastBend);
  expectSafe(plan, world, &tunnel());
  EXPECT_GE(plan.waypoints_m.size(), 3u);
  EXPECT_EQ(plan.waypoints_m.front(), kStart);
  EXPECT_EQ(plan.waypoints_m.back(), kGoalPastBend);
  // Simplified: close to the shortest way round the inner corner (about 25 m + 10 m).
  EXPECT_GT(plan.length_m, (kGoalPastBend - kStart).norm());
  EXPECT_LT(plan.length_m, 40.0);
  EXPECT_GT(plan.planning_time_s, 0.0);
}

TEST(GlobalPlanner, TheSameSeedGivesTheSamePath) {
  const maps::CollisionWorld world(tunnelMap(), {});
  GlobalPlannerParams params;
  params.seed = 42;
  const GlobalPlan a = GlobalPlanner(params).plan(world, kStart, kGoalPastBend);
  const GlobalPlan b = GlobalPlanner(params).plan(world, kStart, kGoalPastBend);
  ASSERT_EQ(a.status, PlanStatus::Solved);
  ASSERT_EQ(a.waypoints_m.size(), b.waypoints_m.size());
  for (std::size_t i = 0; i < a.waypoints_m.size(); ++i) {
    EXPECT_EQ(a.waypoints_m[i], b.waypoints_m[i]) << i;
  }
}

TEST(GlobalPlanner, AsymptoticallyOptimalOptionsAlsoGiveFreePaths) {
  const maps::CollisionWorld world(tunnelMap(), {});
  for (const GlobalAlgorithm algorithm :
       {GlobalAlgorithm::InformedRRTstar, GlobalAlgorithm::BITstar}) {
    GlobalPlannerParams params;
    params.algorithm = algorithm;
    params.time_budget_s = 0.5;  // anytime: all of it is used
    const GlobalPlan plan = GlobalPlanner(params).plan(world, kStart, kGoalPastBend);
    expectSafe(plan, world, &tunnel());
    EXPECT_LT(plan.length_m, 45.0);
  }
}

// A 0.2 m wall across a free corridor, in bounds 100 m wide: OMPL's default motion check (1% of
// the extent) steps over it; checks in metres must not.
TEST(GlobalPlanner, AThinWallIsNotCrossed) {
  auto tree = std::make_shared<octomap::OcTree>(0.2);
  addBox(*tree, {0.0, -2.0, 0.0}, {20.0, 2.0, 3.0}, false);
  addBox(*tree, {10.0, -2.0, 0.0}, {10.2, 2.0, 3.0}, true);
  tree->updateInnerOccupancy();
  maps::CollisionWorldParams wp;
  wp.vehicle.radius_m = 0.1;
  wp.margin_m = 0.0;
  wp.bounds_m = maps::AlignedBox{{-40.0, -50.0, -50.0}, {60.0, 50.0, 50.0}};
  const maps::CollisionWorld world(tree, wp);
  const Eigen::Vector3d a(5.0, 0.0, 1.5), b(15.5, 0.0, 1.5);
  ASSERT_TRUE(world.stateFree(a));
  ASSERT_TRUE(world.stateFree(b));
  ASSERT_TRUE(world.motionFree(a, b, 1.5));   // a coarse step jumps the wall...
  ASSERT_FALSE(world.motionFree(a, b, 0.1));  // ...a fine one does not
  GlobalPlannerParams params;
  params.time_budget_s = 0.3;
  const GlobalPlan plan = GlobalPlanner(params).plan(world, a, b);
  EXPECT_EQ(plan.status, PlanStatus::NoPath) << plan.waypoints_m.size();
  EXPECT_TRUE(plan.waypoints_m.empty());

  // With a door in the wall the same planner goes through it (bounds: the known box).
  wp.bounds_m.reset();
  auto door = std::make_shared<octomap::OcTree>(*tree);
  addBox(*door, {10.0, -1.0, 0.6}, {10.2, 1.0, 2.4}, false);
  door->updateInnerOccupancy();
  const maps::CollisionWorld open(door, wp);
  const GlobalPlan through = GlobalPlanner(params).plan(open, a, b);
  expectSafe(through, open, nullptr);
}

TEST(GlobalPlanner, AnUnreachableGoalEndsAsNoPathWithinTheBudget) {
  // A free pocket sealed in unknown rock beside the tunnel.
  auto tree = std::make_shared<octomap::OcTree>(*tunnelMap());
  addBox(*tree, {10.0, 6.0, 0.0}, {14.0, 10.0, 3.0}, false);
  tree->updateInnerOccupancy();
  const maps::CollisionWorld world(tree, {});
  const Eigen::Vector3d pocket(12.0, 8.0, 1.5);
  ASSERT_TRUE(world.stateFree(pocket));
  GlobalPlannerParams params;
  params.time_budget_s = 0.2;
  params.max_iterations = 0;  // the wall time alone
  const GlobalPlan plan = GlobalPlanner(params).plan(world, kStart, pocket);
  EXPECT_EQ(plan.status, PlanStatus::NoPath);
  EXPECT_NE(plan.reason.find("time budget"), std::string::npos) << plan.reason;
  // The budget is honoured (generously: this checks the stop, not the speed).
  EXPECT_LT(plan.planning_time_s, params.time_budget_s + 1.0);
}

TEST(GlobalPlanner, AnUnreachableGoalEndsAfterTheSameIterationsWhateverTheClock) {
  // The same sealed pocket: with a generous wall time the search stops after max_iterations, the
  // same count on a fast machine and on a loaded one (a campaign's runs under GNU parallel and
  // under `hero campaign -j 2` must plan alike).
  auto tree = std::make_shared<octomap::OcTree>(*tunnelMap());
  addBox(*tree, {10.0, 6.0, 0.0}, {14.0, 10.0, 3.0}, false);
  tree->updateInnerOccupancy();
  const maps::CollisionWorld world(tree, {});
  GlobalPlannerParams params;
  params.time_budget_s = 60.0;
  params.max_iterations = 3'000;
  const GlobalPlan a = GlobalPlanner(params).plan(world, kStart, {12.0, 8.0, 1.5});
  const GlobalPlan b = GlobalPlanner(params).plan(world, kStart, {12.0, 8.0, 1.5});
  EXPECT_EQ(a.status, PlanStatus::NoPath);
  EXPECT_EQ(a.reason, "no path found within 3000 iterations");
  EXPECT_EQ(a.iterations, 3'001u);
  EXPECT_EQ(b.iterations, a.iterations);
  EXPECT_LT(a.planning_time_s, 30.0);
}

TEST(GlobalPlanner, ARealPlanNeedsFarFewerIterationsThanTheCap) {
  const maps::CollisionWorld world(tunnelMap(), {});
  const GlobalPlan plan = GlobalPlanner().plan(world, kStart, kGoalPastBend);
  ASSERT_EQ(plan.status, PlanStatus::Solved);
  std::printf("around the bend: %llu iterations (cap %llu)\n",
              static_cast<unsigned long long>(plan.iterations),
              static_cast<unsigned long long>(GlobalPlannerParams{}.max_iterations));
  EXPECT_GT(plan.iterations, 0u);
  EXPECT_LT(plan.iterations * 10, GlobalPlannerParams{}.max_iterations);
}

TEST(GlobalPlanner, InvalidStartsAndGoalsAreReportedAsSuch) {
  const maps::CollisionWorld world(tunnelMap(), {});
  GlobalPlannerParams no_recovery;
  no_recovery.start_recovery_radius_m = 0.0;
  const GlobalPlanner planner(no_recovery);
  const Eigen::Vector3d in_rock(10.0, 2.3, 1.5), near_wall(10.0, 1.7, 1.5);
  const Eigen::Vector3d outside(10.0, 0.0, 100.0), nan(NAN, 0.0, 1.5);
  EXPECT_EQ(planner.plan(world, in_rock, kGoalPastBend).status, PlanStatus::StartInvalid);
  EXPECT_EQ(planner.plan(world, near_wall, kGoalPastBend).status, PlanStatus::StartInvalid);
  // With the default recovery, the rock (0.3 m into the wall) stays invalid: no free state is
  // within 0.6 m of it.
  const GlobalPlan rock = GlobalPlanner{}.plan(world, in_rock, kGoalPastBend);
  EXPECT_EQ(rock.status, PlanStatus::StartInvalid);
  EXPECT_NE(rock.reason.find("no free state within"), std::string::npos) << rock.reason;
  EXPECT_EQ(planner.plan(world, nan, kGoalPastBend).status, PlanStatus::StartInvalid);
  EXPECT_EQ(planner.plan(world, kStart, in_rock).status, PlanStatus::GoalInvalid);
  const GlobalPlan out = planner.plan(world, kStart, outside);
  EXPECT_EQ(out.status, PlanStatus::GoalInvalid);
  EXPECT_NE(out.reason.find("outside the planning bounds"), std::string::npos) << out.reason;
  EXPECT_EQ(toString(out.status), "GoalInvalid");
}

// A vehicle hovering 0.3 m from the wall, inside the collision world's clearance (where a wall
// follower or a drift can leave it): the plan backs off to the nearest free state first instead of
// refusing the start (a junction in mine_entrance: "start ... is in collision (or too close to
// unknown space)", and the mission landed 59 m from home).
TEST(GlobalPlanner, AStartTooCloseToTheWallIsRecoveredByAShortBackOff) {
  const maps::CollisionWorld world(tunnelMap(), {});
  const Eigen::Vector3d near_wall(10.0, 1.7, 1.5);
  ASSERT_FALSE(world.stateFree(near_wall));
  const GlobalPlan plan = GlobalPlanner{}.plan(world, near_wall, kGoalPastBend);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  ASSERT_GE(plan.waypoints_m.size(), 3u);
  EXPECT_TRUE(plan.waypoints_m.front().isApprox(near_wall));
  const Eigen::Vector3d backed_off = plan.waypoints_m[1];
  EXPECT_TRUE(world.stateFree(backed_off));
  EXPECT_LE((backed_off - near_wall).norm(), 0.6 + 1e-9);
  EXPECT_LT(backed_off.y(), near_wall.y()) << "away from the wall";
  EXPECT_NE(plan.reason.find("backed off"), std::string::npos) << plan.reason;
  // From the free state on, the path is free as any other.
  const std::vector<Eigen::Vector3d> rest(plan.waypoints_m.begin() + 1, plan.waypoints_m.end());
  EXPECT_FALSE(world.firstInvalidSegment(rest, 0, 0.05).has_value());
}

// Home recorded 0.3 m from the wall (or a map that a re-init left a little off near it): the plan
// ends at the nearest free state instead of refusing the goal.
TEST(GlobalPlanner, AGoalTooCloseToTheWallIsReplacedByTheNearestFreeState) {
  const maps::CollisionWorld world(tunnelMap(), {});
  const Eigen::Vector3d near_wall(10.0, 1.7, 1.5);
  ASSERT_FALSE(world.stateFree(near_wall));
  const GlobalPlan plan = GlobalPlanner{}.plan(world, kStart, near_wall);
  ASSERT_EQ(plan.status, PlanStatus::Solved) << plan.reason;
  const Eigen::Vector3d end = plan.waypoints_m.back();
  EXPECT_TRUE(world.stateFree(end));
  EXPECT_LE((end - near_wall).norm(), 0.6 + 1e-9);
  EXPECT_LT(end.y(), near_wall.y()) << "away from the wall";
  EXPECT_NE(plan.reason.find("the path ends"), std::string::npos) << plan.reason;
  EXPECT_FALSE(world.firstInvalidSegment(plan.waypoints_m, 0, 0.05).has_value());
  // Without the recovery the goal is refused.
  GlobalPlannerParams strict;
  strict.goal_recovery_radius_m = 0.0;
  EXPECT_EQ(GlobalPlanner(strict).plan(world, kStart, near_wall).status, PlanStatus::GoalInvalid);
}

TEST(GlobalPlanner, AnObstacleAddedOnThePathIsReportedByThePathCheck) {
  const maps::CollisionWorld world(tunnelMap(), {});
  const GlobalPlanner planner;
  const GlobalPlan plan = planner.plan(world, kStart, kGoalPastBend);
  ASSERT_EQ(plan.status, PlanStatus::Solved);
  ASSERT_GE(plan.waypoints_m.size(), 3u);
  EXPECT_EQ(planner.firstInvalidSegment(world, plan, 0), std::nullopt);

  // A rock fall in the middle of the last segment (the leg past the bend).
  const std::size_t last = plan.waypoints_m.size() - 2;
  const Eigen::Vector3d mid = 0.5 * (plan.waypoints_m[last] + plan.waypoints_m[last + 1]);
  auto fallen = std::make_shared<octomap::OcTree>(*tunnelMap());
  addBox(*fallen, mid - Eigen::Vector3d::Constant(0.3), mid + Eigen::Vector3d::Constant(0.3), true);
  fallen->updateInnerOccupancy();
  const maps::CollisionWorld changed(fallen, {});
  EXPECT_EQ(planner.firstInvalidSegment(changed, plan, 0), std::optional<std::size_t>(last));
  EXPECT_EQ(planner.firstInvalidSegment(changed, plan, last + 1), std::nullopt);
  // Replanning in the changed world goes round the fall.
  const GlobalPlan again = planner.plan(changed, kStart, kGoalPastBend);
  expectSafe(again, changed, nullptr);
}

TEST(GlobalPlanner, InvalidParametersAreRejectedByName) {
  auto expectMessage = [](const GlobalPlannerParams& params, const std::string& field) {
    try {
      const GlobalPlanner planner(params);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  GlobalPlannerParams p;
  p.time_budget_s = 0.0;
  expectMessage(p, "time_budget_s");
  p = {};
  p.max_iterations = 2'000'000'000;
  expectMessage(p, "max_iterations");
  p = {};
  p.validity_resolution_m = -0.1;
  expectMessage(p, "validity_resolution_m");
  p = {};
  p.range_m = NAN;
  expectMessage(p, "range_m");
}

// The recorded geb079 map (a corridor of building 079, 8 cm voxels, scanned: its free space has
// unseen gaps, so unknown counts as free here). From the corridor's west part through the door
// at x = 0.3 m in its north wall into the room behind it; the wall blocks the straight line.
TEST(GlobalPlanner, PlansThroughTheRecordedGeb079Map) {
  HERO_REQUIRE_DATA_PATH(path, "octomap/geb079.bt");
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  ASSERT_TRUE(tree->readBinary(path));
  maps::CollisionWorldParams wp;
  wp.vehicle.radius_m = 0.3;
  wp.margin_m = 0.1;
  wp.unknown_is_occupied = false;
  const maps::CollisionWorld world(tree, wp);
  const Eigen::Vector3d start(-4.0, -0.2, 1.0), goal(1.97, 4.96, 1.36);
  ASSERT_TRUE(world.stateFree(start));
  ASSERT_TRUE(world.stateFree(goal));
  ASSERT_FALSE(world.motionFree(start, goal, 0.05));
  GlobalPlannerParams params;
  params.validity_resolution_m = 0.05;
  const GlobalPlan plan = GlobalPlanner(params).plan(world, start, goal);
  expectSafe(plan, world, nullptr);
}

}  // namespace
}  // namespace hero::planners
