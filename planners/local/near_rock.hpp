#pragma once
// The rock horizontally near the vehicle, from one LiDAR scan: what a blind descent needs to keep
// off the walls. With every velocity source lost, an attitude-only landing flies level on an
// attitude that is never exactly level. A 0.8 deg error drifted a deep-mine campaign landing
// 1.8 m, into the wall at 0.6 m/s. The LiDAR usually still sees that wall, even in dust.
//
// Robust to dust by construction. A return must be coherent with its ring neighbours
// (scan_coherence.hpp); the coherent returns horizontally nearer than reach_m, in a band about the
// body origin's height, are binned into azimuth sectors of the world's horizontal plane. A sector
// is rock only when it holds at least min_sector_points of them, and its distance is the
// min_sector_points-th nearest (of hundreds of returns off a wall: short of the wall by about 2.5
// sigma of the range noise, 7 cm on the simulated VLP-16, so the vehicle keeps off a little early).
// A wall within a metre gives a sector hundreds of coherent returns,
// while dust that survives the coherence test gives a few per scan.
//
// Frames: the scan in the sensor frame, T_world_sensor its pose. Only the rotation and the
// extrinsic matter: everything is relative to the body origin, in world axes. Pure, no clock; no
// allocation. Not thread-safe (one object per caller).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <limits>

#include "estimation/time.hpp"

namespace pcl {
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace hero::estimation {
struct LidarPoint;
}  // namespace hero::estimation

namespace hero::planners {

// What one scan saw of the rock nearer than NearRockParams::reach_m (world axes, from the body
// origin): the nearest rock's horizontal distance, and the direction away from all of it (the
// sectors' unit directions weighted by how far inside reach_m each is; zero when nothing is near
// or it cancels out between two walls).
struct RockAround {
  TimeUs stamp_us = -1;  // the scan's; < 0: no scan seen
  int sectors = 0;       // rock sectors
  double nearest_m = std::numeric_limits<double>::infinity();
  Eigen::Vector2d away_world = Eigen::Vector2d::Zero();  // unit or zero
  double reach_m = 0.0;                                  // NearRockParams::reach_m
};

struct NearRockParams {
  // Horizontal distance from the body origin within which rock is reported, (0, 5] m.
  double reach_m = 1.0;
  // Rock counts from this far below the body origin, [0, 1] m (the floor under the gear, 0.08 m
  // down on the simulated vehicle, does not), to this far above it, (0, 10] m.
  double band_below_m = 0.02;
  double band_above_m = 0.5;
  // Returns nearer than this (the airframe) are ignored, [0, reach_m).
  double min_range_m = 0.2;
  // Coherence of a return with its ring neighbours (scan_coherence.hpp), organised clouds only.
  double coherence_tolerance_m = 0.12;
  int coherence_columns = 2;  // [1, 16]
  // A sector holding fewer coherent returns in the band is clear, [1, 16].
  int min_sector_points = 5;
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const NearRockParams& params);

class NearRock {
 public:
  static constexpr int kSectors = 36;  // 10 deg each

  // Throws std::invalid_argument on invalid params.
  explicit NearRock(const NearRockParams& params = {});
  const NearRockParams& params() const { return params_; }

  // What the scan taken at stamp_us saw. T_body_sensor: the sensor's extrinsic. A non-finite
  // rotation (or extrinsic) sees nothing; the pose's translation is not read.
  RockAround observe(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                     const Eigen::Isometry3d& T_world_sensor,
                     const Eigen::Isometry3d& T_body_sensor, TimeUs stamp_us);

 private:
  struct Sector {
    // The min_sector_points nearest coherent returns' horizontal offsets, sorted by distance.
    std::array<Eigen::Vector2d, 16> kept;
    std::array<double, 16> distance_m;
    int count = 0;
  };

  NearRockParams params_;
  std::array<Sector, kSectors> sectors_;
};

}  // namespace hero::planners
