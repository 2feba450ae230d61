// NearRock on the simulator's LiDAR in the test tunnel (walls at y = +-2 m, floor z = 0, closed
// at x = 0): the rock a blind landing keeps off, in world axes from the body origin, in clear air
// and in dense dust.
#include "planners/local/near_rock.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/planners/local/scan_fixture.hpp"

namespace hero::planners {
namespace {

using Eigen::Vector3d;

RockAround seen(test::ScanRig& rig, const Vector3d& body, double yaw_rad, double dust = 0.0,
                double roll_rad = 0.0) {
  NearRock near;
  const Eigen::Isometry3d T = test::bodyPose(body, yaw_rad, roll_rad);
  return near.observe(rig.scan(T, dust), T * rig.extrinsic(), rig.extrinsic(), 7);
}

TEST(NearRock, AWallHalfAMetreAwayIsSeenWithTheDirectionAwayFromIt) {
  test::ScanRig rig(test::world("test_tunnel"));
  // 0.5 m from the wall at y = 2, facing along the tunnel and across it: world axes either way.
  for (const double yaw : {0.0, 1.2, -2.5}) {
    const RockAround r = seen(rig, {10.0, 1.5, 1.0}, yaw);
    EXPECT_EQ(r.stamp_us, 7);
    EXPECT_GE(r.sectors, 3) << yaw;
    // The min_sector_points-th nearest of hundreds of returns: low by ~2.5 sigma of the range
    // noise.
    EXPECT_GT(r.nearest_m, 0.5 - 0.1) << yaw;
    EXPECT_LT(r.nearest_m, 0.5 + 0.02) << yaw;
    EXPECT_NEAR(r.away_world.x(), 0.0, 0.05) << yaw;
    EXPECT_NEAR(r.away_world.y(), -1.0, 0.01) << yaw;
  }
}

TEST(NearRock, TheTunnelsMiddleAndTheFloorUnderTheGearAreClear) {
  test::ScanRig rig(test::world("test_tunnel"));
  // 2 m from both walls (reach 1 m), in the air and standing on the floor (body 0.08 m up).
  for (const double z : {1.0, 0.08}) {
    const RockAround r = seen(rig, {10.0, 0.0, z}, 0.3);
    EXPECT_EQ(r.sectors, 0) << z;
    EXPECT_TRUE(std::isinf(r.nearest_m)) << z;
    EXPECT_EQ(r.away_world, Eigen::Vector2d::Zero()) << z;
  }
}

TEST(NearRock, DenseDustIsNotRock) {
  test::ScanRig rig(test::world("test_tunnel"));
  // Dust density 1: 30 % of the beams return from the cloud within 1 m. Over 20 scans (different
  // draws) the middle of the tunnel stays clear and the wall beside it stays where it is.
  for (int i = 0; i < 20; ++i) {
    const RockAround middle = seen(rig, {10.0 + 0.1 * i, 0.0, 1.0}, 0.1 * i, 1.0);
    EXPECT_EQ(middle.sectors, 0) << i;
    const RockAround wall = seen(rig, {10.0 + 0.1 * i, -1.4, 1.0}, 0.1 * i, 1.0);
    EXPECT_GT(wall.nearest_m, 0.6 - 0.1) << i;
    EXPECT_LT(wall.nearest_m, 0.6 + 0.02) << i;
    EXPECT_NEAR(wall.away_world.y(), 1.0, 0.01) << i;
  }
}

TEST(NearRock, TheTunnelsEndAndItsWallPushOutOfTheCorner) {
  test::ScanRig rig(test::world("test_tunnel"));
  const RockAround r = seen(rig, {0.6, 1.4, 1.0}, 0.0, 0.0, 0.05);
  EXPECT_GT(r.nearest_m, 0.6 - 0.1);
  EXPECT_LT(r.nearest_m, 0.6 + 0.02);
  EXPECT_GT(r.away_world.x(), 0.5);
  EXPECT_LT(r.away_world.y(), -0.5);
}

TEST(NearRock, ANonFiniteRotationSeesNothingANonFinitePositionDoesNotMatter) {
  test::ScanRig rig(test::world("test_tunnel"));
  const Eigen::Isometry3d T = test::bodyPose({10.0, 1.5, 1.0}, 0.0);
  const auto& cloud = rig.scan(T);
  NearRock near;
  Eigen::Isometry3d no_rotation = T;
  no_rotation.linear()(0, 0) = std::nan("");
  EXPECT_EQ(near.observe(cloud, no_rotation * rig.extrinsic(), rig.extrinsic(), 1).sectors, 0);
  Eigen::Isometry3d no_position = T;
  no_position.translation().setConstant(std::nan(""));
  const RockAround r = near.observe(cloud, no_position * rig.extrinsic(), rig.extrinsic(), 2);
  EXPECT_GE(r.sectors, 3);
  EXPECT_NEAR(r.away_world.y(), -1.0, 0.01);
  NearRockParams p;
  p.min_range_m = 2.0;
  try {
    NearRock rejected(p);
    FAIL() << "accepted min_range_m above reach_m";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("min_range_m"));
  }
}

}  // namespace
}  // namespace hero::planners
