#include "sim/world/occupancy_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hero::sim {
namespace {

constexpr int kBlocksPerSide = OccupancyGrid::kBrickCells / OccupancyGrid::kBlockCells;
constexpr int kDistanceBits = 15;  // of a distance_ byte: the cell's chessboard distance

int blockIndex(int lx, int ly, int lz) {
  return (lx >> 2) + kBlocksPerSide * ((ly >> 2) + kBlocksPerSide * (lz >> 2));
}
int bitIndex(int lx, int ly, int lz) {
  return (lx & 3) + 4 * ((ly & 3) + 4 * (lz & 3));
}
// Index of a cell's distance byte in its brick: block-major, so a 4^3 block is one cache line.
int cellIndex(int lx, int ly, int lz) {
  return 64 * blockIndex(lx, ly, lz) + bitIndex(lx, ly, lz);
}

// Cell coordinate of a position in cell units. Truncation equals floor for the non-negative
// values that matter and is much cheaper; callers clamp the result into the range they walk.
int truncate(double v) {
  return static_cast<int>(v);
}

// Half the diagonal spanned by the centres of an n^3 cube of cells.
double centreSpread(int n, double resolution_m) {
  return std::sqrt(3.0) * 0.5 * (n - 1) * resolution_m;
}

// Whether the signed distance at the centre of a cube decides all its cells: +1 all free, -1 all
// rock, 0 undecided. `slack` covers roughness and the approximations of the shape distances.
int decide(double centre_distance, double spread, double slack) {
  if (centre_distance > spread + slack) return 1;
  if (centre_distance < -(spread + slack)) return -1;
  return 0;
}

}  // namespace

void OccupancyGrid::snapBounds(Eigen::Vector3d& min_m, Eigen::Vector3d& max_m,
                               double resolution_m) {
  const double brick_m = kBrickCells * resolution_m;
  for (int a = 0; a < 3; ++a) {
    min_m[a] = std::floor(min_m[a] / brick_m) * brick_m;
    max_m[a] = std::max(min_m[a] + brick_m, std::ceil(max_m[a] / brick_m) * brick_m);
  }
}

OccupancyGrid::OccupancyGrid(const std::vector<MineShape>& shapes, const Eigen::Vector3d& min_m,
                             const Eigen::Vector3d& max_m, double resolution_m)
    : min_m_(min_m), resolution_m_(resolution_m), bricks_{0, 0, 0} {
  Eigen::Vector3d max_snapped = max_m;
  snapBounds(min_m_, max_snapped, resolution_m_);
  const double brick_m = kBrickCells * resolution_m_;
  double total = 1.0;
  for (int a = 0; a < 3; ++a) {
    bricks_[a] = static_cast<int>(std::lround((max_snapped[a] - min_m_[a]) / brick_m));
    total *= bricks_[a];
  }
  if (total > 2.0e8) {
    throw std::invalid_argument("world of " + std::to_string(static_cast<long long>(total)) +
                                " bricks is too large for resolution " +
                                std::to_string(resolution_m_) + " m");
  }
  brick_.assign(static_cast<std::size_t>(total), kRock);

  std::vector<const MineShape*> near;
  std::uint64_t words[64];
  for (int bz = 0; bz < bricks_[2]; ++bz) {
    for (int by = 0; by < bricks_[1]; ++by) {
      for (int bx = 0; bx < bricks_[0]; ++bx) {
        const Eigen::Vector3d lo = min_m_ + brick_m * Eigen::Vector3d(bx, by, bz);
        const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(brick_m);
        near.clear();
        // Roughness moves each wall by at most its amplitude, so it changes the sign of a
        // shape's distance only within twice the amplitude of a smooth wall (two walls meet at
        // an edge); half a cell covers the approximations of the smooth distances.
        double roughness = 0.0;
        for (const MineShape& s : shapes) {
          if ((s.aabb_max.array() < lo.array()).any() || (s.aabb_min.array() > hi.array()).any())
            continue;
          near.push_back(&s);
          roughness =
              std::max({roughness, s.left.amplitude(), s.right.amplitude(), s.ceiling.amplitude()});
        }
        const double band = 2.0 * roughness;
        const double slack = 0.5 * resolution_m_ + band;
        const std::size_t index =
            (static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx;
        if (near.empty()) continue;  // rock
        const Eigen::Vector3d centre = 0.5 * (lo + hi);
        const int brick_state = decide(unionSignedDistance(near, centre, false),
                                       centreSpread(kBrickCells, resolution_m_), slack);
        if (brick_state != 0) {
          brick_[index] = brick_state > 0 ? kFree : kRock;
          continue;
        }
        bool all_rock = true, all_free = true;
        for (int kz = 0; kz < kBlocksPerSide; ++kz) {
          for (int ky = 0; ky < kBlocksPerSide; ++ky) {
            for (int kx = 0; kx < kBlocksPerSide; ++kx) {
              const Eigen::Vector3d block_lo =
                  lo + kBlockCells * resolution_m_ * Eigen::Vector3d(kx, ky, kz);
              const int state = decide(
                  unionSignedDistance(
                      near, block_lo + Eigen::Vector3d::Constant(0.5 * kBlockCells * resolution_m_),
                      false),
                  centreSpread(kBlockCells, resolution_m_), slack);
              std::uint64_t word = 0;
              if (state > 0) {
                word = ~std::uint64_t{0};
              } else if (state == 0) {
                for (int cz = 0; cz < kBlockCells; ++cz) {
                  for (int cy = 0; cy < kBlockCells; ++cy) {
                    for (int cx = 0; cx < kBlockCells; ++cx) {
                      const Eigen::Vector3d c =
                          block_lo + resolution_m_ * Eigen::Vector3d(cx + 0.5, cy + 0.5, cz + 0.5);
                      const double smooth = unionSignedDistance(near, c, false);
                      const bool free = smooth > band    ? true
                                        : smooth < -band ? false
                                                         : unionSignedDistance(near, c, true) > 0.0;
                      if (free) word |= std::uint64_t{1} << bitIndex(cx, cy, cz);
                    }
                  }
                }
              }
              words[kx + kBlocksPerSide * (ky + kBlocksPerSide * kz)] = word;
              all_rock = all_rock && word == 0;
              all_free = all_free && word == ~std::uint64_t{0};
            }
          }
        }
        if (all_rock) continue;
        if (all_free) {
          brick_[index] = kFree;
          continue;
        }
        brick_[index] = static_cast<std::int32_t>(masks_.size());
        masks_.insert(masks_.end(), words, words + 64);
      }
    }
  }
  buildFreeDistances();
  buildStretches();
  buildFloorMap();
}

void OccupancyGrid::buildFreeDistances() {
  // Free bricks: the chessboard distance (in bricks) to the nearest brick that is not uniform free,
  // by the exact two-pass chamfer with unit weights on all 26 neighbours. Off the grid counts as
  // free: a ray that leaves the grid has no return anyway.
  const int nx = bricks_[0], ny = bricks_[1], nz = bricks_[2];
  std::vector<std::uint8_t> brick_distance(brick_.size());
  for (std::size_t i = 0; i < brick_.size(); ++i) brick_distance[i] = brick_[i] == kFree ? 255 : 0;
  const auto at = [&](int x, int y, int z) -> std::uint8_t& {
    return brick_distance[(static_cast<std::size_t>(z) * ny + y) * nx + x];
  };
  for (int pass = 0; pass < 2; ++pass) {
    const int s = pass == 0 ? 1 : -1;
    for (int iz = 0; iz < nz; ++iz) {
      const int z = pass == 0 ? iz : nz - 1 - iz;
      for (int iy = 0; iy < ny; ++iy) {
        const int y = pass == 0 ? iy : ny - 1 - iy;
        for (int ix = 0; ix < nx; ++ix) {
          const int x = pass == 0 ? ix : nx - 1 - ix;
          std::uint8_t& d = at(x, y, z);
          if (d == 0) continue;
          int best = d;
          // The 13 neighbours already visited in this pass's order.
          for (int dz = -1; dz <= 0; ++dz) {
            for (int dy = -1; dy <= 1; ++dy) {
              for (int dx = -1; dx <= 1; ++dx) {
                if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0))) continue;
                const int qx = x + s * dx, qy = y + s * dy, qz = z + s * dz;
                if (qx < 0 || qy < 0 || qz < 0 || qx >= nx || qy >= ny || qz >= nz) continue;
                best = std::min(best, at(qx, qy, qz) + 1);
              }
            }
          }
          d = static_cast<std::uint8_t>(best);
        }
      }
    }
  }

  // Mixed bricks: the chessboard distance (in cells, capped) of every cell to the nearest rock
  // cell, by repeated erosion of a bit window around the brick. The window reaches kMaxDistance - 1
  // cells beyond the brick; beyond it counts as rock, which can only lower distances.
  constexpr int kMargin = kMaxCellDistance - 1;
  constexpr int kWindow = kBrickCells + 2 * kMargin;
  static_assert(kWindow <= 64, "a window row must fit in 64 bits");
  constexpr std::uint64_t kRowMask = (std::uint64_t{1} << kWindow) - 1;
  distance_.assign(std::max<std::size_t>(masks_.size() * 64, 1), 0);
  // 16 cells of row (ly, lz) of brick (bx, by, bz), bit = x; off the grid is free.
  const auto brickRow = [&](int bx, int by, int bz, int ly, int lz) -> std::uint64_t {
    if (bx < 0 || by < 0 || bz < 0 || bx >= nx || by >= ny || bz >= nz) return 0xFFFF;
    const std::int32_t state = brick_[(static_cast<std::size_t>(bz) * ny + by) * nx + bx];
    if (state == kRock) return 0;
    if (state < kRock) return 0xFFFF;
    std::uint64_t row = 0;
    const int shift = 4 * (ly & 3) + 16 * (lz & 3);
    for (int kx = 0; kx < kBlocksPerSide; ++kx) {
      const std::uint64_t word =
          masks_[static_cast<std::size_t>(state) + blockIndex(kBlockCells * kx, ly, lz)];
      row |= ((word >> shift) & 0xF) << (kBlockCells * kx);
    }
    return row;
  };
  std::vector<std::uint64_t> rows(kWindow * kWindow), eroded(kWindow * kWindow);
  const auto floorDiv = [](int v) { return v >= 0 ? v / kBrickCells : -((-v + 15) / kBrickCells); };
  for (int bz = 0; bz < nz; ++bz) {
    for (int by = 0; by < ny; ++by) {
      for (int bx = 0; bx < nx; ++bx) {
        const std::int32_t state = brick_[(static_cast<std::size_t>(bz) * ny + by) * nx + bx];
        if (state < 0) continue;
        for (int wz = 0; wz < kWindow; ++wz) {
          const int z = bz * kBrickCells - kMargin + wz;
          const int cbz = floorDiv(z), lz = z - cbz * kBrickCells;
          for (int wy = 0; wy < kWindow; ++wy) {
            const int y = by * kBrickCells - kMargin + wy;
            const int cby = floorDiv(y), ly = y - cby * kBrickCells;
            const std::uint64_t left = brickRow(bx - 1, cby, cbz, ly, lz);
            const std::uint64_t mid = brickRow(bx, cby, cbz, ly, lz);
            const std::uint64_t right = brickRow(bx + 1, cby, cbz, ly, lz);
            rows[wz * kWindow + wy] = ((left >> (kBrickCells - kMargin)) | (mid << kMargin) |
                                       (right << (kMargin + kBrickCells))) &
                                      kRowMask;
          }
        }
        std::uint8_t* out = &distance_[static_cast<std::size_t>(state) * 64];
        // Distance >= k exactly where the cell survives k - 1 erosions by the 3^3 cube.
        for (int k = 1; k <= kMaxCellDistance; ++k) {
          bool any = false;
          for (int lz = 0; lz < kBrickCells; ++lz) {
            for (int ly = 0; ly < kBrickCells; ++ly) {
              std::uint64_t bits =
                  (rows[(lz + kMargin) * kWindow + ly + kMargin] >> kMargin) & 0xFFFF;
              any = any || bits != 0;
              while (bits != 0) {
                const int lx = __builtin_ctzll(bits);
                bits &= bits - 1;
                out[cellIndex(lx, ly, lz)] = static_cast<std::uint8_t>(k);
              }
            }
          }
          if (!any || k == kMaxCellDistance) break;
          for (std::size_t i = 0; i < rows.size(); ++i) {
            rows[i] &= (rows[i] << 1) & (rows[i] >> 1);
          }
          for (int wz = 0; wz < kWindow; ++wz) {
            for (int wy = 0; wy < kWindow; ++wy) {
              const std::uint64_t below = wy > 0 ? rows[wz * kWindow + wy - 1] : 0;
              const std::uint64_t above = wy + 1 < kWindow ? rows[wz * kWindow + wy + 1] : 0;
              eroded[wz * kWindow + wy] = rows[wz * kWindow + wy] & below & above;
            }
          }
          for (int wz = 0; wz < kWindow; ++wz) {
            for (int wy = 0; wy < kWindow; ++wy) {
              const std::uint64_t below = wz > 0 ? eroded[(wz - 1) * kWindow + wy] : 0;
              const std::uint64_t above = wz + 1 < kWindow ? eroded[(wz + 1) * kWindow + wy] : 0;
              rows[wz * kWindow + wy] = eroded[wz * kWindow + wy] & below & above;
            }
          }
        }
      }
    }
  }

  // How far a free brick's free box reaches beyond it (cells): 16 (k - 1) for a brick k bricks
  // from the nearest non-free one. Next to non-free bricks (k = 1) it is the smallest distance of
  // the neighbours' cells that touch the brick: a rock cell r cells from such a cell is r + 1 from
  // the brick, and the touching cell on its shortest path lies in the rock's own brick.
  const auto touchingDistance = [&](std::int32_t mixed, const int offset[3]) {
    const std::uint8_t* cell = &distance_[static_cast<std::size_t>(mixed) * 64];
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = offset[a] < 0 ? kBrickCells - 1 : 0;
      hi[a] = offset[a] > 0 ? 0 : kBrickCells - 1;
    }
    int best = kBrickCells;
    for (int z = lo[2]; z <= hi[2]; ++z) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        for (int x = lo[0]; x <= hi[0]; ++x) best = std::min<int>(best, cell[cellIndex(x, y, z)]);
      }
    }
    return best;
  };
  std::vector<std::int32_t> reach(brick_.size(), 0);
  for (int bz = 0; bz < nz; ++bz) {
    for (int by = 0; by < ny; ++by) {
      for (int bx = 0; bx < nx; ++bx) {
        const std::size_t index = (static_cast<std::size_t>(bz) * ny + by) * nx + bx;
        if (brick_[index] != kFree) continue;
        const int k = brick_distance[index];
        if (k > 1) {
          reach[index] = kBrickCells * (k - 1);
          continue;
        }
        int e = kBrickCells;
        for (int oz = -1; oz <= 1; ++oz) {
          for (int oy = -1; oy <= 1; ++oy) {
            for (int ox = -1; ox <= 1; ++ox) {
              const int qx = bx + ox, qy = by + oy, qz = bz + oz;
              if ((ox == 0 && oy == 0 && oz == 0) || qx < 0 || qy < 0 || qz < 0 || qx >= nx ||
                  qy >= ny || qz >= nz) {
                continue;
              }
              const std::int32_t q = brick_[(static_cast<std::size_t>(qz) * ny + qy) * nx + qx];
              if (q < kRock) continue;
              const int offset[3] = {ox, oy, oz};
              const int layer = q >= 0 ? touchingDistance(q, offset) : 0;
              e = std::min(e, layer);
            }
          }
        }
        reach[index] = e;
      }
    }
  }
  for (std::size_t i = 0; i < brick_.size(); ++i) {
    if (brick_[i] == kFree) brick_[i] = kFree - reach[i];
  }
}

void OccupancyGrid::buildStretches() {
  // For every line of cells along an axis through a mixed brick: the window of the brick's 16 cells
  // and kMaxStretch cells on either side (in the two neighbour bricks), with each cell's chessboard
  // distance (rock and off the grid 0; in a free brick a lower bound, its reach plus one plus the
  // cell's depth in the brick, capped at kMaxCellDistance, above any mixed cell's distance). A cell
  // of distance k stretches by the cells of distance >= k next to it on both sides: up to the
  // nearest smaller distance on each side, found for the whole line by one monotonic stack per
  // side.
  static_assert(kMaxStretch <= kBrickCells, "a window reaches one brick on either side");
  constexpr int kWindow = kBrickCells + 2 * kMaxStretch;
  constexpr int kFirst = kBrickCells - kMaxStretch;  // window start in the lower neighbour brick
  const int nx = bricks_[0], ny = bricks_[1], nz = bricks_[2];
  int value[kWindow], stack[kWindow], up[kBrickCells], down[kBrickCells];
  std::uint8_t best[kBrickCells * kBrickCells * kBrickCells];
  for (int bz = 0; bz < nz; ++bz) {
    for (int by = 0; by < ny; ++by) {
      for (int bx = 0; bx < nx; ++bx) {
        const std::int32_t state = brick_[(static_cast<std::size_t>(bz) * ny + by) * nx + bx];
        if (state < 0) continue;
        std::fill(best, best + 4096, std::uint8_t{0});
        const int b[3] = {bx, by, bz};
        for (int a = 0; a < 3; ++a) {
          const int u = (a + 1) % 3, v = (a + 2) % 3;
          std::int32_t neighbour[2];  // the bricks below and above along a
          for (int side = 0; side < 2; ++side) {
            int q[3] = {b[0], b[1], b[2]};
            q[a] += side == 0 ? -1 : 1;
            neighbour[side] =
                q[a] < 0 || q[a] >= bricks_[a]
                    ? kRock
                    : brick_[(static_cast<std::size_t>(q[2]) * ny + q[1]) * nx + q[0]];
          }
          for (int lv = 0; lv < kBrickCells; ++lv) {
            for (int lu = 0; lu < kBrickCells; ++lu) {
              int l[3];
              l[u] = lu;
              l[v] = lv;
              // Cells [begin, end) of brick q along a into value[at...].
              const auto fill = [&](std::int32_t q, int begin, int end, int* at) {
                if (q == kRock) {
                  std::fill(at, at + (end - begin), 0);
                } else if (q < kRock) {
                  const int depth_uv =
                      std::min({lu, kBrickCells - 1 - lu, lv, kBrickCells - 1 - lv});
                  for (int i = begin; i < end; ++i) {
                    const int depth = std::min({depth_uv, i, kBrickCells - 1 - i});
                    at[i - begin] = std::min(kMaxCellDistance, kFree - q + 1 + depth);
                  }
                } else {
                  const std::uint8_t* cells = &distance_[static_cast<std::size_t>(q) * 64];
                  for (int i = begin; i < end; ++i) {
                    l[a] = i;
                    at[i - begin] = cells[cellIndex(l[0], l[1], l[2])] & kDistanceBits;
                  }
                }
              };
              fill(state, 0, kBrickCells, value + kMaxStretch);
              if (std::all_of(value + kMaxStretch, value + kMaxStretch + kBrickCells,
                              [](int k) { return k == 0; })) {
                continue;
              }
              fill(neighbour[0], kFirst, kBrickCells, value);
              fill(neighbour[1], 0, kMaxStretch, value + kMaxStretch + kBrickCells);
              // Cells with distance >= value[i] after i, and before it, within the window.
              int top = 0;
              for (int j = kWindow - 1; j >= kMaxStretch; --j) {
                while (top > 0 && value[stack[top - 1]] >= value[j]) --top;
                if (j < kMaxStretch + kBrickCells) {
                  up[j - kMaxStretch] = (top > 0 ? stack[top - 1] : kWindow) - j - 1;
                }
                stack[top++] = j;
              }
              top = 0;
              for (int j = 0; j < kMaxStretch + kBrickCells; ++j) {
                while (top > 0 && value[stack[top - 1]] >= value[j]) --top;
                if (j >= kMaxStretch)
                  down[j - kMaxStretch] = j - (top > 0 ? stack[top - 1] : -1) - 1;
                stack[top++] = j;
              }
              for (int i = 0; i < kBrickCells; ++i) {
                if (value[kMaxStretch + i] == 0) continue;
                const int e = std::min(up[i], down[i]);
                int level = 3;
                while (kStretchCells[level] > e) --level;
                l[a] = i;
                std::uint8_t& cell = best[cellIndex(l[0], l[1], l[2])];
                if (level > cell >> 6) cell = static_cast<std::uint8_t>(level << 6 | a << 4);
              }
            }
          }
        }
        std::uint8_t* cells = &distance_[static_cast<std::size_t>(state) * 64];
        for (int i = 0; i < 4096; ++i) cells[i] = static_cast<std::uint8_t>(cells[i] | best[i]);
      }
    }
  }
}

void OccupancyGrid::buildFloorMap() {
  constexpr int kColumnCells = kBrickCells * kBrickCells;
  floor_column_.assign(static_cast<std::size_t>(bricks_[0]) * bricks_[1], kRock);
  for (int by = 0; by < bricks_[1]; ++by) {
    for (int bx = 0; bx < bricks_[0]; ++bx) {
      int lowest[kColumnCells];
      std::fill(lowest, lowest + kColumnCells, -1);
      int missing = kColumnCells;
      for (int bz = 0; bz < bricks_[2] && missing > 0; ++bz) {
        if (brick_[(static_cast<std::size_t>(bz) * bricks_[1] + by) * bricks_[0] + bx] == kRock) {
          continue;
        }
        for (int lz = 0; lz < kBrickCells && missing > 0; ++lz) {
          for (int ly = 0; ly < kBrickCells; ++ly) {
            for (int lx = 0; lx < kBrickCells; ++lx) {
              int& cell = lowest[lx + kBrickCells * ly];
              const int z = bz * kBrickCells + lz;
              if (cell < 0 && cellFree(bx * kBrickCells + lx, by * kBrickCells + ly, z)) {
                cell = z;
                --missing;
              }
            }
          }
        }
      }
      if (missing == kColumnCells) continue;
      floor_column_[static_cast<std::size_t>(by) * bricks_[0] + bx] =
          static_cast<std::int32_t>(floor_cell_.size());
      floor_cell_.insert(floor_cell_.end(), lowest, lowest + kColumnCells);
    }
  }
}

double OccupancyGrid::floorHeight(double x_m, double y_m) const {
  constexpr double kNoFloor = -std::numeric_limits<double>::infinity();
  const double gx = (x_m - min_m_.x()) / resolution_m_, gy = (y_m - min_m_.y()) / resolution_m_;
  if (!(gx >= 0.0) || !(gy >= 0.0) || gx >= bricks_[0] * kBrickCells ||
      gy >= bricks_[1] * kBrickCells) {
    return kNoFloor;
  }
  const int x = static_cast<int>(gx), y = static_cast<int>(gy);
  const std::int32_t column =
      floor_column_[static_cast<std::size_t>(y >> 4) * bricks_[0] + (x >> 4)];
  if (column == kRock) return kNoFloor;
  const int z = floor_cell_[static_cast<std::size_t>(column) + (x & 15) + kBrickCells * (y & 15)];
  return z < 0 ? kNoFloor : min_m_.z() + z * resolution_m_;
}

Eigen::Vector3d OccupancyGrid::maxCorner() const {
  return min_m_ + kBrickCells * resolution_m_ * Eigen::Vector3d(bricks_[0], bricks_[1], bricks_[2]);
}

std::size_t OccupancyGrid::memoryBytes() const {
  return brick_.size() * sizeof(std::int32_t) + masks_.size() * sizeof(std::uint64_t) +
         (floor_column_.size() + floor_cell_.size()) * sizeof(std::int32_t) + distance_.size();
}

bool OccupancyGrid::cellFree(int x, int y, int z) const {
  const std::int32_t state =
      brick_[(static_cast<std::size_t>(z >> 4) * bricks_[1] + (y >> 4)) * bricks_[0] + (x >> 4)];
  if (state == kRock) return false;
  if (state < kRock) return true;
  const int lx = x & 15, ly = y & 15, lz = z & 15;
  return (masks_[static_cast<std::size_t>(state) + blockIndex(lx, ly, lz)] >>
          bitIndex(lx, ly, lz)) &
         1u;
}

bool OccupancyGrid::isFree(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d g = (p - min_m_) / resolution_m_;
  int c[3];
  for (int a = 0; a < 3; ++a) {
    if (!(g[a] >= 0.0) || g[a] >= bricks_[a] * kBrickCells) return false;
    c[a] = static_cast<int>(g[a]);
  }
  return cellFree(c[0], c[1], c[2]);
}

// One ray's walk, in cell units: origin, direction, the current cell and distance, the limit.
struct OccupancyGrid::RayWalk {
  double o[3], d[3], inv_d[3];
  bool forward[3];
  int c[3];
  double t, t_end;
};

int OccupancyGrid::beginRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double max_range_m, RayWalk& ray) const {
  // Non-finite or absurd input has no meaningful answer (and would overflow the cell indices).
  if (!origin.allFinite() || !direction.allFinite() || !(max_range_m > 0.0) ||
      origin.cwiseAbs().maxCoeff() > 1e7 || std::abs(direction.squaredNorm() - 1.0) > 1e-6) {
    return kNoReturn;
  }
  const double inv_res = 1.0 / resolution_m_;
  ray.t = 0.0;
  ray.t_end = max_range_m * inv_res;
  for (int a = 0; a < 3; ++a) {
    const int cells = bricks_[a] * kBrickCells;
    ray.o[a] = (origin[a] - min_m_[a]) * inv_res;
    ray.d[a] = direction[a];
    // An axis the ray does not move along never gives the exit: its face is +infinity away.
    ray.forward[a] = ray.d[a] >= 0.0;
    if (ray.d[a] == 0.0) {
      ray.inv_d[a] = std::numeric_limits<double>::infinity();
      if (ray.o[a] < 0.0 || ray.o[a] >= cells) return kNoReturn;
      continue;
    }
    ray.inv_d[a] = 1.0 / ray.d[a];
    double t_lo = (0.0 - ray.o[a]) * ray.inv_d[a], t_hi = (cells - ray.o[a]) * ray.inv_d[a];
    if (t_lo > t_hi) std::swap(t_lo, t_hi);
    ray.t = std::max(ray.t, t_lo);
    ray.t_end = std::min(ray.t_end, t_hi);
  }
  if (ray.t > ray.t_end) return kNoReturn;
  for (int a = 0; a < 3; ++a) {
    ray.c[a] = std::clamp(truncate(ray.o[a] + ray.t * ray.d[a]), 0, bricks_[a] * kBrickCells - 1);
  }
  return kWalking;
}

// The free box around cell c (its chessboard distance's cube, stretched along the cell's axis, or
// a free brick grown by its reach), in cells, hi exclusive; false when c is rock.
inline bool OccupancyGrid::freeCube(const int c[3], int lo[3], int hi[3]) const {
  const std::int32_t state =
      brick_[(static_cast<std::size_t>(c[2] >> 4) * bricks_[1] + (c[1] >> 4)) * bricks_[0] +
             (c[0] >> 4)];
  // Branch-free over mixed and free bricks (which alternate unpredictably along a ray): a cell of
  // a mixed brick with distance k is the centre of a free cube of 2k - 1 cells; a free brick is
  // free `reach` cells beyond it. distance_[0] stands in for the cell of a free brick (its distance
  // and stretch are not used).
  const bool mixed = state >= 0;
  const std::size_t cell =
      mixed ? static_cast<std::size_t>(state) * 64 + cellIndex(c[0] & 15, c[1] & 15, c[2] & 15) : 0;
  const int packed = distance_[cell];
  const int k = packed & kDistanceBits;
  if (state == kRock || (mixed && k == 0)) return false;
  const int reach = mixed ? k - 1 : kFree - state;
  const int span = mixed ? 0 : kBrickCells - 1;
  for (int a = 0; a < 3; ++a) {
    lo[a] = (c[a] & ~span) - reach;
    hi[a] = (c[a] | span) + 1 + reach;
  }
  // A mixed cell's cube, stretched along the cell's axis.
  const int stretch = mixed ? packed : 0;
  const int axis = (stretch >> 4) & 3, e = kStretchCells[stretch >> 6];
  lo[axis] -= e;
  hi[axis] += e;
  return true;
}

// Leaves the free cube [lo, hi) holding the current cell through the face the ray crosses first
// and lands in the cell beyond. The exit axis steps exactly; the others follow the ray but stay
// within the cube (which is free), so rounding never stalls the walk nor skips a rock cell.
inline int OccupancyGrid::leaveCube(RayWalk& ray, const int lo[3], const int hi[3]) const {
  int* c = ray.c;
  double t_face[3];
  for (int a = 0; a < 3; ++a) {
    t_face[a] = ((ray.forward[a] ? hi[a] : lo[a]) - ray.o[a]) * ray.inv_d[a];
  }
  int axis = t_face[1] < t_face[0] ? 1 : 0;
  axis = t_face[2] < t_face[axis] ? 2 : axis;
  ray.t = std::max(ray.t, t_face[axis]);
  if (ray.t > ray.t_end) return kNoReturn;
  for (int a = 0; a < 3; ++a) {
    // Floor by truncation of a shifted value: a cube reaches at most 16 * 254 cells beyond the
    // grid's low faces, so the shifted position is positive.
    constexpr int kShift = 8192;
    const int f = static_cast<int>(ray.o[a] + ray.t * ray.d[a] + kShift) - kShift;
    c[a] = std::clamp(f, lo[a], hi[a] - 1);
  }
  c[axis] = ray.forward[axis] ? hi[axis] : lo[axis] - 1;
  const bool inside =
      static_cast<unsigned>(c[0]) < static_cast<unsigned>(bricks_[0] * kBrickCells) &&
      static_cast<unsigned>(c[1]) < static_cast<unsigned>(bricks_[1] * kBrickCells) &&
      static_cast<unsigned>(c[2]) < static_cast<unsigned>(bricks_[2] * kBrickCells);
  return inside ? kWalking : kNoReturn;
}

inline int OccupancyGrid::stepRay(RayWalk& ray) const {
  int lo[3], hi[3];
  if (!freeCube(ray.c, lo, hi)) return kHit;
  return leaveCube(ray, lo, hi);
}

std::optional<double> OccupancyGrid::castRay(const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& direction,
                                             double max_range_m) const {
  RayWalk ray;
  int status = beginRay(origin, direction, max_range_m, ray);
  while (status == kWalking) status = stepRay(ray);
  if (status == kNoReturn) return std::nullopt;
  return ray.t * resolution_m_;
}

// Whether every cell of the box [lo, hi) (inside the grid) is free. Walks its rows along the
// longest axis and skips the cells a chessboard distance (or a free brick) already vouches for.
bool OccupancyGrid::boxFree(const int lo[3], const int hi[3]) const {
  int r = 0;
  for (int a = 1; a < 3; ++a) r = hi[a] - lo[a] > hi[r] - lo[r] ? a : r;
  const int p = (r + 1) % 3, q = (r + 2) % 3;
  int c[3];
  for (c[q] = lo[q]; c[q] < hi[q]; ++c[q]) {
    for (c[p] = lo[p]; c[p] < hi[p]; ++c[p]) {
      for (c[r] = lo[r]; c[r] < hi[r];) {
        const std::int32_t state =
            brick_[(static_cast<std::size_t>(c[2] >> 4) * bricks_[1] + (c[1] >> 4)) * bricks_[0] +
                   (c[0] >> 4)];
        if (state == kRock) return false;
        if (state < kRock) {
          c[r] = (c[r] | (kBrickCells - 1)) + 1;
          continue;
        }
        const int packed = distance_[static_cast<std::size_t>(state) * 64 +
                                     cellIndex(c[0] & 15, c[1] & 15, c[2] & 15)];
        const int k = packed & kDistanceBits;
        if (k == 0) return false;
        // The cells up to k - 1 further along the row are within k - 1 of this one, and so of the
        // cells its stretch covers if that runs along the row.
        c[r] += k + (((packed >> 4) & 3) == r ? kStretchCells[packed >> 6] : 0);
      }
    }
  }
  return true;
}

OccupancyGrid::ScanStart OccupancyGrid::scanStart(const Eigen::Vector3d& origin) const {
  ScanStart start;
  start.origin = origin;
  RayWalk probe;
  if (beginRay(origin, Eigen::Vector3d::UnitX(), 1.0, probe) != kWalking || probe.t != 0.0) {
    return start;
  }
  start.in_grid = true;
  std::copy(probe.c, probe.c + 3, start.cell);
  start.free = freeCube(start.cell, start.lo, start.hi);
  if (!start.free) return start;
  // Grow the box one layer at a time on each face in turn while the new layer is free, within the
  // grid and kScanBoxReach cells of the origin cell.
  for (int a = 0; a < 3; ++a) {
    start.lo[a] = std::max(start.lo[a], 0);
    start.hi[a] = std::min(start.hi[a], bricks_[a] * kBrickCells);
  }
  bool open[6] = {true, true, true, true, true, true};
  for (bool grew = true; grew;) {
    grew = false;
    for (int f = 0; f < 6; ++f) {
      if (!open[f]) continue;
      const int a = f / 2;
      const bool up = f % 2 == 1;
      int lo[3], hi[3];
      std::copy(start.lo, start.lo + 3, lo);
      std::copy(start.hi, start.hi + 3, hi);
      if (up) {
        lo[a] = hi[a]++;
      } else {
        hi[a] = lo[a]--;
      }
      const bool within =
          up ? hi[a] <= std::min(bricks_[a] * kBrickCells, start.cell[a] + 1 + kScanBoxReach)
             : lo[a] >= std::max(0, start.cell[a] - kScanBoxReach);
      if (!within || !boxFree(lo, hi)) {
        open[f] = false;
        continue;
      }
      (up ? start.hi : start.lo)[a] = up ? hi[a] : lo[a];
      grew = true;
    }
  }
  return start;
}

// beginRay for a ray from a scan's origin that lies in the grid (start.in_grid): the same values
// (t = 0 and the origin's cell for every direction; the same t_end), computed from the origin in
// cell units once per scan.
inline int OccupancyGrid::beginScanRay(const ScanStart& start, const double origin_cells[3],
                                       const Eigen::Vector3d& direction, double t_max,
                                       RayWalk& ray) const {
  if (!direction.allFinite() || std::abs(direction.squaredNorm() - 1.0) > 1e-6) return kNoReturn;
  ray.t = 0.0;
  ray.t_end = t_max;
  for (int a = 0; a < 3; ++a) {
    const int cells = bricks_[a] * kBrickCells;
    ray.o[a] = origin_cells[a];
    ray.d[a] = direction[a];
    ray.forward[a] = ray.d[a] >= 0.0;
    if (ray.d[a] == 0.0) {
      ray.inv_d[a] = std::numeric_limits<double>::infinity();
      if (ray.o[a] >= cells) return kNoReturn;  // on the grid's upper face
      continue;
    }
    ray.inv_d[a] = 1.0 / ray.d[a];
    // The exit from the grid; the entry (t_lo) is at or before the origin.
    const double t_hi = ((ray.forward[a] ? cells : 0.0) - ray.o[a]) * ray.inv_d[a];
    ray.t_end = std::min(ray.t_end, t_hi);
  }
  if (ray.t > ray.t_end) return kNoReturn;
  std::copy(start.cell, start.cell + 3, ray.c);
  return kWalking;
}

void OccupancyGrid::castRays(const ScanStart& start, std::span<const Eigen::Vector3d> directions,
                             double max_range_m, std::span<float> ranges_m) const {
  // A step is a chain of dependent loads and arithmetic; walking several rays in turn lets the
  // processor overlap their chains. A lane that finishes takes the next ray at once.
  constexpr int kLanes = 8;
  constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
  const std::size_t n = std::min(directions.size(), ranges_m.size());
  RayWalk lane[kLanes];
  std::size_t lane_ray[kLanes];
  std::size_t next = 0;
  const auto finish = [&](std::size_t i, int status, const RayWalk& ray) {
    ranges_m[i] = status == kHit ? static_cast<float>(ray.t * resolution_m_) : kNone;
  };
  // From an origin in the grid, every ray starts in its cell at t = 0; beginScanRay does the rest
  // of beginRay's work (the same arithmetic) without repeating the origin's part.
  const bool in_grid = start.in_grid && max_range_m > 0.0;
  const double inv_res = 1.0 / resolution_m_;
  const double t_max = max_range_m * inv_res;
  double origin_cells[3];
  for (int a = 0; a < 3; ++a) origin_cells[a] = (start.origin[a] - min_m_[a]) * inv_res;
  const auto refill = [&](int l) {
    while (next < n) {
      const std::size_t i = next++;
      RayWalk& ray = lane[l];
      int status = in_grid ? beginScanRay(start, origin_cells, directions[i], t_max, ray)
                           : beginRay(start.origin, directions[i], max_range_m, ray);
      // A ray from the origin's cell leaves the scan's free box in one step (or hits at once).
      if (status == kWalking && start.in_grid && ray.t == 0.0 &&
          std::equal(ray.c, ray.c + 3, start.cell)) {
        status = start.free ? leaveCube(ray, start.lo, start.hi) : kHit;
      }
      if (status == kWalking) {
        lane_ray[l] = i;
        return true;
      }
      finish(i, status, ray);
    }
    return false;
  };
  int active = 0;
  while (active < kLanes && refill(active)) ++active;
  while (active > 0) {
    for (int l = 0; l < active;) {
      const int status = stepRay(lane[l]);
      if (status == kWalking) {
        ++l;
        continue;
      }
      finish(lane_ray[l], status, lane[l]);
      if (refill(l)) {
        ++l;
      } else {
        --active;
        lane[l] = lane[active];
        lane_ray[l] = lane_ray[active];
      }
    }
  }
}

}  // namespace hero::sim
