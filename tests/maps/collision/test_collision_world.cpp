// The collision world over the ground-truth map of the test tunnel (4 m wide, y in [-2, 2]; 3 m
// high, z in [0, 3]; straight along +x from x = 0 to 30, then 15 m at 30 degrees) and over small
// hand-made maps: free in the middle, blocked within radius + margin of a wall, unknown voxels
// blocked unless in the bubble, and the clearance grid giving the exact test's answers.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "maps/collision/collision_world.hpp"
#include "sim/ground_truth/ground_truth_octomap.hpp"

namespace hero::maps {
namespace {

std::shared_ptr<const octomap::OcTree> tunnelMap() {
  static const std::shared_ptr<const octomap::OcTree> tree = [] {
    const sim::MineWorld world =
        sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
    return std::shared_ptr<const octomap::OcTree>(sim::groundTruthOctree(world));
  }();
  return tree;
}

// A map that knows only a free box (everything else unknown), optionally with occupied voxels.
std::shared_ptr<octomap::OcTree> freeBoxMap(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  auto tree = std::make_shared<octomap::OcTree>(0.2);
  for (double z = lo.z() + 0.1; z < hi.z(); z += 0.2) {
    for (double y = lo.y() + 0.1; y < hi.y(); y += 0.2) {
      for (double x = lo.x() + 0.1; x < hi.x(); x += 0.2) tree->updateNode(x, y, z, false);
    }
  }
  return tree;
}

// A copy of `tree` without the voxels whose centre satisfies `drop` (they become unknown). Built
// voxel by voxel instead of with OcTree::deleteNode, which asserts on pruned trees (octomap 1.9.7).
template <typename Drop>
std::shared_ptr<octomap::OcTree> copyWithout(const octomap::OcTree& tree, Drop drop) {
  auto out = std::make_shared<octomap::OcTree>(tree.getResolution());
  const double res = tree.getResolution();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const int n = static_cast<int>(std::lround(it.getSize() / res));
    const double x0 = it.getX() - 0.5 * it.getSize() + 0.5 * res;
    const double y0 = it.getY() - 0.5 * it.getSize() + 0.5 * res;
    const double z0 = it.getZ() - 0.5 * it.getSize() + 0.5 * res;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector3d c(x0 + i * res, y0 + j * res, z0 + k * res);
          if (drop(c)) continue;
          out->setNodeValue(c.x(), c.y(), c.z(), it->getLogOdds(), /*lazy_eval=*/true);
        }
      }
    }
  }
  out->updateInnerOccupancy();
  return out;
}

TEST(CollisionWorld, TunnelCentreIsFreeAndPointsNearAWallAreNot) {
  const CollisionWorld world(tunnelMap(), {});  // sphere 0.4 m + 0.2 m margin
  EXPECT_TRUE(world.stateFree({10.0, 0.0, 1.5}));
  EXPECT_TRUE(world.stateFree({20.0, 1.3, 1.5}));    // 0.7 m from the wall at y = 2
  EXPECT_FALSE(world.stateFree({20.0, 1.5, 1.5}));   // 0.5 m: inside radius + margin
  EXPECT_FALSE(world.stateFree({20.0, -1.5, 1.5}));  // the other wall
  EXPECT_FALSE(world.stateFree({20.0, 0.0, 0.5}));   // the floor
  EXPECT_FALSE(world.stateFree({20.0, 0.0, 2.5}));   // the ceiling
  EXPECT_FALSE(world.stateFree({0.4, 0.0, 1.5}));    // the closed end at x = 0
  EXPECT_FALSE(world.stateFree({20.0, 2.3, 1.5}));   // in the rock
  // The exact test agrees on each of them.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(10.0, 0.0, 1.5), Eigen::Vector3d(20, 1.5, 1.5),
                                   Eigen::Vector3d(20.0, 0.0, 0.5)}) {
    EXPECT_EQ(world.stateFree(p), world.stateFreeExact(p)) << p.transpose();
  }
}

TEST(CollisionWorld, MarginAndShapeChangeTheClearance) {
  CollisionWorldParams params;
  params.margin_m = 0.0;
  const CollisionWorld no_margin(tunnelMap(), params);
  EXPECT_TRUE(no_margin.stateFree({20.0, 1.5, 1.5}));   // 0.5 m from the wall, radius 0.4
  EXPECT_FALSE(no_margin.stateFree({20.0, 1.7, 1.5}));  // 0.3 m

  params.vehicle.kind = VehicleShape::Kind::Box;
  params.vehicle.half_extents_m = Eigen::Vector3d(0.3, 0.9, 0.3);  // wide across the tunnel
  const CollisionWorld box(tunnelMap(), params);
  EXPECT_TRUE(box.stateFree({20.0, 0.0, 1.5}));
  EXPECT_TRUE(box.stateFree({20.0, 1.0, 1.5}));   // 1.0 + 0.9 < 2
  EXPECT_FALSE(box.stateFree({20.0, 1.2, 1.5}));  // 1.2 + 0.9 > 2
  EXPECT_TRUE(box.stateFree({20.0, 0.0, 0.4}));   // 0.4 - 0.3 > 0: short in z
}

TEST(CollisionWorld, UnknownVoxelsAreOccupiedUnlessConfiguredOtherwise) {
  // A hole in the tunnel's left wall: its voxels become unknown.
  auto holed = copyWithout(*tunnelMap(), [](const Eigen::Vector3d& c) {
    return c.x() > 14.0 && c.x() < 16.0 && c.y() > 2.0 && c.y() < 2.6 && c.z() > 0.0 && c.z() < 3.0;
  });
  const Eigen::Vector3d near_hole(15.0, 1.6, 1.5), in_hole(15.0, 2.3, 1.5);
  const CollisionWorld blocked(holed, {});
  EXPECT_FALSE(blocked.stateFree(near_hole));
  EXPECT_FALSE(blocked.stateFree(in_hole));
  EXPECT_FALSE(blocked.stateFreeExact(near_hole));

  CollisionWorldParams params;
  params.unknown_is_occupied = false;
  const CollisionWorld optimistic(holed, params);
  EXPECT_TRUE(optimistic.stateFree(near_hole));
  EXPECT_TRUE(optimistic.stateFreeExact(near_hole));
  EXPECT_TRUE(optimistic.stateFree(in_hole));
  // Away from the hole the wall is still there.
  EXPECT_FALSE(optimistic.stateFree({20.0, 1.6, 1.5}));
}

TEST(CollisionWorld, TheFreeBubbleFreesUnknownVoxelsButNotOccupiedOnes) {
  // Only a free box is known: the vehicle at its edge touches unknown voxels.
  auto tree = freeBoxMap({0.0, -2.0, 0.0}, {4.0, 2.0, 3.0});
  const Eigen::Vector3d vehicle(0.3, 0.0, 1.5);
  const CollisionWorld no_bubble(tree, {});
  EXPECT_TRUE(no_bubble.stateFree({2.0, 0.0, 1.5}));
  EXPECT_FALSE(no_bubble.stateFree(vehicle));

  CollisionWorldParams params;
  params.free_bubble_center_m = vehicle;
  params.free_bubble_radius_m = 1.0;
  params.bounds_m = AlignedBox{{-2.0, -2.0, 0.0}, {4.0, 2.0, 3.0}};
  const CollisionWorld bubble(tree, params);
  EXPECT_TRUE(bubble.stateFree(vehicle));
  EXPECT_TRUE(bubble.stateFreeExact(vehicle));
  EXPECT_FALSE(bubble.stateFree({-1.5, 0.0, 1.5}));  // unknown beyond the bubble

  // An occupied voxel inside the bubble stays occupied.
  auto with_rock = std::make_shared<octomap::OcTree>(*tree);
  with_rock->updateNode(0.1, 0.1, 1.5, true);
  const CollisionWorld rock(with_rock, params);
  EXPECT_FALSE(rock.stateFree(vehicle));
  EXPECT_FALSE(rock.stateFreeExact(vehicle));
}

TEST(CollisionWorld, PointsOutsideTheBoundsOrNotFiniteAreNotFree) {
  CollisionWorldParams params;
  params.bounds_m = AlignedBox{{5.0, -2.0, 0.0}, {15.0, 2.0, 3.0}};
  const CollisionWorld world(tunnelMap(), params);
  EXPECT_TRUE(world.stateFree({10.0, 0.0, 1.5}));
  EXPECT_FALSE(world.stateFree({20.0, 0.0, 1.5}));  // free in the map, out of bounds
  EXPECT_FALSE(world.stateFree({NAN, 0.0, 1.5}));
  EXPECT_FALSE(world.motionFree({10.0, 0.0, 1.5}, {20.0, 0.0, 1.5}, 0.1));

  const CollisionWorld known(tunnelMap(), {});  // bounds: the known box of the map
  EXPECT_LE(known.bounds().min_m.x(), -0.2);
  EXPECT_GE(known.bounds().max_m.x(), 42.0);
}

// The clearance grid never changes an answer: random states everywhere in the bounds and
// concentrated in the band near the walls, for both shapes and both unknown policies.
TEST(CollisionWorld, ClearanceGridAnswersEqualTheExactTest) {
  auto holed = copyWithout(*tunnelMap(), [](const Eigen::Vector3d& c) {
    return c.x() > 8.0 && c.x() < 9.0 && c.y() > 2.0 && c.y() < 2.2 && c.z() > 0.0 && c.z() < 3.0;
  });
  std::vector<CollisionWorldParams> variants(4);
  variants[1].vehicle.kind = VehicleShape::Kind::Box;
  variants[1].vehicle.half_extents_m = Eigen::Vector3d(0.45, 0.3, 0.15);
  variants[1].margin_m = 0.13;
  variants[2].unknown_is_occupied = false;
  variants[2].vehicle.radius_m = 0.27;
  variants[3].free_bubble_center_m = Eigen::Vector3d(8.5, 1.5, 1.5);
  variants[3].free_bubble_radius_m = 1.2;
  std::mt19937 rng(7);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const CollisionWorld world(holed, variants[v]);
    const AlignedBox& b = world.bounds();
    std::uniform_real_distribution<double> ux(b.min_m.x(), b.max_m.x()),
        uy(b.min_m.y(), b.max_m.y()), uz(b.min_m.z(), b.max_m.z());
    std::uniform_real_distribution<double> along(1.0, 29.0), band(1.0, 2.0), height(0.0, 3.0);
    std::size_t free = 0, blocked = 0;
    for (int i = 0; i < 6000; ++i) {
      Eigen::Vector3d p;
      if (i % 2 == 0) {
        p = Eigen::Vector3d(ux(rng), uy(rng), uz(rng));
      } else {
        const double side = (i % 4 == 1) ? 1.0 : -1.0;
        p = Eigen::Vector3d(along(rng), side * band(rng), height(rng));
      }
      const bool fast = world.stateFree(p);
      ASSERT_EQ(fast, world.stateFreeExact(p)) << "variant " << v << " at " << p.transpose();
      (fast ? free : blocked) += 1;
    }
    EXPECT_GT(free, 300u) << v;  // both answers were exercised
    EXPECT_GT(blocked, 300u) << v;
    EXPECT_GT(world.stats().grid_bricks, 0u);
    EXPECT_GT(world.stats().mixed_bricks, 0u);
  }
}

TEST(CollisionWorld, MotionsAreCheckedAtTheGivenResolution) {
  const CollisionWorld world(tunnelMap(), {});
  EXPECT_TRUE(world.motionFree({2.0, 0.0, 1.5}, {28.0, 0.5, 1.2}, 0.1));
  EXPECT_FALSE(world.motionFree({10.0, 0.0, 1.5}, {10.0, 6.0, 1.5}, 0.1));  // through the wall
  // Through the bend's outer corner (x = 30, y = -2) and straight on: the wall beyond the bend.
  EXPECT_FALSE(world.motionFree({25.0, 0.0, 1.5}, {40.0, 0.0, 1.5}, 0.1));
  EXPECT_TRUE(world.motionFree({10.0, 0.0, 1.5}, {10.0, 0.0, 1.5}, 0.1));  // a point
  EXPECT_THROW(world.motionFree({10.0, 0.0, 1.5}, {11.0, 0.0, 1.5}, 0.0), std::invalid_argument);
  EXPECT_THROW(world.motionFree({10.0, 0.0, 1.5}, {11.0, 0.0, 1.5}, NAN), std::invalid_argument);
}

TEST(CollisionWorld, FirstInvalidSegmentFindsTheBlockedLeg) {
  const CollisionWorld world(tunnelMap(), {});
  const std::vector<Eigen::Vector3d> path = {
      {2.0, 0.0, 1.5}, {12.0, 0.0, 1.5}, {12.0, 5.0, 1.5}, {20.0, 0.0, 1.5}, {25.0, 0.0, 1.5}};
  EXPECT_EQ(world.firstInvalidSegment(path, 0, 0.1), std::optional<std::size_t>(1));
  EXPECT_EQ(world.firstInvalidSegment(path, 1, 0.1), std::optional<std::size_t>(1));
  EXPECT_EQ(world.firstInvalidSegment(path, 2, 0.1), std::optional<std::size_t>(2));
  EXPECT_EQ(world.firstInvalidSegment(path, 3, 0.1), std::nullopt);
  EXPECT_EQ(world.firstInvalidSegment(path, 10, 0.1), std::nullopt);
  EXPECT_THROW(world.firstInvalidSegment(path, 0, -1.0), std::invalid_argument);
}

TEST(CollisionWorld, InvalidParametersAreRejectedByName) {
  auto expectMessage = [](const CollisionWorldParams& params, const std::string& field) {
    try {
      const CollisionWorld world(tunnelMap(), params);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  CollisionWorldParams p;
  p.vehicle.radius_m = -0.1;
  expectMessage(p, "vehicle.radius_m");
  p = {};
  p.vehicle.kind = VehicleShape::Kind::Box;
  p.vehicle.half_extents_m.y() = 0.0;
  expectMessage(p, "vehicle.half_extents_m[1]");
  p = {};
  p.margin_m = -1.0;
  expectMessage(p, "margin_m");
  p = {};
  p.free_bubble_radius_m = NAN;
  expectMessage(p, "free_bubble_radius_m");
  p = {};
  p.bounds_m = AlignedBox{{0.0, 0.0, 0.0}, {10.0, 0.0, 3.0}};
  expectMessage(p, "bounds_m");
  p = {};
  p.bounds_m = AlignedBox{{-1e5, -1e5, -1e5}, {1e5, 1e5, 1e5}};
  expectMessage(p, "bounds_m");  // too large for the clearance grid
  EXPECT_THROW(CollisionWorld(nullptr, {}), std::invalid_argument);
  EXPECT_THROW(CollisionWorld(std::make_shared<octomap::OcTree>(0.2), {}), std::invalid_argument);
}

}  // namespace
}  // namespace hero::maps
