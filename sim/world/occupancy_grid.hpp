// A sparse 3-D occupancy grid of the mine and ray casting through it, built once at load.
#pragma once

#include "sim/world/mine_shapes.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace hero::sim {

// Cells of `resolution_m` classified free when their centre lies inside a free shape. Storage is
// two-level: bricks of 16^3 cells are either uniform (all rock / all free, no storage) or hold 64
// words, one 64-bit occupancy mask per 4^3 block, plus each cell's chessboard distance to rock and
// how far the free cube that distance gives can be stretched along one axis. Ray casting jumps,
// from the current cell, out of the free box those (or a free brick's reach) guarantee, and stops
// in the first rock cell. Everything outside the grid counts as
// open (no return); the builder surrounds the mine with rock so only the portal side leads out.
// Immutable after construction; all queries are const and safe to call from several threads.
class OccupancyGrid {
 public:
  static constexpr int kBrickCells = 16;
  static constexpr int kBlockCells = 4;
  // Cap of the per-cell chessboard distances (cells); within a mixed brick they are at most 15.
  static constexpr int kMaxCellDistance = 16;
  // The stretches a cell's free cube can have along its axis (cells on each side), 2 bits per cell.
  static constexpr int kStretchCells[4] = {0, 1, 4, 15};
  static constexpr int kMaxStretch = kStretchCells[3];

  // Builds the grid over [min_m, max_m] (min is snapped down to whole bricks, max up).
  OccupancyGrid(const std::vector<MineShape>& shapes, const Eigen::Vector3d& min_m,
                const Eigen::Vector3d& max_m, double resolution_m);

  double resolution() const { return resolution_m_; }
  const Eigen::Vector3d& minCorner() const { return min_m_; }
  Eigen::Vector3d maxCorner() const;
  // Grid bounds a builder will use for [min_m, max_m] (same snapping as the constructor).
  static void snapBounds(Eigen::Vector3d& min_m, Eigen::Vector3d& max_m, double resolution_m);

  // False outside the grid.
  bool isFree(const Eigen::Vector3d& p) const;

  // Distance along the unit `direction` to the first rock cell, if one lies within max_range_m;
  // 0 when the origin is in rock; nullopt when the ray leaves the grid or the range first, and for
  // non-finite input or a direction that is not of unit length (to 1e-6).
  std::optional<double> castRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                double max_range_m) const;
  // Where every ray of a scan from one origin starts: the origin's cell and a free box around it,
  // grown face by face as far as the cells allow (up to kScanBoxReach cells beyond the cell), so
  // each ray's first step leaves that box at once. Found once per scan, shared by castRays calls
  // over parts of the scan (and by threads).
  static constexpr int kScanBoxReach = 64;
  struct ScanStart {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    bool in_grid = false;  // the origin lies in the grid (else rays start at their entry cell)
    bool free = false;     // ... in a free cell
    int cell[3] = {0, 0, 0};
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the free box, cells, hi exclusive
  };
  ScanStart scanStart(const Eigen::Vector3d& origin) const;
  // castRay for many rays from one origin (a scan): ranges_m[i] is castRay(origin, directions[i],
  // max_range_m), or NaN for nullopt, for i below the smaller size. The same walk, interleaved
  // over several rays so the processor overlaps their steps, and starting from the scan's box.
  void castRays(const ScanStart& start, std::span<const Eigen::Vector3d> directions,
                double max_range_m, std::span<float> ranges_m) const;
  void castRays(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> directions,
                double max_range_m, std::span<float> ranges_m) const {
    castRays(scanStart(origin), directions, max_range_m, ranges_m);
  }

  // Height (world z, m) of the bottom of the lowest free cell in the grid column holding (x, y);
  // -infinity outside the grid and over columns without a free cell (solid rock: no floor).
  double floorHeight(double x_m, double y_m) const;

  std::size_t mixedBrickCount() const { return masks_.size() / 64; }
  std::size_t memoryBytes() const;

 private:
  static constexpr std::int32_t kRock = -1;
  static constexpr std::int32_t kFree = -2;

  struct RayWalk;
  static constexpr int kWalking = 0, kHit = 1, kNoReturn = 2;
  int beginRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m,
               RayWalk& ray) const;
  int beginScanRay(const ScanStart& start, const double origin_cells[3],
                   const Eigen::Vector3d& direction, double t_max, RayWalk& ray) const;
  int stepRay(RayWalk& ray) const;
  bool freeCube(const int c[3], int lo[3], int hi[3]) const;
  int leaveCube(RayWalk& ray, const int lo[3], const int hi[3]) const;
  bool boxFree(const int lo[3], const int hi[3]) const;

  // 0 rock, 1 free; for cells with in-range indices.
  bool cellFree(int x, int y, int z) const;
  void buildFreeDistances();
  void buildStretches();
  void buildFloorMap();

  Eigen::Vector3d min_m_;
  double resolution_m_;
  int bricks_[3];
  // kRock; a uniform free brick as kFree - r, with r >= 0 the cells by which the free box around
  // it reaches beyond it on every side (kFree while building); or, for a mixed brick, the index of
  // its first mask word.
  std::vector<std::int32_t> brick_;
  std::vector<std::uint64_t> masks_;  // 64 words per mixed brick; bit set = free cell
  // 4096 bytes per mixed brick (at 64 x its mask index), ordered like the mask bits (block by
  // block, so one 4^3 block fills one cache line), one per cell: bits 0-3 its chessboard distance k
  // to the nearest rock cell (0 for rock, at most 15 in a brick that holds rock); bits 4-5 an axis
  // and bits 6-7 a stretch level, kStretchCells[level] = e, such that the e cells on either side of
  // it along that axis all have distances of at least k, so the box spanned by the cubes of 2k - 1
  // cells around all of them is free (the axis with the longest stretch; level 0 when none).
  std::vector<std::uint8_t> distance_;
  // Floor map: per column of bricks, kRock when it holds no free cell, else the index of its 16 x
  // 16 entries in floor_cell_ (x fastest): the z index of the column's lowest free cell, or -1.
  std::vector<std::int32_t> floor_column_;
  std::vector<std::int32_t> floor_cell_;
};

}  // namespace hero::sim
