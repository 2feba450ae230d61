// The exploration planner on a map built from simulated scans of the start of the test tunnel
// (walls y = +-2, floor z = 0, ceiling z = 3, closed at x = 0, straight to x = 30 then a bend):
// it picks the frontier ahead with a path that stays in free space, turns home when the time or
// the battery budget runs out, skips targets the navigator could not reach, and is done when no
// frontier is left.
#include "planners/exploration/exploration_planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/maps/occupancy/sim_scans.hpp"

namespace hero::planners {
namespace {

using Eigen::Vector3d;
using Kind = ExplorationDecision::Kind;
using ::testing::HasSubstr;

const sim::MineWorld& tunnel() {
  static const sim::MineWorld w =
      sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
  return w;
}

// The map after flying in from the closed end to x = 7 m, its frontier clusters, and the
// collision world of its snapshot with the free bubble at the vehicle.
struct Explored {
  maps::OccupancyMap map;
  // Viewpoints need the clearance the collision world checks: its sphere plus margin.
  maps::FrontierTracker tracker{[] {
    maps::FrontierParams f;
    f.vehicle_radius_m =
        maps::CollisionWorldParams{}.vehicle.radius_m + maps::CollisionWorldParams{}.margin_m;
    return f;
  }()};
  std::vector<maps::FrontierCluster> clusters;
  std::unique_ptr<maps::CollisionWorld> world;
  Vector3d vehicle{7.0, 0.0, 1.4};

  Explored() {
    maps::test::SimScanner scanner(tunnel(), {}, 5);
    for (double x = 2.0; x <= vehicle.x() + 1e-9; x += 0.1) {
      scanner.scan(maps::test::bodyPose({x, 0.0, 1.4}));
      tracker.update(map,
                     map.insertScan(scanner.cloud(), scanner.T_world_sensor()).updated_box_world);
    }
    clusters = tracker.clusters(map);
    maps::CollisionWorldParams p;
    p.free_bubble_center_m = vehicle;
    world = std::make_unique<maps::CollisionWorld>(
        std::shared_ptr<const octomap::OcTree>(map.snapshot()), p);
  }
};

const Explored& explored() {
  static const Explored e;
  return e;
}

ExplorationPlanner planner(ExplorationParams params = {}) {
  return ExplorationPlanner(params, GlobalPlanner{});
}

TEST(ExplorationPlanner, PicksTheFrontierAheadWithAPathThroughFreeSpace) {
  const Explored& e = explored();
  ASSERT_FALSE(e.clusters.empty());
  ExplorationPlanner p = planner();
  p.start({2.0, 0.0, 1.4}, 0);
  const ExplorationDecision d = p.next(10'000'000, e.vehicle, e.clusters, *e.world);
  ASSERT_EQ(d.kind, Kind::Frontier) << d.reason;
  EXPECT_GT(d.target_world.x(), e.vehicle.x() + 3.0);  // down the tunnel, towards the bend
  EXPECT_GT(d.gain_voxels, p.params().min_gain_voxels);
  EXPECT_GT(d.utility, 0.0);
  EXPECT_LE(d.utility, d.gain_voxels);
  ASSERT_EQ(d.plan.status, PlanStatus::Solved);
  EXPECT_TRUE(d.plan.waypoints_m.front().isApprox(e.vehicle));
  EXPECT_TRUE(d.plan.waypoints_m.back().isApprox(d.target_world));
  // Independently of the collision world: every point along the path is clear of the rock.
  for (std::size_t i = 1; i < d.plan.waypoints_m.size(); ++i) {
    const Vector3d a = d.plan.waypoints_m[i - 1];
    const Vector3d b = d.plan.waypoints_m[i];
    for (double s = 0.0; s <= 1.0; s += 0.02) {
      EXPECT_GT(tunnel().signedDistance(a + s * (b - a)), 0.4) << (a + s * (b - a)).transpose();
    }
  }
  EXPECT_GE(d.plans_made, 1u);
  EXPECT_THAT(d.reason, HasSubstr("frontier cluster"));
}

TEST(ExplorationPlanner, TurnsHomeWhenTheTimeLeftOnlyCoversTheFlightHome) {
  const Explored& e = explored();
  ExplorationParams params;
  params.max_duration_s = 100.0;
  params.nominal_speed_m_s = 0.5;
  params.home_reserve_s = 30.0;
  ExplorationPlanner p = planner(params);
  p.start({2.0, 0.0, 1.4}, 0);
  // 5 m home at 0.5 m/s + 30 s reserve = 40 s planned, 45 s as the straight line x 1.5: at 50 s
  // flown there is time, at 56 s not.
  EXPECT_EQ(p.next(50'000'000, e.vehicle, e.clusters, *e.world).kind, Kind::Frontier);
  const ExplorationDecision d = p.next(56'000'000, e.vehicle, e.clusters, *e.world);
  ASSERT_EQ(d.kind, Kind::ReturnHome);
  EXPECT_TRUE(d.target_world.isApprox(Vector3d(2.0, 0.0, 1.4)));
  EXPECT_EQ(d.plan.status, PlanStatus::Solved);
  EXPECT_THAT(d.reason, HasSubstr("time budget"));
}

// A leg in flight is checked too: the budget covers the flight home from where the vehicle is
// (straight line x 1.5 at the nominal speed, plus the reserve) or the leg is cut short.
TEST(ExplorationPlanner, TheBudgetCoversTheFlightHomeFromWhereTheVehicleIs) {
  ExplorationParams params;
  params.max_duration_s = 100.0;
  params.nominal_speed_m_s = 0.5;
  params.home_reserve_s = 30.0;
  ExplorationPlanner p = planner(params);
  EXPECT_TRUE(p.budgetCovers(0, Vector3d(50.0, 0.0, 1.4))) << "not started: no budget yet";
  p.start({2.0, 0.0, 1.4}, 0);
  // 10 m out: 1.5 x 10 m / 0.5 m/s = 30 s home + 30 s reserve = 60 s.
  EXPECT_TRUE(p.budgetCovers(39'000'000, Vector3d(12.0, 0.0, 1.4)));
  EXPECT_FALSE(p.budgetCovers(41'000'000, Vector3d(12.0, 0.0, 1.4)));
  EXPECT_TRUE(planner().budgetCovers(1'000'000'000, Vector3d(99.0, 0.0, 1.4))) << "no budget";
}

TEST(ExplorationPlanner, TurnsHomeOnALowBattery) {
  const Explored& e = explored();
  ExplorationPlanner p = planner();
  p.start({2.0, 0.0, 1.4}, 0);
  EXPECT_EQ(p.next(0, e.vehicle, e.clusters, *e.world, 0.5).kind, Kind::Frontier);
  const ExplorationDecision d = p.next(0, e.vehicle, e.clusters, *e.world, 0.2);
  EXPECT_EQ(d.kind, Kind::ReturnHome);
  EXPECT_THAT(d.reason, HasSubstr("battery"));
}

TEST(ExplorationPlanner, SkipsATargetTheNavigatorCouldNotReachForAWhile) {
  const Explored& e = explored();
  ExplorationParams params;
  params.unreachable_forget_s = 60.0;
  ExplorationPlanner p = planner(params);
  p.start({2.0, 0.0, 1.4}, 0);
  const ExplorationDecision first = p.next(0, e.vehicle, e.clusters, *e.world);
  ASSERT_EQ(first.kind, Kind::Frontier);
  p.markUnreachable(first.target_world, 0);
  const ExplorationDecision second = p.next(1'000'000, e.vehicle, e.clusters, *e.world);
  if (second.kind == Kind::Frontier) {
    EXPECT_GT((second.target_world - first.target_world).norm(), params.unreachable_radius_m);
  } else {
    EXPECT_EQ(second.kind, Kind::Done);  // it was the only viewpoint worth a flight
  }
  // Forgotten after unreachable_forget_s.
  const ExplorationDecision later = p.next(61'000'000, e.vehicle, e.clusters, *e.world);
  ASSERT_EQ(later.kind, Kind::Frontier);
  EXPECT_TRUE(later.target_world.isApprox(first.target_world));
}

TEST(ExplorationPlanner, IsDoneWhenNoFrontierIsWorthAFlight) {
  const Explored& e = explored();
  ExplorationPlanner p = planner();
  p.start({2.0, 0.0, 1.4}, 0);
  EXPECT_EQ(p.next(0, e.vehicle, {}, *e.world).kind, Kind::Done);
  ExplorationParams greedy;
  greedy.min_gain_voxels = 1e9;
  ExplorationPlanner q = planner(greedy);
  q.start({2.0, 0.0, 1.4}, 0);
  const ExplorationDecision d = q.next(0, e.vehicle, e.clusters, *e.world);
  EXPECT_EQ(d.kind, Kind::Done);
  EXPECT_EQ(d.candidates_considered, 0u);
}

TEST(ExplorationPlanner, ReportsNoneReachableWhenNoViewpointHasAPath) {
  const Explored& e = explored();
  // A viewpoint in the unknown rock behind the wall, made acceptable as a state by a free bubble
  // there: it has gain, but no path leads to it.
  const Vector3d sealed_vp(10.0, 6.0, 1.4);
  maps::CollisionWorldParams cp;
  cp.free_bubble_center_m = sealed_vp;
  cp.free_bubble_radius_m = 1.5;
  cp.bounds_m = maps::AlignedBox{Vector3d(-5.0, -10.0, -1.0), Vector3d(40.0, 10.0, 5.0)};
  const maps::CollisionWorld world(std::shared_ptr<const octomap::OcTree>(e.map.snapshot()), cp);
  ASSERT_TRUE(world.stateFree(sealed_vp));
  std::vector<maps::FrontierCluster> sealed(1);
  sealed[0].viewpoints.push_back({sealed_vp, 0.0, 500});
  ExplorationPlanner p = planner();
  p.start({2.0, 0.0, 1.4}, 0);
  const ExplorationDecision d = p.next(0, {9.0, 0.0, 1.4}, sealed, world);
  EXPECT_EQ(d.kind, Kind::NoneReachable) << d.reason;
  EXPECT_EQ(d.plans_made, 1u);
  // ... and the target is now skipped: nothing is left to try.
  EXPECT_EQ(p.next(0, {9.0, 0.0, 1.4}, sealed, world).kind, Kind::Done);
}

TEST(ExplorationPlanner, RejectsBadParamsAndUseBeforeStart) {
  ExplorationParams bad;
  bad.nominal_speed_m_s = 0.0;
  try {
    planner(bad);
    FAIL() << "accepted a zero speed";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("nominal_speed_m_s"));
  }
  bad = {};
  bad.battery_return_fraction = 1.5;
  EXPECT_THROW(planner(bad), std::invalid_argument);
  ExplorationPlanner p = planner();
  EXPECT_THROW(p.next(0, Vector3d::Zero(), {}, *explored().world), std::logic_error);
  EXPECT_THROW(p.start(Vector3d(NAN, 0, 0), 0), std::invalid_argument);
}

}  // namespace
}  // namespace hero::planners
