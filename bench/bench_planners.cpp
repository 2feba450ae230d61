// Global planning and its collision world.
//
// BM_PlanGlobal/0: about 50 m through the mine_entrance ground-truth map (0.2 m voxels), from the
// adit's second leg, 25 m before junction j1, into the north branch 25 m past it (start
// (225, 0.96, -3.4), goal (266, 19.2, -4.25), both mid-height on the centreline; the corner at j1
// hides the goal). Default planner (RRTConnect + simplification, 0.1 m checks) and world (sphere
// 0.4 m + 0.2 m margin, unknown occupied, bounds = the map's known box). Each iteration uses the
// next seed, so the figure covers many sampling sequences. Target: median below 50 ms.
// BM_PlanGlobal/1: about 55 m through the recorded geb079 map (8 cm voxels, unknown free, sphere
// 0.25 + 0.1 m, 0.05 m checks), from the corridor's east end (26.2, 0.6, 1.4) to a room south of
// the corridor at (1.6, -2.7, 1.3). The corridor is narrowed at x = 11.4 m (free centres only for
// spheres up to about 0.38 m in all, hence 0.25 + 0.1 rather than the door scenario's 0.3 + 0.1),
// and the goal room's door is too narrow even for that, so the plan runs west along the corridor
// and then around the building's west end through unmapped space, which this world counts as
// free. The scanned free space spans only about 34 m for this sphere, so no 50 m plan in geb079
// stays inside it.
// BM_PlanGlobal/2: geb079 with sphere 0.3 + 0.1 m, from the corridor (-4, -0.2, 1) through a door
// to (1.97, 4.96, 1.36) (9.3 m). Both geb079 arguments are skipped when the data is absent.
// BM_CollisionSnapshot/<map>: building the collision world (FCL octree + clearance grid) from a
// snapshot, /<map>/1 including the copy of the map the snapshot is; /1 is geb079 with the door
// scenario's world (sphere 0.3 + 0.1 m).
// BM_CollisionQuery/<exact>: one stateFree in the mine_entrance world at random points within
// 2.5 m of the adit's centreline, with the clearance grid (0) or by the exact FCL test (1).
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "planners/global/global_planner.hpp"
#include "sim/ground_truth/ground_truth_octomap.hpp"

namespace {

using namespace hero;

std::shared_ptr<const octomap::OcTree> mineEntranceMap() {
  static const std::shared_ptr<const octomap::OcTree> tree = [] {
    const sim::MineWorld world =
        sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/mine_entrance.yaml");
    return std::shared_ptr<const octomap::OcTree>(sim::groundTruthOctree(world));
  }();
  return tree;
}

// Null when the recorded data is absent.
std::shared_ptr<const octomap::OcTree> geb079Map() {
  static const std::shared_ptr<const octomap::OcTree> tree =
      []() -> std::shared_ptr<const octomap::OcTree> {
    const char* env = std::getenv("HERO_DATA_DIR");
    const std::string path =
        std::string(env != nullptr ? env : HERO_BENCH_DATA_DIR) + "/octomap/geb079.bt";
    if (!std::filesystem::exists(path)) return nullptr;
    auto t = std::make_shared<octomap::OcTree>(0.1);
    if (!t->readBinary(path)) return nullptr;
    return t;
  }();
  return tree;
}

struct Scenario {
  std::shared_ptr<const octomap::OcTree> map;
  maps::CollisionWorldParams world;
  planners::GlobalPlannerParams planner;
  Eigen::Vector3d start, goal;
};

Scenario scenario(int which) {
  Scenario s;
  if (which == 0) {
    s.map = mineEntranceMap();
    s.start = Eigen::Vector3d(225.0, 0.96, -3.4);
    s.goal = Eigen::Vector3d(266.0, 19.2, -4.25);
  } else {
    s.map = geb079Map();
    s.world.vehicle.radius_m = 0.3;
    s.world.margin_m = 0.1;
    s.world.unknown_is_occupied = false;
    s.planner.validity_resolution_m = 0.05;
    if (which == 1) {
      s.world.vehicle.radius_m = 0.25;
      s.start = Eigen::Vector3d(26.2, 0.6, 1.4);
      s.goal = Eigen::Vector3d(1.6, -2.7, 1.3);
    } else {
      s.start = Eigen::Vector3d(-4.0, -0.2, 1.0);
      s.goal = Eigen::Vector3d(1.97, 4.96, 1.36);
    }
  }
  return s;
}

void BM_PlanGlobal(benchmark::State& state) {
  Scenario s = scenario(static_cast<int>(state.range(0)));
  if (!s.map) {
    state.SkipWithError("recorded data missing: octomap/geb079.bt (set HERO_DATA_DIR)");
    return;
  }
  const maps::CollisionWorld world(s.map, s.world);
  double length = 0.0, waypoints = 0.0, solved = 0.0;
  std::uint32_t seed = 1;
  for (auto _ : state) {
    s.planner.seed = seed++;
    const planners::GlobalPlanner planner(s.planner);
    const planners::GlobalPlan plan = planner.plan(world, s.start, s.goal);
    benchmark::DoNotOptimize(plan.waypoints_m.data());
    if (plan.status == planners::PlanStatus::Solved) {
      solved += 1.0;
      length += plan.length_m;
      waypoints += static_cast<double>(plan.waypoints_m.size());
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["solved"] = solved / n;
  state.counters["length_m"] = solved > 0.0 ? length / solved : 0.0;
  state.counters["waypoints"] = solved > 0.0 ? waypoints / solved : 0.0;
}
BENCHMARK(BM_PlanGlobal)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_CollisionSnapshot(benchmark::State& state) {
  const Scenario s = scenario(state.range(0) == 0 ? 0 : 2);
  if (!s.map) {
    state.SkipWithError("recorded data missing: octomap/geb079.bt (set HERO_DATA_DIR)");
    return;
  }
  const bool copy = state.range(1) != 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::shared_ptr<const octomap::OcTree> snapshot =
        copy ? std::make_shared<const octomap::OcTree>(*s.map) : s.map;
    const maps::CollisionWorld world(std::move(snapshot), s.world);
    bytes = world.stats().grid_bytes;
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["grid_MiB"] = static_cast<double>(bytes) / (1024.0 * 1024.0);
}
BENCHMARK(BM_CollisionSnapshot)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

void BM_CollisionQuery(benchmark::State& state) {
  static const maps::CollisionWorld world(mineEntranceMap(), {});
  const bool exact = state.range(0) != 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(10.0, 110.0), off(-2.5, 2.5);
  std::vector<Eigen::Vector3d> points(4096);
  for (Eigen::Vector3d& p : points) {
    const double x = along(rng);
    p = Eigen::Vector3d(x, 5.0 * x / 120.0 + off(rng), -3.0 * x / 120.0 + 2.25 + off(rng));
  }
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = points[i++ & 4095];
    const bool f = exact ? world.stateFreeExact(p) : world.stateFree(p);
    free += f ? 1 : 0;
    benchmark::DoNotOptimize(f);
  }
  state.counters["free_fraction"] =
      static_cast<double>(free) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CollisionQuery)->Arg(0)->Arg(1)->Unit(benchmark::kNanosecond);

}  // namespace
