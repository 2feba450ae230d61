// Frontiers of maps built from simulated scans of the test tunnel (walls y = +-2, floor z = 0,
// ceiling z = 3, closed at x = 0, straight to x = 30 then a bend): the incremental tracker equals a
// full recomputation, the frontier after scanning the tunnel's start lies ahead down the tunnel
// (not behind its walls), and viewpoints are free.
#include "maps/occupancy/frontiers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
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

TEST(FrontierTracker, IncrementalUpdatesEqualAFullRecomputation) {
  // The defaults; a z band; the plain definition (any unknown 6-neighbour), which finds many more.
  for (int config = 0; config < 3; ++config) {
    FrontierParams params;
    const bool bounded = config == 1;
    if (bounded) {
      params.bounds_world =
          Eigen::AlignedBox3d(Vector3d(-100.0, -100.0, 0.8), Vector3d(100.0, 100.0, 2.2));
    }
    if (config == 2) {
      params.vertical_openings = true;
      params.min_unknown_depth_voxels = 1;
      params.surface_shell_m = 0.0;
      params.opening_half_width_voxels = 0;
    }
    std::size_t found = 0;
    OccupancyMap map;
    FrontierTracker incremental(params);
    SimScanner scanner(tunnel(), {}, 3);
    const Vector3d path[] = {{3.0, 0.0, 1.2},  {6.0, 0.5, 1.5},  {10.0, -0.6, 1.0},
                             {15.0, 0.0, 1.8}, {22.0, 0.4, 1.4}, {29.0, 1.0, 1.4}};
    for (std::size_t i = 0; i < std::size(path); ++i) {
      scanner.scan(bodyPose(path[i], 0.3 * static_cast<double>(i)));
      const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
      incremental.update(map, stats.updated_box_world);
      FrontierTracker full(params);
      full.recompute(map);
      found += full.size();
      ASSERT_EQ(incremental.keys(), full.keys()) << "after scan " << i << " config " << config;
    }
    EXPECT_GT(found, config == 2 ? 10000u : 50u) << config;
    if (bounded) {
      for (const Vector3d& c : incremental.voxelCentres()) {
        EXPECT_GE(c.z(), 0.8);
        EXPECT_LE(c.z(), 2.2);
      }
    }
  }
}

TEST(FrontierTracker, FrontierVoxelsAreFreeWithAnUnknownNeighbour) {
  OccupancyMap map;
  SimScanner scanner(tunnel());
  scanner.scan(bodyPose({5.0, 0.0, 1.4}));
  map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  FrontierTracker tracker;
  tracker.recompute(map);
  ASSERT_GT(tracker.size(), 0u);
  const double r = map.resolution();
  for (const Vector3d& c : tracker.voxelCentres()) {
    ASSERT_EQ(map.state(c), VoxelState::Free) << c.transpose();
    int unknown = 0;
    for (int a = 0; a < 3; ++a) {
      for (double s : {-r, r}) {
        Vector3d n = c;
        n[a] += s;
        unknown += map.state(n) == VoxelState::Unknown;
      }
    }
    EXPECT_GT(unknown, 0) << c.transpose();
  }
}

TEST(FrontierTracker, AfterScanningTheStartTheFrontierLiesAheadDownTheTunnel) {
  OccupancyMap map;
  FrontierTracker tracker;
  SimScanner scanner(tunnel(), {}, 5);
  // Flying in from the closed end at 1 m/s (a scan every 0.1 m, 1.4 m above the floor).
  for (double x = 2.0; x <= 7.0; x += 0.1) {
    scanner.scan(bodyPose({x, 0.0, 1.4}));
    const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
    tracker.update(map, stats.updated_box_world);
  }
  const std::vector<FrontierCluster> clusters = tracker.clusters(map);
  ASSERT_FALSE(clusters.empty());
  const auto largest =
      std::max_element(clusters.begin(), clusters.end(),
                       [](const auto& a, const auto& b) { return a.voxel_count < b.voxel_count; });
  // Every cluster lies ahead, where the rays' 30 m reach ends at the bend (x = 30), none near
  // the scanned start, its floor and ceiling, or behind the walls and the closed end.
  for (const FrontierCluster& c : clusters) {
    EXPECT_GT(c.centroid_world.x(), 26.0) << c.id;
    EXPECT_GT(c.centroid_world.z(), 0.3) << c.id;
    EXPECT_LT(c.centroid_world.z(), 2.7) << c.id;
    EXPECT_GE(c.voxel_count, static_cast<std::size_t>(tracker.params().min_cluster_voxels));
    EXPECT_TRUE(c.box_world.contains(c.centroid_world)) << c.id;
  }
  for (const Vector3d& v : tracker.voxelCentres()) EXPECT_TRUE(tunnel().isFree(v)) << v.transpose();
  ASSERT_FALSE(largest->viewpoints.empty());
  const double radius = tracker.params().vehicle_radius_m;
  for (const FrontierCluster& c : clusters) {
    for (std::size_t i = 0; i < c.viewpoints.size(); ++i) {
      const FrontierViewpoint& v = c.viewpoints[i];
      EXPECT_EQ(map.state(v.p_world), VoxelState::Free);
      for (int a = 0; a < 3; ++a) {
        for (double s : {-radius, radius}) {
          Vector3d q = v.p_world;
          q[a] += s;
          EXPECT_EQ(map.state(q), VoxelState::Free) << c.id << " " << q.transpose();
        }
      }
      EXPECT_GE(tunnel().signedDistance(v.p_world), radius);
      EXPECT_GE((v.p_world - c.centroid_world).head<2>().norm(),
                tracker.params().viewpoint_standoff_m - 1e-9);
      EXPECT_LE((v.p_world - c.centroid_world).norm(),
                tracker.params().viewpoint_max_distance_m + 0.6);
      if (i > 0) {
        EXPECT_LE(v.gain_unknown_voxels, c.viewpoints[i - 1].gain_unknown_voxels);
      }
    }
  }
  // The best viewpoint of the frontier ahead is on its near side and looks down the tunnel.
  EXPECT_GT(largest->viewpoints.front().gain_unknown_voxels, 0u);
  EXPECT_LT(largest->viewpoints.front().p_world.x(), largest->centroid_world.x());
  EXPECT_LT(std::abs(largest->viewpoints.front().yaw_rad), 1.0);
}

TEST(FrontierTracker, AnEmptyBoxChangesNothing) {
  OccupancyMap map;
  SimScanner scanner(tunnel());
  scanner.scan(bodyPose({5.0, 0.0, 1.4}));
  map.insertScan(scanner.cloud(), scanner.T_world_sensor());
  FrontierTracker tracker;
  tracker.recompute(map);
  const std::vector<PackedKey> before = tracker.keys();
  tracker.update(map, Eigen::AlignedBox3d());
  EXPECT_EQ(tracker.keys(), before);
}

TEST(FrontierTracker, BadParamsAreRejectedNamingTheField) {
  const auto expectRejected = [](const FrontierParams& p, const std::string& field) {
    try {
      FrontierTracker tracker(p);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr(field));
    }
  };
  FrontierParams p;
  p.surface_shell_m = -0.1;
  expectRejected(p, "surface_shell_m");
  p = {};
  p.min_unknown_depth_voxels = 0;
  expectRejected(p, "min_unknown_depth_voxels");
  p = {};
  p.min_cluster_voxels = 0;
  expectRejected(p, "min_cluster_voxels");
  p = {};
  p.viewpoint_standoff_m = 0.0;
  expectRejected(p, "viewpoint_standoff_m");
  p = {};
  p.gain_range_m = -1.0;
  expectRejected(p, "gain_range_m");
  p = {};
  p.max_viewpoints_per_cluster = 49;
  expectRejected(p, "max_viewpoints_per_cluster");
}

}  // namespace
}  // namespace hero::maps

namespace hero::maps {
namespace {

// mine_entrance's adit (declining, rough walls) after 20 m of flight: every frontier voxel is in
// the world's free space, and one cluster lies ahead, where the rays' 30 m reach ends.
TEST(FrontierTracker, InTheAditAClusterLiesAheadAndAllFrontiersAreInTheTunnel) {
  const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/mine_entrance.yaml");
  OccupancyMap map;
  FrontierTracker tracker;
  SimScanner scanner(world, {}, 1);
  for (double x = 40.0; x <= 60.0; x += 0.5) {
    scanner.scan(bodyPose({x, x / 24.0, -x / 40.0 + 1.9}, 0.04));  // 1.9 m above the floor
    const ScanInsertStats stats = map.insertScan(scanner.cloud(), scanner.T_world_sensor());
    tracker.update(map, stats.updated_box_world);
  }
  ASSERT_GT(tracker.size(), 0u);
  // A map voxel (0.2 m) crossed by rays can straddle the rough wall, its centre in rock; none is
  // deeper in than half a voxel's diagonal.
  int in_rock = 0;
  for (const Vector3d& v : tracker.voxelCentres()) {
    in_rock += !world.isFree(v);
    EXPECT_GT(world.signedDistance(v), -0.18) << v.transpose();
  }
  EXPECT_LT(in_rock, static_cast<int>(tracker.size()) / 10) << in_rock << " of " << tracker.size();
  const std::vector<FrontierCluster> clusters = tracker.clusters(map);
  const auto ahead = std::find_if(clusters.begin(), clusters.end(), [](const FrontierCluster& c) {
    return c.centroid_world.x() > 85.0;
  });
  ASSERT_NE(ahead, clusters.end());
  ASSERT_FALSE(ahead->viewpoints.empty());
  EXPECT_LT(ahead->viewpoints.front().p_world.x(), ahead->centroid_world.x());
  for (const FrontierCluster& c : clusters) {
    EXPECT_TRUE(world.isFree(c.centroid_world)) << c.centroid_world.transpose();
  }
}

}  // namespace
}  // namespace hero::maps
