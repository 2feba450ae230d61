#pragma once
// The collision world's acceleration (internal to maps/collision): per map voxel, whether the
// vehicle is free for ANY centre inside that voxel, blocked for any, or neither (the exact test
// must decide). Built once per snapshot; a query is one bit lookup.
//
// Storage: bricks of 8 x 8 x 8 voxels, allocated only where the snapshot knows something (a brick
// that is not allocated is all unknown), indexed by a dense table over the planning bounds (plus
// the shape's reach). A brick holds four 512-bit masks (free, occupied, sure-free, sure-blocked),
// bit x + 8 y in word z.
//
// How sure-free / sure-blocked are found: a voxel is "blocked" when it is occupied, or unknown and
// unknown counts as occupied (outside the bubble). The stamp is the set of voxel offsets at which
// a blocked voxel can touch the grown shape from some point of a cell; its blocked part, those at
// which it touches it from every point of the cell. A cell is sure-free when no blocked voxel lies
// at a stamp offset, sure-blocked when one lies at a blocked-part offset (or it is blocked itself).
// The stamp is stored as x-runs per (dy, dz) row, so a brick's masks come from its neighbourhood's
// blocked rows dilated along x. Offsets are conservative (touching counts as overlap), so a sure
// answer always equals the exact one; resolve() gives the exact one for the rest.
//
// Thread-safety: immutable after construction, const lookups.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "maps/collision/collision_world.hpp"

namespace octomap {
class OcTree;
}

namespace hero::maps {

class ClearanceGrid {
 public:
  enum class Answer : std::uint8_t { Free, Blocked, Unsure };

  // reach_m: half extent of the grown shape per axis. Throws std::invalid_argument when the bounds
  // would need more than kMaxBricks bricks, or the shape reaches more than kMaxReachVoxels voxels.
  ClearanceGrid(const octomap::OcTree& tree, const CollisionWorldParams& params,
                const AlignedBox& bounds, const Eigen::Vector3d& reach_m);

  // For a point inside the bounds.
  Answer classify(const Eigen::Vector3d& p) const;
  // The exact answer from the grid's voxel masks for a point classify() left Unsure: the grown
  // shape tested against every blocked voxel it can reach (the same voxels FCL and the unknown
  // scan see). Unsure only when that reach leaves the grid's region.
  Answer resolve(const Eigen::Vector3d& p) const;

  std::size_t bricks() const { return bricks_.size(); }
  std::size_t bytes() const {
    return bricks_.size() * sizeof(Brick) + index_.size() * sizeof(std::int32_t);
  }
  std::size_t mixedBricks() const { return mixed_bricks_; }

  static constexpr std::size_t kMaxBricks = std::size_t{1} << 26;  // 256 MiB of index
  static constexpr int kMaxReachVoxels = 28;  // a stamp row of a brick fits 64 bits

 private:
  using Mask = std::array<std::uint64_t, 8>;
  struct Brick {
    Mask free{}, occupied{}, sure_free{}, sure_blocked{};
  };
  // One x-run of the stamp at row offset (dy, dz): sure-free cleared for |dx| <= free_half,
  // sure-blocked set for |dx| <= blocked_half (none when blocked_half < 0).
  struct StampRow {
    int dy, dz, free_half, blocked_half;
  };

  std::int32_t brickIndex(int bx, int by, int bz) const;
  Brick* brickAt(const Eigen::Vector3i& v);  // allocates
  Mask nonBlocked(const Brick& b) const;
  void fillBox(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, bool occupied);
  void buildStamp(const CollisionWorldParams& params, const Eigen::Vector3d& reach_m);
  void computeSure();
  // Blocked bits of row (y, z) for the n <= 64 voxels from x0, bit i for x0 + i; voxels outside
  // the region count as blocked.
  std::uint64_t blockedBits(int x0, int n, int y, int z) const;

  // blockedBits for x in [x0, x1]; false when the run leaves the region or exceeds 64 voxels.
  bool blockedRun(int x0, int x1, int y, int z, std::uint64_t& bits) const;

  double resolution_m_ = 0.0;
  double inv_resolution_ = 0.0;
  bool unknown_blocked_ = true;
  bool sphere_ = true;
  Eigen::Vector3d reach_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i origin_ = Eigen::Vector3i::Zero();  // voxel index of the region's first voxel
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();    // region size in bricks
  std::vector<std::int32_t> index_;                   // brick number or -1, x fastest
  std::vector<Brick> bricks_;
  std::vector<StampRow> stamp_;
  std::size_t mixed_bricks_ = 0;
};

}  // namespace hero::maps
