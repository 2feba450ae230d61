#pragma once
// The collision world the planners check against: one immutable snapshot of the occupancy map with
// the vehicle's shape, answering "is the vehicle free at p" and "along a to b" (docs/
// collision_world.md).
//
// Semantics (exact, what every query answers): the vehicle at p is the shape (sphere or box, grown
// by margin_m) centred on p. It is in collision when it overlaps an occupied voxel of the snapshot
// (FCL's shape-vs-octree test, an FCL OcTree over the snapshot), or, when unknown_is_occupied, a
// voxel the snapshot does not know, unless that voxel's centre lies in the free bubble. A point
// outside the planning bounds is never free. Occupied bubble voxels stay occupied.
//
// Speed: by default a clearance grid is built once per snapshot (a sparse bit grid at the map
// resolution that says, per voxel, "free for any centre in it" or "blocked for any centre in it");
// it answers most queries with one lookup and hands the rest (a thin band near obstacles) to the
// exact test, so answers are the same with or without it.
//
// Frames and units: the map's frame (world), metres. Thread-safety: immutable after construction;
// all queries are const and safe to call from several threads.
//
// FCL and OctoMap stay out of this header; callers that build a snapshot include
// <octomap/OcTree.h> themselves.
#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

namespace octomap {
class OcTree;
}

namespace hero::maps {

// The vehicle's collision shape. A box is axis-aligned in the map frame (planning states carry no
// attitude): give half extents that cover the airframe at any yaw if the yaw is not held.
struct VehicleShape {
  enum class Kind { Sphere, Box };
  Kind kind = Kind::Sphere;
  double radius_m = 0.4;                                            // Sphere: > 0
  Eigen::Vector3d half_extents_m = Eigen::Vector3d(0.4, 0.4, 0.2);  // Box: each > 0
};

// An axis-aligned box in the map frame, min < max on every axis.
struct AlignedBox {
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
};

struct CollisionWorldParams {
  VehicleShape vehicle;
  double margin_m = 0.2;  // added to the radius / every half extent, >= 0
  // Unknown voxels count as occupied (a vehicle never flies where the map has not looked).
  bool unknown_is_occupied = true;
  // Unknown voxels whose centre is within free_bubble_radius_m of this point count as free (the
  // vehicle's own position: the cells under and around it are often unseen). No bubble if unset.
  std::optional<Eigen::Vector3d> free_bubble_center_m;
  double free_bubble_radius_m = 1.0;  // >= 0
  // Planning bounds; unset: the bounding box of the snapshot's known voxels.
  std::optional<AlignedBox> bounds_m;
  // Build the clearance grid (same answers, much faster queries; costs a build per snapshot).
  bool use_clearance_grid = true;
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const CollisionWorldParams& params);

// What the snapshot build made (for logs and benchmarks).
struct CollisionWorldStats {
  std::size_t grid_bricks = 0;   // allocated 8x8x8-voxel bricks of the clearance grid
  std::size_t grid_bytes = 0;    // memory of the clearance grid
  std::size_t mixed_bricks = 0;  // bricks with both open cells and blocked voxels within reach
};

class ClearanceGrid;
struct FclModel;

class CollisionWorld {
 public:
  // Takes shared ownership of an immutable snapshot (never the live map: the map keeps changing).
  // Its inner nodes must be up to date (as after OcTree::updateInnerOccupancy or a non-lazy
  // update): FCL skips subtrees by their inner values. Throws std::invalid_argument for a null
  // snapshot, invalid params, or an empty map without explicit bounds.
  CollisionWorld(std::shared_ptr<const octomap::OcTree> snapshot,
                 const CollisionWorldParams& params);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const CollisionWorldParams& params() const { return params_; }
  // Planning bounds (the given box, or the known box of the snapshot).
  const AlignedBox& bounds() const { return bounds_; }
  double resolution_m() const { return resolution_m_; }
  const octomap::OcTree& snapshot() const { return *tree_; }
  const CollisionWorldStats& stats() const { return stats_; }

  bool inBounds(const Eigen::Vector3d& p) const;

  // Whether the vehicle centred at p is collision-free (see the semantics above). Non-finite p is
  // not free. Allocation-free when the clearance grid decides; the exact fallback may allocate.
  bool stateFree(const Eigen::Vector3d& p) const;
  // The same, always by the exact test (FCL against the occupied voxels plus the unknown-voxel
  // scan), ignoring the clearance grid: the reference the grid is tested against.
  bool stateFreeExact(const Eigen::Vector3d& p) const;

  // Whether every state on the segment a -> b is free, checked at ceil(|b - a| / resolution_m) + 1
  // evenly spaced states including both ends (so no step is longer than resolution_m). Throws
  // std::invalid_argument unless resolution_m is finite and > 0.
  bool motionFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double resolution_m) const;

  // The index i >= from_index of the first segment path[i] -> path[i + 1] that is not free by
  // motionFree(., ., resolution_m), or nullopt when all are (also when fewer than two waypoints
  // remain). For a navigator re-checking its path against a new snapshot: from_index is the
  // segment being flown. Throws std::invalid_argument for a bad resolution.
  std::optional<std::size_t> firstInvalidSegment(std::span<const Eigen::Vector3d> path,
                                                 std::size_t from_index, double resolution_m) const;

 private:
  bool unknownOverlap(const Eigen::Vector3d& p) const;

  CollisionWorldParams params_;
  std::shared_ptr<const octomap::OcTree> tree_;
  AlignedBox bounds_;
  double resolution_m_ = 0.0;
  Eigen::Vector3d reach_m_ = Eigen::Vector3d::Zero();  // half extent of the grown shape per axis
  std::unique_ptr<FclModel> fcl_;
  std::unique_ptr<ClearanceGrid> grid_;
  CollisionWorldStats stats_;
};

}  // namespace hero::maps
