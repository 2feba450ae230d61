// The corridor from one simulated LiDAR scan: axis, wall distances and offset against the shipped
// worlds' geometry at known offsets, yaws and tilts; the free distance ahead and dead ends; dust,
// dropouts, a side alcove; bad input.
#include "planners/local/corridor_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "tests/planners/local/scan_fixture.hpp"

namespace hero::planners {
namespace {

using test::bodyPose;
using test::kDeg;
using test::ScanRig;
using test::stateAt;
using test::world;

double axisError(double estimated, double expected) {
  return std::abs(std::remainder(estimated - expected, 3.14159265358979323846));
}

// test_tunnel's first stretch: walls at y = +-2, floor 0, ceiling 3, along world x.
TEST(CorridorEstimator, TestTunnelOffsetsAndAxisAtKnownPosesAreAccurate) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  double worst_offset = 0.0, worst_axis = 0.0;
  for (double y : {-1.0, -0.4, 0.0, 0.7}) {
    for (double yaw_deg : {-30.0, -10.0, 0.0, 20.0}) {
      const Eigen::Isometry3d T = bodyPose({12.0, y, 1.5}, yaw_deg * kDeg);
      const CorridorEstimate c = est.estimate(rig.scan(T), rig.extrinsic(), stateAt(T));
      ASSERT_TRUE(c.valid) << c.reason << " at y " << y << " yaw " << yaw_deg;
      ASSERT_TRUE(c.left_found && c.right_found);
      // The tunnel runs at -yaw in the heading frame; the walls are 2 -+ y away.
      worst_axis = std::max(worst_axis, axisError(c.axis_rad, -yaw_deg * kDeg));
      worst_offset = std::max(worst_offset, std::abs(c.offset_m - y));
      EXPECT_NEAR(c.left_m, 2.0 - y, 0.1);
      EXPECT_NEAR(c.right_m, 2.0 + y, 0.1);
      EXPECT_NEAR(c.width_m, 4.0, 0.15);
      EXPECT_GT(c.confidence, 0.5);
    }
  }
  std::printf("test_tunnel: worst offset error %.3f m, worst axis error %.2f deg\n", worst_offset,
              worst_axis / kDeg);
  EXPECT_LT(worst_offset, 0.08);
  EXPECT_LT(worst_axis, 1.0 * kDeg);
}

TEST(CorridorEstimator, TheEstimatesYawIsNotUsedAndRollAndPitchAreLevelledOut) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  const Eigen::Isometry3d T = bodyPose({15.0, 0.5, 1.4}, 10.0 * kDeg, 8.0 * kDeg, -6.0 * kDeg);
  const auto& cloud = rig.scan(T);
  const CorridorEstimate right_yaw = est.estimate(cloud, rig.extrinsic(), stateAt(T));
  const CorridorEstimate wrong_yaw = est.estimate(cloud, rig.extrinsic(), stateAt(T, 1.3));
  ASSERT_TRUE(right_yaw.valid);
  EXPECT_NEAR(right_yaw.offset_m, 0.5, 0.1);
  EXPECT_LT(axisError(right_yaw.axis_rad, -10.0 * kDeg), 1.5 * kDeg);
  EXPECT_NEAR(wrong_yaw.axis_rad, right_yaw.axis_rad, 1e-9);
  EXPECT_NEAR(wrong_yaw.offset_m, right_yaw.offset_m, 1e-9);
  // Without the levelling (the state says level) the 8 deg roll would tilt the slice into the
  // floor and the ceiling; with it the walls come out right.
  estimation::HeroState level = stateAt(bodyPose({15.0, 0.5, 1.4}, 10.0 * kDeg));
  const CorridorEstimate unlevelled = est.estimate(cloud, rig.extrinsic(), level);
  EXPECT_GT(std::abs(unlevelled.offset_m - 0.5) + std::abs(unlevelled.width_m - 4.0),
            std::abs(right_yaw.offset_m - 0.5) + std::abs(right_yaw.width_m - 4.0));
}

// mine_entrance's adit: rough walls (0.15 m), width 5.0 -> 4.5 m, a 2.4 deg bearing, a declining
// floor. First leg from the portal (0, 0, 0) to (120, 5, -3).
TEST(CorridorEstimator, RoughAditWallsAtKnownOffsetsAndYaws) {
  const sim::MineWorld& w = world("mine_entrance");
  ScanRig rig(w);
  CorridorEstimator est;
  const double bearing = std::atan2(5.0, 120.0);
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d normal(-along.y(), along.x());
  double worst_offset = 0.0, worst_axis = 0.0;
  for (double s : {40.0, 70.0, 100.0}) {
    for (double off : {-1.0, 0.0, 0.8}) {
      for (double yaw_deg : {-15.0, 0.0, 25.0}) {
        const Eigen::Vector2d xy = s * along + off * normal;
        const double z = w.floorHeightAt(xy.x(), xy.y()) + 1.5;
        const Eigen::Isometry3d T = bodyPose({xy.x(), xy.y(), z}, bearing + yaw_deg * kDeg);
        const CorridorEstimate c = est.estimate(rig.scan(T), rig.extrinsic(), stateAt(T));
        ASSERT_TRUE(c.valid && c.left_found && c.right_found) << c.reason << " at " << s;
        worst_offset = std::max(worst_offset, std::abs(c.offset_m - off));
        worst_axis = std::max(worst_axis, axisError(c.axis_rad, -yaw_deg * kDeg));
        const double width = 5.0 - 0.5 * s / 120.0;
        EXPECT_NEAR(c.width_m, width, 0.35) << "at " << s;
      }
    }
  }
  std::printf("mine_entrance adit: worst offset error %.3f m, worst axis error %.2f deg\n",
              worst_offset, worst_axis / kDeg);
  EXPECT_LT(worst_offset, 0.25);
  EXPECT_LT(worst_axis, 3.0 * kDeg);
}

// Beside the alcove (an ellipsoid pocket 12 m long on the adit's left at x = 180) the left wall is
// gone; the axis and the right wall hold.
TEST(CorridorEstimator, BesideASideAlcoveTheAxisAndTheOtherWallHold) {
  const sim::MineWorld& w = world("mine_entrance");
  ScanRig rig(w);
  CorridorEstimator est;
  // Second leg of the adit: (120, 5, -3) to (250, 0, -6), width 4.5 m.
  const double bearing = std::atan2(-5.0, 130.0);
  const Eigen::Vector2d a(120.0, 5.0);
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d normal(-along.y(), along.x());
  const Eigen::Vector2d xy = a + (60.0 / std::cos(bearing)) * along;  // x = 180
  const double z = w.floorHeightAt(xy.x(), xy.y()) + 1.5;
  const Eigen::Isometry3d T = bodyPose({xy.x(), xy.y(), z}, bearing + 5.0 * kDeg);
  const CorridorEstimate c = est.estimate(rig.scan(T), rig.extrinsic(), stateAt(T));
  ASSERT_TRUE(c.valid) << c.reason;
  EXPECT_LT(axisError(c.axis_rad, -5.0 * kDeg), 3.0 * kDeg);
  ASSERT_TRUE(c.right_found);
  EXPECT_NEAR(c.right_m, 2.25, 0.3);
  (void)normal;
}

// Approaching the junction j1 (250, 0, -6; a 3.5 m column where the north and south branches
// leave at about +-50 deg): the adit's own walls still give its axis, not a branch's.
TEST(CorridorEstimator, ApproachingAJunctionTheAxisStaysTheTunnels) {
  const sim::MineWorld& w = world("mine_entrance");
  ScanRig rig(w);
  CorridorEstimator est;
  const double bearing = std::atan2(-5.0, 130.0);
  const Eigen::Vector2d along(std::cos(bearing), std::sin(bearing));
  for (double before : {12.0, 8.0, 6.0}) {
    const Eigen::Vector2d xy = Eigen::Vector2d(250.0, 0.0) - before * along;
    const double z = w.floorHeightAt(xy.x(), xy.y()) + 1.5;
    const Eigen::Isometry3d T = bodyPose({xy.x(), xy.y(), z}, bearing - 4.0 * kDeg);
    const CorridorEstimate c = est.estimate(rig.scan(T), rig.extrinsic(), stateAt(T));
    ASSERT_TRUE(c.valid) << c.reason << " " << before << " m before the junction";
    EXPECT_LT(axisError(c.axis_rad, 4.0 * kDeg), 3.0 * kDeg) << before << " m before";
  }
}

TEST(CorridorEstimator, FreeDistanceAheadAndTheDeadEndAtTheClosedStart) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  // Facing the closed start (x = 0) from x = 3.2, slightly off-centre and yawed.
  const Eigen::Isometry3d T = bodyPose({3.2, 0.3, 1.5}, (180.0 - 8.0) * kDeg);
  const CorridorEstimate c = est.estimate(rig.scan(T), rig.extrinsic(), stateAt(T));
  ASSERT_TRUE(c.valid) << c.reason;
  EXPECT_NEAR(c.free_ahead_m, 3.2, 0.2);
  EXPECT_TRUE(c.end_wall);
  // Down the open tunnel the free distance runs to the bend's outer wall (x ~ 34 at y 0).
  const Eigen::Isometry3d open = bodyPose({10.0, 0.0, 1.5}, 0.0);
  const CorridorEstimate o = est.estimate(rig.scan(open), rig.extrinsic(), stateAt(open));
  ASSERT_TRUE(o.valid);
  EXPECT_GT(o.free_ahead_m, 20.0);
  EXPECT_FALSE(o.end_wall);
}

TEST(CorridorEstimator, ACrateAheadBlocksTheBandButIsNotADeadEnd) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  const test::Crate crate{{12.0, -0.4, 0.0}, {12.6, 0.4, 2.0}};
  const Eigen::Isometry3d T = bodyPose({9.5, 0.1, 1.5}, 3.0 * kDeg);
  const CorridorEstimate c = est.estimate(rig.scan(T, 0.0, &crate), rig.extrinsic(), stateAt(T));
  ASSERT_TRUE(c.valid) << c.reason;
  EXPECT_NEAR(c.free_ahead_m, 2.5, 0.2);
  EXPECT_FALSE(c.end_wall);
  EXPECT_NEAR(c.offset_m, 0.1, 0.1);  // the walls are still found beside it
}

TEST(CorridorEstimator, DustNearReturnsDoNotStopItOrMoveTheWalls) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  const Eigen::Isometry3d T = bodyPose({10.0, -0.6, 1.5}, -12.0 * kDeg);
  for (double dust : {0.3, 0.6, 1.0}) {
    const auto& cloud = rig.scan(T, dust);
    int near = 0;
    for (const auto& p : cloud.points) {
      if (std::isfinite(p.x) && std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z) < 1.0) ++near;
    }
    ASSERT_GT(near, 1000) << "the scan should be full of dust at density " << dust;
    const CorridorEstimate c = est.estimate(cloud, rig.extrinsic(), stateAt(T));
    ASSERT_TRUE(c.valid) << c.reason << " at dust " << dust;
    EXPECT_NEAR(c.offset_m, -0.6, 0.15) << "dust " << dust;
    EXPECT_LT(axisError(c.axis_rad, 12.0 * kDeg), 2.0 * kDeg) << "dust " << dust;
    EXPECT_GT(c.free_ahead_m, 15.0) << "a dust return taken for an obstacle at dust " << dust;
  }
}

TEST(CorridorEstimator, DropoutsOfHalfTheBeamsAreTolerated) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  const Eigen::Isometry3d T = bodyPose({20.0, 0.4, 1.6}, 15.0 * kDeg);
  pcl::PointCloud<sim::LidarPoint> cloud = rig.scan(T);
  std::mt19937 rng(3);
  std::bernoulli_distribution drop(0.5);
  for (auto& p : cloud.points) {
    if (drop(rng)) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  }
  const CorridorEstimate c = est.estimate(cloud, rig.extrinsic(), stateAt(T));
  ASSERT_TRUE(c.valid) << c.reason;
  EXPECT_NEAR(c.offset_m, 0.4, 0.1);
  EXPECT_LT(axisError(c.axis_rad, -15.0 * kDeg), 1.5 * kDeg);
}

TEST(CorridorEstimator, BadInputGivesAnInvalidEstimateWithAReason) {
  ScanRig rig(world("test_tunnel"));
  CorridorEstimator est;
  const Eigen::Isometry3d T = bodyPose({10.0, 0.0, 1.5}, 0.0);
  const auto& cloud = rig.scan(T);
  estimation::HeroState invalid = stateAt(T);
  invalid.valid = false;
  EXPECT_FALSE(est.estimate(cloud, rig.extrinsic(), invalid).valid);
  estimation::HeroState nan = stateAt(T);
  nan.q_world_body.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
  const CorridorEstimate c = est.estimate(cloud, rig.extrinsic(), nan);
  EXPECT_FALSE(c.valid);
  EXPECT_NE(std::string(c.reason).find("attitude"), std::string::npos);
  const pcl::PointCloud<sim::LidarPoint> empty;
  const CorridorEstimate e = est.estimate(empty, rig.extrinsic(), stateAt(T));
  EXPECT_FALSE(e.valid);
  EXPECT_NE(std::string(e.reason).find("too few"), std::string::npos);
}

TEST(CorridorEstimator, ParametersOutOfRangeAreRejectedByName) {
  CorridorParams p;
  p.min_range_m = -1.0;
  try {
    CorridorEstimator bad(p);
    FAIL() << "accepted a negative min_range_m";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_range_m"), std::string::npos);
  }
  p = {};
  p.max_wall_distance_m = 0.1;  // below min_wall_distance_m
  EXPECT_THROW(CorridorEstimator{p}, std::invalid_argument);
  p = {};
  p.end_wall_coverage = 1.5;
  EXPECT_THROW(CorridorEstimator{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hero::planners
