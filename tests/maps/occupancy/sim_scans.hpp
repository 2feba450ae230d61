#pragma once
// Simulated LiDAR scans for the occupancy map's tests and benchmarks: a VLP-16-like sim::LidarModel
// in a shipped mine world, each scan as the PCL cloud the map takes (sensor frame) with the
// sensor's pose. Header-only; links hero_sim_sensors.
#include <pcl/point_cloud.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>

#include "sim/sensors/lidar_cloud.hpp"
#include "sim/sensors/lidar_model.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::maps::test {

// The body at p_world with heading yaw_rad (level).
inline Eigen::Isometry3d bodyPose(const Eigen::Vector3d& p_world, double yaw_rad = 0.0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_world;
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

class SimScanner {
 public:
  SimScanner(const sim::MineWorld& world, const sim::LidarParams& params = {},
             std::uint64_t seed = 7)
      : lidar_(world, params, seed) {}

  // Scans from the body pose; cloud() and T_world_sensor() then hold the scan.
  void scan(const Eigen::Isometry3d& T_world_body) {
    lidar_.scan(T_world_body, stamp_us_ += 100'000, sim::EnvironmentConditions{}, scan_);
    sim::toPointCloud(scan_, cloud_);
  }
  const pcl::PointCloud<estimation::LidarPoint>& cloud() const { return cloud_; }
  const Eigen::Isometry3d& T_world_sensor() const { return scan_.T_world_lidar; }

 private:
  sim::LidarModel lidar_;
  sim::LidarScan scan_;
  pcl::PointCloud<estimation::LidarPoint> cloud_;
  TimeUs stamp_us_ = 0;
};

}  // namespace hero::maps::test
