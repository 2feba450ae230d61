#include "maps/collision/clearance_grid.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "maps/collision/voxel_overlap.hpp"

namespace hero::maps {
namespace {

constexpr int kBrickShift = 3;  // 8 voxels per brick edge
constexpr int kBrickEdge = 1 << kBrickShift;
constexpr int kKeyOffset = 32768;  // octomap key of voxel index 0 (tree_max_val)
// Conservative slack for the stamp's comparisons, in voxel units.
constexpr double kSlack = 1e-9;

Eigen::Vector3i voxelOf(const Eigen::Vector3d& p, double inv_resolution) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() * inv_resolution)),
                         static_cast<int>(std::floor(p.y() * inv_resolution)),
                         static_cast<int>(std::floor(p.z() * inv_resolution)));
}

octomap::key_type clampKey(int voxel) {
  return static_cast<octomap::key_type>(std::clamp(voxel + kKeyOffset, 0, 65535));
}

}  // namespace

ClearanceGrid::ClearanceGrid(const octomap::OcTree& tree, const CollisionWorldParams& params,
                             const AlignedBox& bounds, const Eigen::Vector3d& reach_m)
    : resolution_m_(tree.getResolution()),
      inv_resolution_(1.0 / tree.getResolution()),
      unknown_blocked_(params.unknown_is_occupied),
      sphere_(params.vehicle.kind == VehicleShape::Kind::Sphere),
      reach_m_(reach_m) {
  buildStamp(params, reach_m);
  for (const StampRow& r : stamp_) {
    if (std::max({r.free_half, std::abs(r.dy), std::abs(r.dz)}) > kMaxReachVoxels) {
      throw std::invalid_argument(
          "CollisionWorldParams.vehicle: the grown shape reaches more than " +
          std::to_string(kMaxReachVoxels) +
          " map voxels; use a coarser map or set use_clearance_grid = false");
    }
  }
  // The region covers the bounds plus the stamp's reach and one voxel, so every voxel that can
  // touch the vehicle at an in-bounds point lies inside it.
  Eigen::Vector3i pad;
  for (int a = 0; a < 3; ++a)
    pad[a] = static_cast<int>(std::floor(reach_m[a] * inv_resolution_)) + 2;
  const Eigen::Vector3i lo = voxelOf(bounds.min_m, inv_resolution_) - pad;
  const Eigen::Vector3i hi = voxelOf(bounds.max_m, inv_resolution_) + pad;
  origin_ = lo;
  std::size_t total = 1;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = (hi[a] - lo[a] + kBrickEdge) / kBrickEdge;
    total *= static_cast<std::size_t>(dims_[a]);
  }
  if (total > kMaxBricks) {
    throw std::invalid_argument("CollisionWorldParams.bounds_m: the planning bounds need " +
                                std::to_string(total) + " clearance-grid bricks (at most " +
                                std::to_string(kMaxBricks) +
                                "); give smaller bounds or set use_clearance_grid = false");
  }
  index_.assign(total, -1);

  // Known voxels, leaf by leaf (a pruned leaf covers a cube of voxels).
  const Eigen::Vector3i region_hi = origin_ + dims_ * kBrickEdge - Eigen::Vector3i::Ones();
  const octomap::OcTreeKey key_lo(clampKey(origin_.x()), clampKey(origin_.y()),
                                  clampKey(origin_.z()));
  const octomap::OcTreeKey key_hi(clampKey(region_hi.x()), clampKey(region_hi.y()),
                                  clampKey(region_hi.z()));
  const unsigned max_depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(key_lo, key_hi), end = tree.end_leafs_bbx(); it != end;
       ++it) {
    const int size = 1 << (max_depth - it.getDepth());
    const int half = size / 2;  // a node's key is its centre key; a voxel's is its own
    const octomap::OcTreeKey key = it.getKey();
    Eigen::Vector3i first, last;
    for (int a = 0; a < 3; ++a) {
      first[a] = static_cast<int>(key[a]) - kKeyOffset - half;
      last[a] = first[a] + size - 1;
    }
    fillBox(first, last, tree.isNodeOccupied(*it));
  }

  // The free bubble: unknown voxels whose centre is inside it count as free.
  if (unknown_blocked_ && params.free_bubble_center_m) {
    const Eigen::Vector3d c = *params.free_bubble_center_m;
    const double r = params.free_bubble_radius_m;
    const Eigen::Vector3i b0 = voxelOf(c - Eigen::Vector3d::Constant(r), inv_resolution_);
    const Eigen::Vector3i b1 = voxelOf(c + Eigen::Vector3d::Constant(r), inv_resolution_);
    for (int z = std::max(b0.z(), origin_.z()); z <= std::min(b1.z(), region_hi.z()); ++z) {
      for (int y = std::max(b0.y(), origin_.y()); y <= std::min(b1.y(), region_hi.y()); ++y) {
        for (int x = std::max(b0.x(), origin_.x()); x <= std::min(b1.x(), region_hi.x()); ++x) {
          const Eigen::Vector3d centre = (Eigen::Vector3d(x, y, z).array() + 0.5) * resolution_m_;
          if ((centre - c).squaredNorm() > r * r) continue;
          const Eigen::Vector3i v(x, y, z);
          Brick* b = brickAt(v);
          const Eigen::Vector3i l = v - origin_;
          const int word = l.z() & (kBrickEdge - 1);
          const std::uint64_t bit =
              std::uint64_t{1} << ((l.x() & (kBrickEdge - 1)) + 8 * (l.y() & (kBrickEdge - 1)));
          if (((b->free[word] | b->occupied[word]) & bit) == 0) b->free[word] |= bit;
        }
      }
    }
  }

  computeSure();
}

void ClearanceGrid::buildStamp(const CollisionWorldParams& params, const Eigen::Vector3d& reach_m) {
  if (params.vehicle.kind == VehicleShape::Kind::Sphere) {
    // Voxel boxes at offset d (in voxels): the closest points of the cell and the voxel are
    // res * |max(|d| - 1, 0)| apart, the farthest point of the cell from the voxel res * |d|.
    const double r = reach_m.x() * inv_resolution_;
    const int k = static_cast<int>(std::floor(r)) + 1;
    for (int dz = -k; dz <= k; ++dz) {
      for (int dy = -k; dy <= k; ++dy) {
        const double my = std::max(std::abs(dy) - 1, 0), mz = std::max(std::abs(dz) - 1, 0);
        int free_half = -1, blocked_half = -1;
        for (int dx = 0; dx <= k; ++dx) {
          const double mx = std::max(dx - 1, 0);
          if (mx * mx + my * my + mz * mz <= r * r + kSlack) free_half = dx;
          if (double(dx * dx + dy * dy + dz * dz) < r * r - kSlack) blocked_half = dx;
        }
        if (free_half >= 0) stamp_.push_back({dy, dz, free_half, blocked_half});
      }
    }
  } else {
    // Boxes overlap on an axis when the centres are closer than the summed half extents.
    Eigen::Vector3i k, kb;
    for (int a = 0; a < 3; ++a) {
      const double h = reach_m[a] * inv_resolution_;
      k[a] = static_cast<int>(std::floor(h + kSlack)) + 1;
      kb[a] = static_cast<int>(std::ceil(h - kSlack)) - 1;  // largest |d| with |d| < h
    }
    for (int dz = -k.z(); dz <= k.z(); ++dz) {
      for (int dy = -k.y(); dy <= k.y(); ++dy) {
        const bool blocked_row = std::abs(dy) <= kb.y() && std::abs(dz) <= kb.z();
        stamp_.push_back({dy, dz, k.x(), blocked_row ? kb.x() : -1});
      }
    }
  }
}

std::int32_t ClearanceGrid::brickIndex(int bx, int by, int bz) const {
  return index_[(static_cast<std::size_t>(bz) * static_cast<std::size_t>(dims_.y()) +
                 static_cast<std::size_t>(by)) *
                    static_cast<std::size_t>(dims_.x()) +
                static_cast<std::size_t>(bx)];
}

ClearanceGrid::Brick* ClearanceGrid::brickAt(const Eigen::Vector3i& v) {
  const Eigen::Vector3i l = v - origin_;
  const std::size_t slot =
      (static_cast<std::size_t>(l.z() >> kBrickShift) * static_cast<std::size_t>(dims_.y()) +
       static_cast<std::size_t>(l.y() >> kBrickShift)) *
          static_cast<std::size_t>(dims_.x()) +
      static_cast<std::size_t>(l.x() >> kBrickShift);
  if (index_[slot] < 0) {
    index_[slot] = static_cast<std::int32_t>(bricks_.size());
    bricks_.emplace_back();
  }
  return &bricks_[static_cast<std::size_t>(index_[slot])];
}

ClearanceGrid::Mask ClearanceGrid::nonBlocked(const Brick& b) const {
  Mask m;
  for (int z = 0; z < kBrickEdge; ++z) m[z] = unknown_blocked_ ? b.free[z] : ~b.occupied[z];
  return m;
}

void ClearanceGrid::fillBox(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, bool occupied) {
  const Eigen::Vector3i region_hi = origin_ + dims_ * kBrickEdge - Eigen::Vector3i::Ones();
  const Eigen::Vector3i a = lo.cwiseMax(origin_) - origin_;
  const Eigen::Vector3i b = hi.cwiseMin(region_hi) - origin_;
  if ((a.array() > b.array()).any()) return;
  for (int z = a.z(); z <= b.z(); ++z) {
    for (int y = a.y(); y <= b.y(); ++y) {
      for (int x = a.x(); x <= b.x();) {
        const int brick_end = (x | (kBrickEdge - 1));
        const int x1 = std::min(b.x(), brick_end);
        Brick* brick = brickAt(origin_ + Eigen::Vector3i(x, y, z));
        const int lx0 = x & (kBrickEdge - 1), lx1 = x1 & (kBrickEdge - 1);
        const std::uint64_t row = ((std::uint64_t{1} << (lx1 - lx0 + 1)) - 1) << lx0;
        const std::uint64_t bits = row << (8 * (y & (kBrickEdge - 1)));
        Mask& m = occupied ? brick->occupied : brick->free;
        m[static_cast<std::size_t>(z & (kBrickEdge - 1))] |= bits;
        x = x1 + 1;
      }
    }
  }
}

ClearanceGrid::Answer ClearanceGrid::classify(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i l = voxelOf(p, inv_resolution_) - origin_;
  if ((l.array() < 0).any() || (l.array() >= dims_.array() * kBrickEdge).any()) {
    return Answer::Unsure;
  }
  const std::int32_t i =
      brickIndex(l.x() >> kBrickShift, l.y() >> kBrickShift, l.z() >> kBrickShift);
  if (i < 0) return unknown_blocked_ ? Answer::Blocked : Answer::Unsure;
  const Brick& b = bricks_[static_cast<std::size_t>(i)];
  const std::size_t word = static_cast<std::size_t>(l.z() & (kBrickEdge - 1));
  const std::uint64_t bit = std::uint64_t{1}
                            << ((l.x() & (kBrickEdge - 1)) + 8 * (l.y() & (kBrickEdge - 1)));
  const bool own_blocked =
      unknown_blocked_ ? (b.free[word] & bit) == 0 : (b.occupied[word] & bit) != 0;
  if (own_blocked || (b.sure_blocked[word] & bit) != 0) return Answer::Blocked;
  if ((b.sure_free[word] & bit) != 0) return Answer::Free;
  return Answer::Unsure;
}

std::uint64_t ClearanceGrid::blockedBits(int x0, int n, int y, int z) const {
  const int ly = y - origin_.y(), lz = z - origin_.z();
  const std::uint64_t all = (n >= 64) ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
  if (ly < 0 || lz < 0 || ly >= dims_.y() * kBrickEdge || lz >= dims_.z() * kBrickEdge) return all;
  const int by = ly >> kBrickShift, bz = lz >> kBrickShift;
  const int shift = 8 * (ly & (kBrickEdge - 1));
  const std::size_t word = static_cast<std::size_t>(lz & (kBrickEdge - 1));
  const int x_limit = dims_.x() * kBrickEdge;
  std::uint64_t bits = 0;
  int lx = x0 - origin_.x();
  const int lx_end = lx + n - 1;
  int out = 0;
  while (lx <= lx_end) {
    if (lx < 0 || lx >= x_limit) {  // outside the region: blocked
      const int run_end = (lx < 0) ? std::min(lx_end, -1) : lx_end;
      const int m = run_end - lx + 1;
      bits |= ((m >= 64) ? ~std::uint64_t{0} : ((std::uint64_t{1} << m) - 1)) << out;
      out += m;
      lx = run_end + 1;
      continue;
    }
    const int run_end = std::min(lx_end, lx | (kBrickEdge - 1));
    const int a = lx & (kBrickEdge - 1), m = run_end - lx + 1;
    const std::int32_t i = brickIndex(lx >> kBrickShift, by, bz);
    std::uint64_t row;
    if (i < 0) {
      row = unknown_blocked_ ? 0xFF : 0;
    } else {
      const Brick& b = bricks_[static_cast<std::size_t>(i)];
      row = ((unknown_blocked_ ? ~b.free[word] : b.occupied[word]) >> shift) & 0xFF;
    }
    bits |= ((row >> a) & ((std::uint64_t{1} << m) - 1)) << out;
    out += m;
    lx = run_end + 1;
  }
  return bits;
}

bool ClearanceGrid::blockedRun(int x0, int x1, int y, int z, std::uint64_t& bits) const {
  if (x1 - x0 >= 64) return false;
  const int ly = y - origin_.y(), lz = z - origin_.z();
  if (ly < 0 || lz < 0 || x0 < origin_.x() || ly >= dims_.y() * kBrickEdge ||
      lz >= dims_.z() * kBrickEdge || x1 - origin_.x() >= dims_.x() * kBrickEdge) {
    return false;
  }
  bits = blockedBits(x0, x1 - x0 + 1, y, z);
  return true;
}

void ClearanceGrid::computeSure() {
  // Per brick, the blocked voxels around it (the brick grown by the stamp's reach) as x-rows of a
  // local block, dilated along x once per run half-width; a cell is not sure-free when a blocked
  // voxel lies in one of the stamp's rows around it, and sure-blocked when one lies in a row's
  // blocked run (the stamp is symmetric).
  int kx = 0, ky = 0, kz = 0, max_half = 0;
  for (const StampRow& r : stamp_) {
    kx = std::max(kx, r.free_half);
    ky = std::max(ky, std::abs(r.dy));
    kz = std::max(kz, std::abs(r.dz));
    max_half = std::max(max_half, r.free_half);
  }
  const int width = kBrickEdge + 2 * kx, rows_y = kBrickEdge + 2 * ky, rows_z = kBrickEdge + 2 * kz;
  const std::size_t plane = static_cast<std::size_t>(rows_y) * static_cast<std::size_t>(rows_z);
  std::vector<std::uint64_t> dilated(plane * static_cast<std::size_t>(max_half + 1));
  const auto at = [&](int half, int lz, int ly) -> std::uint64_t& {
    return dilated[static_cast<std::size_t>(half) * plane +
                   static_cast<std::size_t>(lz) * static_cast<std::size_t>(rows_y) +
                   static_cast<std::size_t>(ly)];
  };
  for (int bz = 0; bz < dims_.z(); ++bz) {
    for (int by = 0; by < dims_.y(); ++by) {
      for (int bx = 0; bx < dims_.x(); ++bx) {
        const std::int32_t i = brickIndex(bx, by, bz);
        if (i < 0) continue;
        Brick& brick = bricks_[static_cast<std::size_t>(i)];
        const Mask open = nonBlocked(brick);
        if (std::all_of(open.begin(), open.end(), [](std::uint64_t w) { return w == 0; })) continue;
        const Eigen::Vector3i first = origin_ + Eigen::Vector3i(bx, by, bz) * kBrickEdge;
        bool any_blocked = false;
        for (int lz = 0; lz < rows_z; ++lz) {
          for (int ly = 0; ly < rows_y; ++ly) {
            const std::uint64_t b =
                blockedBits(first.x() - kx, width, first.y() - ky + ly, first.z() - kz + lz);
            at(0, lz, ly) = b;
            any_blocked |= b != 0;
          }
        }
        if (!any_blocked) {
          brick.sure_free = open;
          continue;
        }
        ++mixed_bricks_;
        for (int h = 1; h <= max_half; ++h) {
          for (int lz = 0; lz < rows_z; ++lz) {
            for (int ly = 0; ly < rows_y; ++ly) {
              const std::uint64_t b = at(0, lz, ly);
              at(h, lz, ly) = at(h - 1, lz, ly) | (b << h) | (b >> h);
            }
          }
        }
        for (int z = 0; z < kBrickEdge; ++z) {
          std::uint64_t sure_free = 0, sure_blocked = 0;
          for (int y = 0; y < kBrickEdge; ++y) {
            std::uint64_t near = 0, touching = 0;
            for (const StampRow& r : stamp_) {
              const int lz = z + kz + r.dz, ly = y + ky + r.dy;
              near |= at(r.free_half, lz, ly);
              if (r.blocked_half >= 0) touching |= at(r.blocked_half, lz, ly);
            }
            sure_free |= ((~near >> kx) & 0xFF) << (8 * y);
            sure_blocked |= ((touching >> kx) & 0xFF) << (8 * y);
          }
          brick.sure_free[static_cast<std::size_t>(z)] =
              sure_free & open[static_cast<std::size_t>(z)];
          brick.sure_blocked[static_cast<std::size_t>(z)] = sure_blocked;
        }
      }
    }
  }
}

ClearanceGrid::Answer ClearanceGrid::resolve(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i v = voxelOf(p, inv_resolution_);
  const double half = 0.5 * resolution_m_;
  for (const StampRow& r : stamp_) {
    const int y = v.y() + r.dy, z = v.z() + r.dz;
    const int x0 = v.x() - r.free_half;
    std::uint64_t bits = 0;
    if (!blockedRun(x0, v.x() + r.free_half, y, z, bits)) return Answer::Unsure;
    while (bits != 0) {
      const int x = x0 + std::countr_zero(bits);
      bits &= bits - 1;
      const Eigen::Vector3d c = (Eigen::Vector3d(x, y, z).array() + 0.5) * resolution_m_;
      if (shapeOverlapsVoxel(p, c, half, reach_m_, sphere_)) return Answer::Blocked;
    }
  }
  return Answer::Free;
}

}  // namespace hero::maps
