// The occupancy map in mine_entrance's adit: BM_InsertScan inserts one simulated VLP-16 scan
// (16 x 1800 beams, sim::LidarParams defaults) into a 0.2 m map already holding the scans of the
// 20 m flown before; BM_Frontiers is the frontier update after such a scan. The scans are
// simulated before the timed loops (a scan costs ~2.5 ms to simulate): the loop walks through 40
// scans taken every 0.5 m further down the adit and starts over, so the map keeps learning.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "maps/occupancy/frontiers.hpp"
#include "maps/occupancy/occupancy_map.hpp"
#include "tests/maps/occupancy/sim_scans.hpp"

namespace {

using hero::maps::FrontierTracker;
using hero::maps::OccupancyMap;
using hero::maps::ScanInsertStats;

struct RecordedScan {
  pcl::PointCloud<hero::estimation::LidarPoint> cloud;
  Eigen::Isometry3d T_world_sensor;
};

// Flying down the adit 1.9 m above its floor (floor z ~ -x / 40 near x = 60, centre y ~ x / 24).
Eigen::Isometry3d aditPose(double x) {
  return hero::maps::test::bodyPose({x, x / 24.0, -x / 40.0 + 1.9}, 0.04);
}

struct AditScans {
  std::vector<RecordedScan> prefill;  // x = 40 .. 60, every 0.5 m
  std::vector<RecordedScan> timed;    // x = 60.5 .. 80, every 0.5 m
};

const AditScans& aditScans() {
  static const AditScans scans = [] {
    static const hero::sim::MineWorld world =
        hero::sim::MineWorld::load(std::string(HERO_BENCH_MAPS_WORLDS_DIR) + "/mine_entrance.yaml");
    hero::maps::test::SimScanner scanner(world, hero::sim::LidarParams{}, 1);
    AditScans s;
    for (int i = 0; i <= 80; ++i) {
      const double x = 40.0 + 0.5 * i;
      scanner.scan(aditPose(x));
      (x <= 60.0 ? s.prefill : s.timed).push_back({scanner.cloud(), scanner.T_world_sensor()});
    }
    return s;
  }();
  return scans;
}

std::unique_ptr<OccupancyMap> prefilledMap(FrontierTracker* tracker = nullptr) {
  auto map = std::make_unique<OccupancyMap>();
  for (const RecordedScan& s : aditScans().prefill) {
    const ScanInsertStats stats = map->insertScan(s.cloud, s.T_world_sensor);
    if (tracker != nullptr) tracker->update(*map, stats.updated_box_world);
  }
  return map;
}

void BM_InsertScan(benchmark::State& state) {
  const AditScans& scans = aditScans();
  std::unique_ptr<OccupancyMap> map = prefilledMap();
  std::size_t i = 0;
  double rays = 0.0, free_voxels = 0.0;
  for (auto _ : state) {
    const RecordedScan& s = scans.timed[i++ % scans.timed.size()];
    const ScanInsertStats stats = map->insertScan(s.cloud, s.T_world_sensor);
    benchmark::DoNotOptimize(stats.free_voxels_updated);
    rays += static_cast<double>(stats.points_inserted);
    free_voxels += static_cast<double>(stats.free_voxels_updated);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["rays"] = rays / n;
  state.counters["free_voxels"] = free_voxels / n;
}
BENCHMARK(BM_InsertScan)->Unit(benchmark::kMillisecond);

void BM_Frontiers(benchmark::State& state) {
  const AditScans& scans = aditScans();
  FrontierTracker tracker;
  std::unique_ptr<OccupancyMap> map = prefilledMap(&tracker);
  std::size_t i = 0;
  double frontier = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const RecordedScan& s = scans.timed[i++ % scans.timed.size()];
    const ScanInsertStats stats = map->insertScan(s.cloud, s.T_world_sensor);
    state.ResumeTiming();
    tracker.update(*map, stats.updated_box_world);
    frontier += static_cast<double>(tracker.size());
  }
  state.counters["frontier_voxels"] = frontier / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Frontiers)->Unit(benchmark::kMillisecond);

}  // namespace
