#pragma once
// Frontiers of the occupancy map for exploration: where known free space meets unknown space, the
// places a vehicle should fly to to see more of the mine (docs/maps.md).
//
// A frontier voxel is a known-free voxel (map resolution) with an unknown 6-neighbour u (a
// horizontal one unless vertical_openings) that looks like an opening rather than a hole in a
// 16-beam scan: the unknown space goes on behind u for min_unknown_depth_voxels voxels in the
// same direction; it spans opening_half_width_voxels on both sides of u across that direction
// (a face, not the thin slab between two beams' fans or the unobserved floor under free space);
// and u is farther than surface_shell_m (chessboard distance) from every occupied voxel (an
// unknown patch of wall, floor or ceiling between two beams' returns lies within the shell of
// the returns around it). Optionally only voxels whose centre is inside bounds_world count.
//
// FrontierTracker keeps the frontier set of a map across scans: update() re-examines only the
// box a scan touched, grown by the reach of the test above, and gives the same set as
// recompute() over the whole map. clusters() groups the set into connected components and
// proposes viewpoints for each. Frames: world (the map's). Not thread-safe; holds no reference to
// the map between calls.
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "maps/occupancy/occupancy_map.hpp"
#include "maps/occupancy/voxel_key_set.hpp"

namespace hero::maps {

struct FrontierParams {
  // Only frontier voxels whose centre lies in this box (e.g. a z band: x, y unbounded) are kept;
  // an empty box (the default) keeps all.
  Eigen::AlignedBox3d bounds_world;
  // Unknown voxels within this distance of an occupied voxel are unobserved surface, not an
  // opening. 0 .. 2 m.
  double surface_shell_m = 0.6;
  // Unknown voxels needed in a row behind the frontier, along the neighbour's direction. 1 .. 8.
  int min_unknown_depth_voxels = 5;
  // Unknown voxels needed on both sides of the frontier's unknown neighbour, along each axis across
  // its direction: an opening is a face of unknown space, the gap between two beams' fans a slab
  // about 2 deg x range thick (0.7 m at 20 m). 0 .. 8.
  int opening_half_width_voxels = 2;
  // Whether unknown space straight above or below a free voxel can be an opening (a shaft, a
  // raise). Off by default: with a 16-beam LiDAR it is nearly always unobserved floor or ceiling.
  bool vertical_openings = false;
  // Clusters with fewer voxels are dropped by clusters(). >= 1.
  int min_cluster_voxels = 20;
  // Viewpoint candidates: 16 azimuths around the cluster centroid at this horizontal distance, at
  // the centroid's height and +-0.5 m; when none is free, rings farther out in steps of half the
  // standoff, up to viewpoint_max_distance_m. A 16-beam scan leaves unknown gaps between its
  // beams wider than a vehicle beyond ~6 m, so a fully known ball is often far from the frontier.
  // > 0, and max >= standoff.
  double viewpoint_standoff_m = 2.0;
  double viewpoint_max_distance_m = 30.0;  // the map's default max range
  // A viewpoint needs every voxel within this radius known free. >= 0.
  double vehicle_radius_m = 0.5;
  // Information gain rays reach this far (a LiDAR's useful mapping range). > 0.
  double gain_range_m = 15.0;
  // Best viewpoints kept per cluster (0 = no viewpoints computed). 0 .. 48.
  int max_viewpoints_per_cluster = 3;
};

// Throws std::invalid_argument naming the field and its expected range.
void validate(const FrontierParams& params);

// A place to look at a frontier from.
struct FrontierViewpoint {
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;  // heading from p_world towards the cluster centroid (world z axis)
  // Distinct unknown voxels a sensor at p_world would see (see docs/maps.md, "Information gain"):
  // rays on a grid of 24 azimuths x 5 elevations (-30 .. 30 deg) to gain_range_m, passing free
  // and unknown voxels, stopped by the first occupied one.
  std::size_t gain_unknown_voxels = 0;
};

struct FrontierCluster {
  int id = 0;  // index in the clusters() result (clusters are ordered by their lowest voxel key)
  std::size_t voxel_count = 0;
  Eigen::Vector3d centroid_world = Eigen::Vector3d::Zero();  // mean of the voxel centres
  Eigen::AlignedBox3d box_world;                             // covers the voxels' cubes
  // Free, clear of obstacles and unknown for vehicle_radius_m, on the nearest ring of candidates
  // with any such (see FrontierParams), best gain first; empty when none within
  // viewpoint_max_distance_m.
  std::vector<FrontierViewpoint> viewpoints;
};

class FrontierTracker {
 public:
  // Throws std::invalid_argument on bad params (see validate).
  explicit FrontierTracker(const FrontierParams& params = {});

  // After a scan: re-examines updated_box_world (ScanInsertStats::updated_box_world) grown by
  // reachVoxels() and keeps the frontier set elsewhere. An empty box changes nothing. The map must
  // be the one the tracker has followed so far (same resolution), else call recompute().
  void update(const OccupancyMap& map, const Eigen::AlignedBox3d& updated_box_world);
  // The frontier set of the whole map, from scratch.
  void recompute(const OccupancyMap& map);

  // Connected components (26-neighbourhood) of the frontier voxels with at least
  // min_cluster_voxels voxels, with viewpoints ranked by information gain.
  std::vector<FrontierCluster> clusters(const OccupancyMap& map) const;

  // The frontier voxels as OctoMap keys (voxel_key_set.hpp), sorted ascending.
  const std::vector<PackedKey>& keys() const { return frontier_; }
  std::size_t size() const { return frontier_.size(); }
  // Centres of the frontier voxels (world frame), in keys() order.
  std::vector<Eigen::Vector3d> voxelCentres() const;
  // How far (voxels) a voxel's frontier status depends on its surroundings: update() grows the
  // updated box by this.
  int reachVoxels() const;
  const FrontierParams& params() const { return params_; }

 private:
  void examine(const OccupancyMap& map, const std::uint32_t lo[3], const std::uint32_t hi[3]);

  FrontierParams params_;
  double resolution_m_ = 0.0;  // of the map last examined
  std::vector<PackedKey> frontier_;
  std::vector<PackedKey> found_;          // scratch: the frontier voxels of one examination
  std::vector<std::uint8_t> tile_state_;  // scratch: one block's voxel states (VoxelState)
};

}  // namespace hero::maps
