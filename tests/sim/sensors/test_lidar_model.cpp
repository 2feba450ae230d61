// The simulated 3-D LiDAR in the shipped worlds: ranges against test_tunnel's analytic walls, the
// PCL cloud's layout, dust as estimation's checks see it, and determinism.
#include "sim/sensors/lidar_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "estimation/sensor_checks/lidar_checks.hpp"
#include "sim/sensors/lidar_cloud.hpp"

namespace hero::sim {
namespace {

using Eigen::Vector3d;

const MineWorld& tunnel() {
  static const MineWorld w = MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
  return w;
}

Eigen::Isometry3d pose(const Vector3d& p_world, double yaw_rad = 0.0, double roll_rad = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_world;
  T.linear() = (Eigen::AngleAxisd(yaw_rad, Vector3d::UnitZ()) *
                Eigen::AngleAxisd(roll_rad, Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// Distance along d from o to the first of test_tunnel's first-stretch surfaces (walls y = +-2,
// floor z = 0, ceiling z = 3, closed start x = 0), and the cosine of the incidence angle there.
struct Expected {
  double range_m = std::numeric_limits<double>::infinity();
  double cos_incidence = 1.0;
};
Expected analyticTunnel(const Vector3d& o, const Vector3d& d) {
  Expected e;
  const auto plane = [&](int axis, double at) {
    if (std::abs(d[axis]) < 1e-12) return;
    const double t = (at - o[axis]) / d[axis];
    if (t > 0.0 && t < e.range_m) {
      e.range_m = t;
      e.cos_incidence = std::abs(d[axis]);
    }
  };
  plane(1, 2.0);
  plane(1, -2.0);
  plane(2, 0.0);
  plane(2, 3.0);
  plane(0, 0.0);
  return e;
}

LidarParams quietParams() {
  LidarParams p;
  p.invalid_return_probability = 0.0;
  return p;
}

TEST(LidarModel, RangesMatchTheAnalyticTunnel) {
  LidarModel lidar(tunnel(), quietParams(), 11);
  const Eigen::Isometry3d T_world_body = pose({8.0, 0.4, 1.1}, 0.3);
  LidarScan scan;
  lidar.scan(T_world_body, 1'000'000, EnvironmentConditions{}, scan);
  ASSERT_EQ(scan.rings, 16);
  ASSERT_EQ(scan.columns, 1800);
  ASSERT_EQ(scan.range_m.size(), 16u * 1800u);
  EXPECT_EQ(scan.stamp_us, 1'000'000);
  EXPECT_TRUE(scan.T_world_lidar.isApprox(T_world_body * lidar.params().T_body_lidar));
  const double cell = tunnel().grid().resolution();
  const double noise = lidar.params().range_noise_std_m;
  int compared = 0, missing = 0;
  double sum_error = 0.0;
  for (int ring = 0; ring < scan.rings; ++ring) {
    for (int column = 0; column < scan.columns; ++column) {
      const float r = scan.range_m[static_cast<std::size_t>(ring) * scan.columns + column];
      if (std::isnan(r)) {
        ++missing;
        continue;
      }
      const Vector3d d = scan.T_world_lidar.linear() * lidarBeamDirection(scan, ring, column);
      const Vector3d o = scan.T_world_lidar.translation();
      const Expected e = analyticTunnel(o, d);
      // Beyond the bend the tunnel turns; grazing beams have no useful one-cell bound.
      if ((o + e.range_m * d).x() > 28.0 || e.cos_incidence < 0.2) continue;
      ++compared;
      sum_error += r - e.range_m;
      // One cell across the surface, stretched along the beam by the incidence, plus 5 sigma.
      ASSERT_NEAR(r, e.range_m, cell / e.cos_incidence + 5.0 * noise)
          << "ring " << ring << " column " << column;
    }
  }
  EXPECT_EQ(missing, 0) << "a closed tunnel in clear air returns every beam";
  EXPECT_GT(compared, 20000);
  // No systematic bias beyond half a cell.
  EXPECT_LT(std::abs(sum_error / compared), 0.5 * cell);
}

TEST(LidarModel, CloudIsOrganizedInTheLidarFrame) {
  LidarModel lidar(tunnel(), LidarParams{}, 5);
  LidarScan scan;
  lidar.scan(pose({10.0, 0.0, 1.5}), 42, EnvironmentConditions{}, scan);
  pcl::PointCloud<LidarPoint> cloud;
  toPointCloud(scan, cloud);
  ASSERT_EQ(cloud.width, 1800u);
  ASSERT_EQ(cloud.height, 16u);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_EQ(cloud.header.stamp, 42u);
  for (int ring = 0; ring < 16; ring += 5) {
    for (int column = 0; column < 1800; column += 97) {
      const LidarPoint& p = cloud.at(column, ring);
      EXPECT_EQ(p.ring, ring);
      const float r = scan.range_m[static_cast<std::size_t>(ring) * 1800 + column];
      if (std::isnan(r)) {
        EXPECT_TRUE(std::isnan(p.x));
        continue;
      }
      EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), r, 1e-4);
    }
  }
  // Column 450 looks along the LiDAR's +y (azimuth 90 deg) at the left wall, 2 m from the axis;
  // the lowest ring looks down by 15 deg.
  const LidarPoint& left = cloud.at(450, 7);
  EXPECT_NEAR(left.y, 2.0, 0.2);
  EXPECT_NEAR(left.x, 0.0, 1e-3);
  EXPECT_LT(cloud.at(0, 0).z, 0.0);
}

// Dust: estimation's checks on the cloud see more beams without a usable return and more returns
// inside the dust radius, and both grow with the density.
TEST(LidarModel, DustRaisesInvalidAndNearReturns) {
  LidarModel lidar(tunnel(), LidarParams{}, 21);
  LidarScan scan;
  pcl::PointCloud<LidarPoint> cloud;
  const auto checks = [&](double dust) {
    EnvironmentConditions env;
    env.dust_density = dust;
    lidar.scan(pose({15.0, -0.5, 1.4}, 0.1), 0, env, scan);
    toPointCloud(scan, cloud);
    return std::make_pair(estimation::checkInvalidReturns(cloud),
                          estimation::checkNearReturns(cloud));
  };
  const auto [clear_invalid, clear_near] = checks(0.0);
  const auto [light_invalid, light_near] = checks(0.3);
  const auto [thick_invalid, thick_near] = checks(1.0);
  EXPECT_TRUE(clear_invalid.pass) << clear_invalid.value;
  EXPECT_TRUE(clear_near.pass);
  EXPECT_LT(clear_invalid.value, 0.01);  // the base dropout rate only
  EXPECT_EQ(clear_near.value, 0.0);      // no wall within 0.5 m of the sensor here
  EXPECT_GT(light_invalid.value, clear_invalid.value + 0.05);
  EXPECT_GT(thick_invalid.value, light_invalid.value + 0.1);
  EXPECT_GT(light_near.value, 0.01);
  EXPECT_GT(thick_near.value, light_near.value);
  EXPECT_FALSE(thick_invalid.pass);
  EXPECT_FALSE(thick_near.pass);
}

TEST(LidarModel, SameSeedSameScan) {
  EnvironmentConditions env;
  env.dust_density = 0.4;
  const auto run = [&](std::uint64_t seed) {
    LidarModel lidar(tunnel(), LidarParams{}, seed);
    LidarScan a, b;
    lidar.scan(pose({12.0, 0.2, 1.0}), 0, env, a);
    lidar.scan(pose({12.1, 0.2, 1.0}), 100'000, env, b);
    std::vector<float> out = a.range_m;
    out.insert(out.end(), b.range_m.begin(), b.range_m.end());
    return out;
  };
  const std::vector<float> first = run(3), again = run(3), other = run(4);
  ASSERT_EQ(first.size(), again.size());
  // Bitwise equal, NaN included (NaN != NaN, so compare bits).
  EXPECT_EQ(0, std::memcmp(first.data(), again.data(), first.size() * sizeof(float)));
  EXPECT_NE(0, std::memcmp(first.data(), other.data(), first.size() * sizeof(float)));
}

const MineWorld& mineEntrance() {
  static const MineWorld w = MineWorld::load(std::string(HERO_WORLDS_DIR) + "/mine_entrance.yaml");
  return w;
}

// With noise and effects off and a range window that passes everything, a scan holds exactly
// what castRay gives for each of its beams: the ring-parallel cast is the per-ray result.
TEST(LidarModel, ScanEqualsOneCastRayPerBeam) {
  LidarParams p;
  p.range_noise_std_m = 0.0;
  p.invalid_return_probability = 0.0;
  p.min_range_m = 1e-6;
  struct Case {
    const MineWorld* world;
    Vector3d p_world;
    double yaw_rad, roll_rad;
  };
  const Case cases[] = {{&tunnel(), {8.0, 0.4, 1.1}, 0.3, 0.0},
                        {&tunnel(), {23.0, -1.2, 2.4}, 2.1, 0.4},
                        {&mineEntrance(), {60.0, 2.5, 0.4}, 0.04, 0.0},
                        {&mineEntrance(), {250.0, 0.0, -4.6}, 0.8, 0.2},
                        {&mineEntrance(), {-20.0, 0.0, 1.9}, 0.0, 0.0}};
  for (const Case& c : cases) {
    for (int threads : {1, 2, 3}) {
      p.cast_threads = threads;
      LidarModel lidar(*c.world, p, 7);
      LidarScan scan;
      lidar.scan(pose(c.p_world, c.yaw_rad, c.roll_rad), 0, EnvironmentConditions{}, scan);
      ASSERT_EQ(scan.range_m.size(), 28'800u);
      int mismatches = 0, returns = 0;
      for (int ring = 0; ring < scan.rings; ++ring) {
        for (int column = 0; column < scan.columns; ++column) {
          const Vector3d d = scan.T_world_lidar.linear() * lidarBeamDirection(scan, ring, column);
          const std::optional<double> r =
              c.world->castRay(scan.T_world_lidar.translation(), d, p.max_range_m);
          const float expected = r && *r >= p.min_range_m ? static_cast<float>(*r)
                                                          : std::numeric_limits<float>::quiet_NaN();
          const float got = scan.range_m[static_cast<std::size_t>(ring * scan.columns + column)];
          returns += got == got;
          mismatches += std::memcmp(&expected, &got, sizeof(float)) != 0;
        }
      }
      EXPECT_EQ(mismatches, 0) << "at " << c.p_world.transpose() << " with " << threads
                               << " threads";
      EXPECT_GT(returns, 10'000);
    }
  }
}

// The noise is drawn in beam order and applied per chunk by whichever thread cast it (the caller
// for chunks cast before the draws were done): any number of cast threads gives the same scan.
TEST(LidarModel, ScanDoesNotDependOnCastThreads) {
  EnvironmentConditions env;
  env.dust_density = 0.3;
  const auto run = [&](int threads) {
    LidarParams p;
    p.cast_threads = threads;
    LidarModel lidar(tunnel(), p, 9);
    LidarScan a, b;
    lidar.scan(pose({12.0, 0.2, 1.0}), 0, env, a);
    lidar.scan(pose({30.0, -0.5, 1.4}, 1.0), 100'000, env, b);
    std::vector<float> out = a.range_m;
    out.insert(out.end(), b.range_m.begin(), b.range_m.end());
    return out;
  };
  const std::vector<float> one = run(1);
  for (int threads : {2, 4, 16}) {
    const std::vector<float> many = run(threads);
    ASSERT_EQ(one.size(), many.size());
    EXPECT_EQ(0, std::memcmp(one.data(), many.data(), one.size() * sizeof(float))) << threads;
  }
}

TEST(LidarModel, RejectsBadParameters) {
  LidarParams p;
  p.rings = 0;
  EXPECT_THROW(LidarModel(tunnel(), p, 1), std::invalid_argument);
  p = LidarParams{};
  p.min_range_m = 200.0;
  EXPECT_THROW(LidarModel(tunnel(), p, 1), std::invalid_argument);
  p = LidarParams{};
  p.invalid_return_probability = 1.5;
  EXPECT_THROW(LidarModel(tunnel(), p, 1), std::invalid_argument);
  p = LidarParams{};
  p.cast_threads = 0;
  EXPECT_THROW(LidarModel(tunnel(), p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace hero::sim
