// The occupancy map built from simulated VLP-16 scans of the test tunnel (4 m wide, 3 m high,
// floor z = 0, walls y = +-2, straight along +x from the closed end x = 0 to x = 30): returns make
// the walls occupied, the rays make the tunnel free, rock behind the walls stays unknown; and the
// map's contract (ranges, the cap, no-return rays, files, snapshots, bad input).
#include "maps/occupancy/occupancy_map.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tests/maps/occupancy/sim_scans.hpp"

namespace hero::maps {
namespace {

using Eigen::Vector3d;
using test::bodyPose;
using test::SimScanner;

const sim::MineWorld& tunnel() {
  static const sim::MineWorld w =
      sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
  return w;
}

sim::LidarParams quietLidar() {
  sim::LidarParams p;
  p.invalid_return_probability = 0.0;
  return p;
}

// A map after scans at x = 4, 6, 8 along the tunnel axis, 1.4 m above the floor.
OccupancyMap scannedTunnel(const OccupancyMapParams& params = {}) {
  OccupancyMap map(params);
  SimScanner scanner(tunnel(), quietLidar());
  for (double x : {4.0, 6.0, 8.0}) {
    scanner.scan(bodyPose({x, 0.0, 1.4}));
    map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  }
  return map;
}

const OccupancyMap& sharedTunnelMap() {
  static const OccupancyMap map = scannedTunnel();
  return map;
}

pcl::PointCloud<estimation::LidarPoint> cloudOf(std::initializer_list<Vector3d> points) {
  pcl::PointCloud<estimation::LidarPoint> cloud;
  for (const Vector3d& p : points) {
    estimation::LidarPoint q;
    q.x = static_cast<float>(p.x());
    q.y = static_cast<float>(p.y());
    q.z = static_cast<float>(p.z());
    cloud.push_back(q);
  }
  return cloud;
}

TEST(OccupancyMap, ReturnsWithinRangeAreOccupied) {
  OccupancyMap map;
  SimScanner scanner(tunnel(), quietLidar());
  scanner.scan(bodyPose({6.0, 0.3, 1.2}, 0.2));
  const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  EXPECT_EQ(stats.points_in, 16u * 1800u);
  EXPECT_GT(stats.points_valid, 16u * 1800u * 9 / 10);
  EXPECT_LT(stats.points_after_filter, stats.points_valid);
  EXPECT_GT(stats.occupied_voxels_updated, 1000u);
  int returns = 0, occupied = 0;
  for (const auto& p : scanner.cloud().points) {
    const Vector3d p_sensor(p.x, p.y, p.z);
    if (!p_sensor.allFinite() || p_sensor.norm() > map.params().max_range_m) continue;
    const Vector3d p_world = scanner.T_world_sensor() * p_sensor;
    ++returns;
    if (map.state(p_world) == VoxelState::Occupied) ++occupied;
  }
  ASSERT_GT(returns, 20000);
  // The few not occupied sit in voxels that other rays crossed more often than they were hit.
  EXPECT_GT(occupied, returns * 95 / 100) << occupied << " of " << returns;
}

TEST(OccupancyMap, TunnelInteriorIsFreeAndRockBehindTheWallsUnknown) {
  const OccupancyMap& map = sharedTunnelMap();
  // Free where the rays are dense (the LiDAR at z = 1.5 has no level ring: its +-1 deg rings
  // leave the voxel row at its height 5.7 m ahead and unknown slivers between them beyond).
  for (double x = 1.0; x <= 12.0; x += 0.5) {
    EXPECT_EQ(map.state({x, 0.0, 1.5}), VoxelState::Free) << x;
    EXPECT_EQ(map.state({x, 1.0, 1.5}), VoxelState::Free) << x;
    EXPECT_EQ(map.state({x, -1.0, 1.5}), VoxelState::Free) << x;
  }
  for (double x = 1.0; x <= 20.0; x += 0.5) {
    EXPECT_EQ(map.state({x, 2.7, 1.5}), VoxelState::Unknown) << x;
    EXPECT_EQ(map.state({x, -2.7, 1.5}), VoxelState::Unknown) << x;
    EXPECT_EQ(map.state({x, 0.0, 3.7}), VoxelState::Unknown) << x;
    EXPECT_EQ(map.state({x, 0.0, -0.7}), VoxelState::Unknown) << x;
  }
  EXPECT_EQ(map.state({-0.7, 0.0, 1.5}), VoxelState::Unknown);  // behind the closed end
  // The closed end, 4 m behind the first scan, is a wall.
  EXPECT_EQ(map.state({-0.1, 0.0, 1.5}), VoxelState::Occupied);
  const MapCounts counts = map.counts();
  EXPECT_GT(counts.free_voxels, 10000u);
  EXPECT_GT(counts.occupied_voxels, 3000u);
  EXPECT_LT(counts.free_leaves, counts.free_voxels);  // pruned
}

TEST(OccupancyMap, ReturnsBeyondMaxRangeOnlyClearUpToIt) {
  OccupancyMapParams params;
  params.max_range_m = 8.0;
  OccupancyMap map(params);
  SimScanner scanner(tunnel(), quietLidar());
  scanner.scan(bodyPose({5.0, 0.0, 1.4}));
  map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  // Along the ring 1 deg above the LiDAR's horizon.
  const Vector3d lidar = scanner.T_world_sensor().translation();
  const double el = std::numbers::pi / 180.0;
  const Vector3d beam(std::cos(el), 0.0, std::sin(el));
  EXPECT_EQ(map.state(lidar + 7.8 * beam), VoxelState::Free);
  EXPECT_EQ(map.state(lidar + 8.4 * beam), VoxelState::Unknown);
  // The walls beyond 8 m are not marked.
  EXPECT_EQ(map.state({5.0 + 9.0, 2.1, 1.5}), VoxelState::Unknown);
  EXPECT_EQ(map.state({5.0 + 9.0, 1.9, 1.5}), VoxelState::Unknown);
}

TEST(OccupancyMap, ReturnsCloserThanMinRangeAreDropped) {
  OccupancyMap map;  // min range 0.5 m
  const ScanInsertStats stats =
      map.insertScan(cloudOf({{0.3, 0.0, 0.0}, {0.0, 4.0, 0.0}}), bodyPose({1.1, 1.1, 1.1}));
  EXPECT_EQ(stats.points_valid, 1u);
  EXPECT_EQ(stats.occupied_voxels_updated, 1u);
  EXPECT_EQ(map.state({1.4, 1.1, 1.1}), VoxelState::Unknown);
  EXPECT_EQ(map.state({1.1, 5.1, 1.1}), VoxelState::Occupied);
  EXPECT_EQ(map.state({1.1, 3.1, 1.1}), VoxelState::Free);
  // The box covers the ray's voxels, face-aligned: x and z one voxel, y from 1.0 to 5.2.
  EXPECT_TRUE(stats.updated_box_world.contains(Vector3d(1.1, 1.1, 1.1)));
  EXPECT_TRUE(stats.updated_box_world.contains(Vector3d(1.1, 5.1, 1.1)));
  EXPECT_NEAR(stats.updated_box_world.min().y(), 1.0, 1e-5);
  EXPECT_NEAR(stats.updated_box_world.max().y(), 5.2, 1e-5);
  EXPECT_NEAR(stats.updated_box_world.sizes().x(), 0.2, 1e-9);
}

TEST(OccupancyMap, RaysAreCappedPerScan) {
  OccupancyMapParams params;
  params.max_points_per_scan = 500;
  OccupancyMap map(params);
  SimScanner scanner(tunnel(), quietLidar());
  scanner.scan(bodyPose({6.0, 0.0, 1.4}));
  const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  EXPECT_GT(stats.points_after_filter, 500u);
  EXPECT_EQ(stats.points_inserted, 500u);
  EXPECT_LE(stats.occupied_voxels_updated, 500u);
  EXPECT_GT(stats.occupied_voxels_updated, 400u);  // spread over the scan, not one corner
}

TEST(OccupancyMap, NoReturnRaysClearOnlyWhenAskedAndNeedAnOrganisedCloud) {
  sim::LidarParams lidar = quietLidar();
  lidar.invalid_return_probability = 1.0;  // every beam a dropout
  SimScanner scanner(tunnel(), lidar);
  scanner.scan(bodyPose({6.0, 0.0, 1.4}));
  {
    OccupancyMap map;
    const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
    EXPECT_EQ(stats.points_valid, 0u);
    EXPECT_EQ(stats.free_voxels_updated, 0u);
    EXPECT_TRUE(stats.updated_box_world.isEmpty());
    EXPECT_EQ(map.state({8.0, 0.0, 1.5}), VoxelState::Unknown);
  }
  OccupancyMapParams params;
  params.clear_no_return_rays = true;
  params.max_range_m = 10.0;
  params.max_points_per_scan = 30000;  // every ray, so each direction is cleared
  OccupancyMap map(params);
  const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  EXPECT_EQ(stats.points_no_return, 16u * 1800u);
  EXPECT_EQ(stats.occupied_voxels_updated, 0u);
  EXPECT_EQ(map.state({8.0, 0.0, 1.5}), VoxelState::Free);
  // 9 m out to the side along the ring 1 deg up: through the wall, as dropouts would have it.
  const double el = std::numbers::pi / 180.0;
  EXPECT_EQ(map.state(scanner.T_world_sensor().translation() +
                      9.0 * Vector3d(0.0, std::cos(el), std::sin(el))),
            VoxelState::Free);
  auto unorganised = cloudOf({{1.0, 0.0, 0.0}});
  EXPECT_THROW(map.insertScan(unorganised, bodyPose({6.0, 0.0, 1.4})), std::invalid_argument);
}

TEST(OccupancyMap, NonFinitePoseIsRejected) {
  OccupancyMap map;
  Eigen::Isometry3d T = bodyPose({1.0, 0.0, 1.0});
  T.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(map.insertScan(cloudOf({{2.0, 0.0, 0.0}}), T), std::invalid_argument);
  T = bodyPose({1.0, 0.0, 1.0});
  T.linear()(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(map.insertScan(cloudOf({{2.0, 0.0, 0.0}}), T), std::invalid_argument);
  EXPECT_EQ(map.counts().free_leaves + map.counts().occupied_leaves, 0u);
}

TEST(OccupancyMap, BadParamsAreRejectedNamingTheField) {
  const auto expectRejected = [](const OccupancyMapParams& p, const std::string& field) {
    try {
      OccupancyMap map(p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(field));
    }
  };
  OccupancyMapParams p;
  p.resolution_m = 0.0;
  expectRejected(p, "resolution_m");
  p = {};
  p.max_range_m = 0.2;  // below min range
  expectRejected(p, "max_range_m");
  p = {};
  p.min_range_m = -1.0;
  expectRejected(p, "min_range_m");
  p = {};
  p.hit_probability = 0.4;
  expectRejected(p, "hit_probability");
  p = {};
  p.miss_probability = 0.6;
  expectRejected(p, "miss_probability");
  p = {};
  p.clamping_max = 0.3;
  expectRejected(p, "clamping_max");
  p = {};
  p.voxel_filter_leaf_m = 0.01;
  expectRejected(p, "voxel_filter_leaf_m");
  p = {};
  p.max_points_per_scan = 0;
  expectRejected(p, "max_points_per_scan");
  p = {};
  p.no_return_elevation_max_deg = -20.0;
  expectRejected(p, "no_return_elevation_max_deg");
  p = {};
  p.resolution_m = std::numeric_limits<double>::quiet_NaN();
  expectRejected(p, "resolution_m");
}

TEST(OccupancyMap, SaveAndLoadRoundTrip) {
  const OccupancyMap& map = sharedTunnelMap();
  const std::string path =
      (std::filesystem::temp_directory_path() / "hero_test_occupancy_map.bt").string();
  map.save(path);
  const OccupancyMap loaded = OccupancyMap::load(path);
  EXPECT_DOUBLE_EQ(loaded.resolution(), map.resolution());
  const MapCounts a = map.counts(), b = loaded.counts();
  EXPECT_EQ(a.free_voxels, b.free_voxels);
  EXPECT_EQ(a.occupied_voxels, b.occupied_voxels);
  for (double x = -1.0; x < 22.0; x += 0.3) {
    for (double y = -2.5; y <= 2.5; y += 0.5) {
      EXPECT_EQ(map.state({x, y, 0.1}), loaded.state({x, y, 0.1}));
      EXPECT_EQ(map.state({x, y, 1.5}), loaded.state({x, y, 1.5}));
    }
  }
  // octomap's own reader takes it too.
  octomap::OcTree tree(0.1);
  EXPECT_TRUE(tree.readBinary(path));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.2);
  std::filesystem::remove(path);
}

TEST(OccupancyMap, UnwritableOrUnreadableFilesAreClearErrors) {
  const OccupancyMap& map = sharedTunnelMap();
  try {
    map.save("/nonexistent-dir/map.bt");
    ADD_FAILURE() << "saved into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent-dir/map.bt"));
  }
  EXPECT_THROW(OccupancyMap::load("/nonexistent-dir/map.bt"), std::runtime_error);
  const std::string path =
      (std::filesystem::temp_directory_path() / "hero_test_not_an_octomap.bt").string();
  {
    std::ofstream out(path);
    out << "not an octomap\n";
  }
  EXPECT_THROW(OccupancyMap::load(path), std::runtime_error);
  std::filesystem::remove(path);
}

TEST(OccupancyMap, SnapshotIsIndependentOfLaterScans) {
  OccupancyMap map = scannedTunnel();
  const std::unique_ptr<octomap::OcTree> snapshot = map.snapshot();
  const std::size_t nodes = snapshot->size();
  EXPECT_EQ(nodes, map.tree().size());
  const Vector3d ahead(24.0, 0.0, 1.5);  // beyond what the three scans reached
  ASSERT_EQ(snapshot->search(ahead.x(), ahead.y(), ahead.z()), nullptr);
  SimScanner scanner(tunnel(), quietLidar());
  scanner.scan(bodyPose({20.0, 0.0, 1.4}));
  map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  EXPECT_EQ(map.state(ahead), VoxelState::Free);
  EXPECT_EQ(snapshot->search(ahead.x(), ahead.y(), ahead.z()), nullptr);
  EXPECT_EQ(snapshot->size(), nodes);
}

}  // namespace
}  // namespace hero::maps

namespace hero::maps {
namespace {

// Every voxel of `a` (pruned leaves voxel by voxel) has the same log-odds in `b`.
void expectSameVoxels(const octomap::OcTree& a, const octomap::OcTree& b) {
  std::size_t voxels = 0;
  for (auto it = a.begin_leafs(), end = a.end_leafs(); it != end; ++it) {
    const int size = 1 << (a.getTreeDepth() - it.getDepth());
    const octomap::OcTreeKey k0 = it.getIndexKey();
    for (int dz = 0; dz < size; ++dz) {
      for (int dy = 0; dy < size; ++dy) {
        for (int dx = 0; dx < size; ++dx) {
          const octomap::OcTreeKey k(static_cast<octomap::key_type>(k0[0] + dx),
                                     static_cast<octomap::key_type>(k0[1] + dy),
                                     static_cast<octomap::key_type>(k0[2] + dz));
          const octomap::OcTreeNode* n = b.search(k);
          ASSERT_NE(n, nullptr);
          ASSERT_FLOAT_EQ(n->getLogOdds(), it->getLogOdds());
          ++voxels;
        }
      }
    }
  }
  EXPECT_GT(voxels, 1000u);
}

// The map's batched tree update gives what OctoMap's own insertPointCloud gives for the same
// rays: same voxels, same log-odds, same inner nodes. The rays' end points are voxel centres and
// the origins voxel centres, all exact in float at 0.25 m, so both cast exactly the same rays.
TEST(OccupancyMap, TreeUpdateEqualsOctomapsInsertPointCloud) {
  OccupancyMapParams params;
  params.resolution_m = 0.25;
  params.min_range_m = 0.0;
  params.max_range_m = 60.0;  // beyond every return in the tunnel
  params.max_points_per_scan = 100000;
  OccupancyMap map(params);
  octomap::OcTree reference(0.25);
  reference.setProbHit(params.hit_probability);
  reference.setProbMiss(params.miss_probability);
  reference.setClampingThresMin(params.clamping_min);
  reference.setClampingThresMax(params.clamping_max);
  reference.setOccupancyThres(params.occupancy_threshold);
  SimScanner scanner(tunnel(), quietLidar());
  const double q = 0.125;
  for (const Vector3d& at : {Vector3d(48 * q, q, 11 * q), Vector3d(72 * q, -3 * q, 9 * q),
                             Vector3d(72 * q, -3 * q, 9 * q), Vector3d(100 * q, 5 * q, 13 * q)}) {
    // The scan's returns snapped to voxel centres, one per voxel, relative to the origin.
    scanner.scan(bodyPose(at - Vector3d(0.0, 0.0, 0.1)));
    const Vector3d origin = scanner.T_world_sensor().translation();
    ASSERT_TRUE(origin.isApprox(at, 1e-12));
    octomap::KeySet seen;
    pcl::PointCloud<estimation::LidarPoint> cloud;
    octomap::Pointcloud world_points;
    for (const auto& p : scanner.cloud().points) {
      if (!std::isfinite(p.x)) continue;
      const Vector3d w = origin + Vector3d(p.x, p.y, p.z);
      const octomap::OcTreeKey k = reference.coordToKey(w.x(), w.y(), w.z());
      if (!seen.insert(k).second) continue;
      const octomap::point3d c = reference.keyToCoord(k);
      world_points.push_back(c);
      estimation::LidarPoint s;
      s.x = static_cast<float>(c.x() - origin.x());
      s.y = static_cast<float>(c.y() - origin.y());
      s.z = static_cast<float>(c.z() - origin.z());
      cloud.push_back(s);
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = origin;
    const ScanInsertStats stats = map.insertScan(cloud, T);
    EXPECT_EQ(stats.points_inserted, cloud.size());
    reference.insertPointCloud(
        world_points,
        octomap::point3d(static_cast<float>(origin.x()), static_cast<float>(origin.y()),
                         static_cast<float>(origin.z())),
        -1.0, false, false);
  }
  expectSameVoxels(map.tree(), reference);
  expectSameVoxels(reference, map.tree());
  EXPECT_EQ(map.tree().size(), reference.size());
  EXPECT_FLOAT_EQ(map.tree().getRoot()->getLogOdds(), reference.getRoot()->getLogOdds());
}

}  // namespace
}  // namespace hero::maps
