#pragma once
// Simulated scans for the Local behaviours' tests: the simulator's LiDAR in a shipped world, at a
// chosen pose, as the PCL cloud the estimator takes, with the HeroState an estimator would give
// (attitude from the truth, optionally with a wrong yaw: Local must not use it).
#include <pcl/point_cloud.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <string>

#include "estimation/hero_state.hpp"
#include "sim/sensors/lidar_cloud.hpp"
#include "sim/sensors/lidar_model.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::planners::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

inline const sim::MineWorld& world(const std::string& name) {
  if (name == "test_tunnel") {
    static const sim::MineWorld tunnel =
        sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
    return tunnel;
  }
  static const sim::MineWorld entrance =
      sim::MineWorld::load(std::string(HERO_WORLDS_DIR) + "/mine_entrance.yaml");
  return entrance;
}

inline Eigen::Isometry3d bodyPose(const Eigen::Vector3d& p_world, double yaw_rad,
                                  double roll_rad = 0.0, double pitch_rad = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_world;
  T.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// The state a good estimator gives in Local: attitude right up to its yaw, which may be off.
inline estimation::HeroState stateAt(const Eigen::Isometry3d& T_world_body,
                                     double yaw_error_rad = 0.0) {
  estimation::HeroState s;
  s.valid = true;
  s.q_world_body = Eigen::Quaterniond(
      Eigen::AngleAxisd(yaw_error_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      T_world_body.linear());
  s.p_world.setConstant(std::numeric_limits<double>::quiet_NaN());  // no position in Local
  s.quality = {false, true, true, true, true};
  return s;
}

// An axis-aligned box in the world (a crate, a fallen rock) that the scan's beams hit first when
// it is nearer than the wall they hit.
struct Crate {
  Eigen::Vector3d min_world, max_world;
};

inline void addCrate(sim::LidarScan& scan, const Crate& crate) {
  const Eigen::Vector3d o = scan.T_world_lidar.translation();
  for (int ring = 0; ring < scan.rings; ++ring) {
    for (int column = 0; column < scan.columns; ++column) {
      const Eigen::Vector3d d =
          scan.T_world_lidar.linear() * sim::lidarBeamDirection(scan, ring, column);
      double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          if (o[a] < crate.min_world[a] || o[a] > crate.max_world[a]) t0 = t1 + 1.0;
          continue;
        }
        double ta = (crate.min_world[a] - o[a]) / d[a], tb = (crate.max_world[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 > t1 || t0 <= 0.0) continue;
      float& r = scan.range_m[static_cast<std::size_t>(ring) * scan.columns + column];
      if (std::isnan(r) || t0 < r) r = static_cast<float>(t0);
    }
  }
}

// One scan from T_world_body with the default VLP-16 layout.
struct ScanRig {
  explicit ScanRig(const sim::MineWorld& w, std::uint64_t seed = 7) : lidar(w, params(), seed) {}
  static sim::LidarParams params() {
    sim::LidarParams p;
    p.cast_threads = 1;
    return p;
  }
  const pcl::PointCloud<sim::LidarPoint>& scan(const Eigen::Isometry3d& T_world_body,
                                               double dust = 0.0, const Crate* crate = nullptr,
                                               TimeUs stamp_us = 1'000'000) {
    sim::EnvironmentConditions env;
    env.dust_density = dust;
    lidar.scan(T_world_body, stamp_us, env, raw);
    if (crate) addCrate(raw, *crate);
    sim::toPointCloud(raw, cloud);
    return cloud;
  }
  Eigen::Isometry3d extrinsic() const { return lidar.params().T_body_lidar; }

  sim::LidarModel lidar;
  sim::LidarScan raw;
  pcl::PointCloud<sim::LidarPoint> cloud;
};

}  // namespace hero::planners::test
