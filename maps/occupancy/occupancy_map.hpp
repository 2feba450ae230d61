#pragma once
// The occupancy map HeRO builds from LiDAR scans at the estimated pose: an OctoMap (probabilistic
// octree of free / occupied / unknown voxels) that the frontier tracker explores and the planners'
// collision world is built from (docs/maps.md).
//
// Frames: the map is in the world frame (the estimate's odometry frame); a scan comes in the
// sensor frame with T_world_sensor, the pose of the sensor at the scan's stamp (no motion
// de-skewing: the scan is taken as cast from one pose).
//
// Thread-safety: none. The map has one writer (the mapping step); planners never read the live
// map but a snapshot() taken by that writer between scans.
//
// OctoMap and PCL stay out of this header (callers that need the tree include <octomap/OcTree.h>).
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace octomap {
class OcTree;
}
namespace pcl {
template <typename PointT>
class PointCloud;
}
namespace hero::estimation {
struct LidarPoint;
}

namespace hero::maps {

struct OccupancyMapParams {
  double resolution_m = 0.2;  // voxel edge, > 0
  // Returns closer than min_range_m are dropped (airborne dust, the airframe: estimation's dust
  // radius). Returns beyond max_range_m clear free space up to max_range_m and mark nothing
  // occupied (the long-range end of a beam is the least certain, and ray casting cost grows with
  // it). 0 <= min < max.
  double min_range_m = 0.5;
  double max_range_m = 30.0;
  // Sensor model, as OctoMap's: probability that a voxel holding a return is occupied (> 0.5), and
  // that a voxel a ray passed through is (< 0.5); log-odds are clamped to
  // [clamping_min, clamping_max] so the map stays able to change; a voxel is occupied above
  // occupancy_threshold. All in (0, 1), clamping_min < occupancy_threshold < clamping_max.
  double hit_probability = 0.7;
  double miss_probability = 0.4;
  double clamping_min = 0.1192;
  double clamping_max = 0.971;
  double occupancy_threshold = 0.5;
  // Edge of the PCL VoxelGrid cell the returns are averaged over (world frame) before ray casting;
  // 0 = the map resolution (one ray per hit voxel), else >= resolution_m / 4.
  double voxel_filter_leaf_m = 0.0;
  // Bound on the rays cast per scan after the filter (evenly thinned beyond it), so one scan's
  // insertion time is bounded whatever the sensor delivers. >= 1.
  int max_points_per_scan = 6000;
  // A beam without a return (NaN point) clears free space to max_range_m along its direction.
  // Off by default: in dust, fog or on absorbing rock a dropout is not free space. Needs an
  // organised cloud (height = rings, width = columns, the Velodyne-driver layout of
  // sim::toPointCloud): the beam direction is azimuth 2 pi column / width from +x about +z,
  // elevation linear from no_return_elevation_min_deg (row 0) to no_return_elevation_max_deg.
  bool clear_no_return_rays = false;
  double no_return_elevation_min_deg = -15.0;
  double no_return_elevation_max_deg = 15.0;
};

// Throws std::invalid_argument naming the field and its expected range.
void validate(const OccupancyMapParams& params);

// What one insertScan did.
struct ScanInsertStats {
  std::size_t points_in = 0;         // points in the cloud
  std::size_t points_valid = 0;      // finite returns at or beyond min_range_m
  std::size_t points_no_return = 0;  // non-finite points cast as free rays (clear_no_return_rays)
  std::size_t points_after_filter = 0;  // ray end points after the voxel filter
  // Rays cast: after the max_points_per_scan cap, less any leaving the octree's key range
  // (+-6.5 km at 0.2 m) or from an origin outside it.
  std::size_t points_inserted = 0;
  std::size_t free_voxels_updated = 0;      // distinct voxels updated as free
  std::size_t occupied_voxels_updated = 0;  // distinct voxels updated as occupied
  // World-frame box covering every voxel the update touched, aligned to voxel faces; empty
  // (isEmpty()) when nothing was updated. FrontierTracker::update takes it.
  Eigen::AlignedBox3d updated_box_world;
};

enum class VoxelState : std::uint8_t { Unknown, Free, Occupied };

struct MapCounts {
  std::size_t free_leaves = 0;      // leaf nodes of the (pruned) tree
  std::size_t occupied_leaves = 0;  // ditto
  std::size_t free_voxels = 0;      // voxels at the map resolution (a pruned leaf counts all its)
  std::size_t occupied_voxels = 0;  // ditto
};

class OccupancyMap {
 public:
  // An empty map. Throws std::invalid_argument on bad params (see validate).
  explicit OccupancyMap(const OccupancyMapParams& params = {});
  // A map read from an OctoMap binary file (.bt, as save() and octomap's writeBinary write); the
  // file's resolution replaces params.resolution_m. A .bt file holds only free / occupied, so the
  // voxels come back at OctoMap's clamping log-odds. Throws std::runtime_error when the file
  // cannot be read or is not a binary OctoMap.
  static OccupancyMap load(const std::string& path, OccupancyMapParams params = {});

  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // Inserts one scan: `cloud_sensor` in the sensor frame (NaN x y z = no return), T_world_sensor
  // the sensor's pose. Drops non-finite and too-close points, voxel-filters the rest in the world
  // frame, caps them at max_points_per_scan, then casts a ray from the sensor origin to each:
  // the voxels it crosses are updated as free, the voxel of its return as occupied (a voxel both
  // crossed and hit in one scan counts as hit). Throws std::invalid_argument when T_world_sensor
  // is not finite. Its own buffers are kept between scans (they grow to the largest scan); PCL's
  // VoxelGrid allocates its index arrays on every call, and the tree grows as it learns space.
  ScanInsertStats insertScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                             const Eigen::Isometry3d& T_world_sensor);

  // Writes the map as an OctoMap binary file (.bt: maximum-likelihood free / occupied, readable by
  // load(), octovis and OcTree::readBinary). Throws std::runtime_error naming the path when it
  // cannot be written.
  void save(const std::string& path) const;

  // An independent copy of the tree for a planner: later scans do not change it.
  std::unique_ptr<octomap::OcTree> snapshot() const;

  VoxelState state(const Eigen::Vector3d& p_world) const;
  MapCounts counts() const;
  double resolution() const { return params_.resolution_m; }
  const OccupancyMapParams& params() const { return params_; }
  const octomap::OcTree& tree() const { return *tree_; }

 private:
  struct Scratch;  // per-scan buffers, kept between scans

  OccupancyMap(const OccupancyMapParams& params, std::unique_ptr<octomap::OcTree> tree);
  // Applies one scan's updates (Morton code of the key, bit 63 set for a hit); sorts `updates`.
  void applyUpdates(std::vector<std::uint64_t>& updates, std::vector<std::uint64_t>& sort_tmp);

  OccupancyMapParams params_;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace hero::maps
