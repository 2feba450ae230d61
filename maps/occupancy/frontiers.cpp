#include "maps/occupancy/frontiers.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hero::maps {
namespace {

void require(bool ok, const std::string& field, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument("FrontierParams." + field + " = " + std::to_string(value) +
                                ": expected " + expected);
  }
}

constexpr std::uint8_t kUnknown = static_cast<std::uint8_t>(VoxelState::Unknown);
constexpr std::uint8_t kFree = static_cast<std::uint8_t>(VoxelState::Free);
constexpr std::uint8_t kOccupied = static_cast<std::uint8_t>(VoxelState::Occupied);
constexpr int kMaxKey = 0xFFFF;
constexpr int kTile = 64;  // block edge (voxels) examined at once, so the scratch stays small
constexpr int kDirections[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

// The centre of a voxel at the finest depth, as OctoMap's keyToCoord computes it.
double keyCentre(std::uint32_t k, double resolution_m) {
  return (static_cast<double>(static_cast<int>(k) - 32768) + 0.5) * resolution_m;
}
Eigen::Vector3d keyCentre(PackedKey k, double resolution_m) {
  return {keyCentre(keyX(k), resolution_m), keyCentre(keyY(k), resolution_m),
          keyCentre(keyZ(k), resolution_m)};
}

// Voxel keys covering a world box (voxel-face aligned, or any box: the voxels holding its
// corners), clamped to the key range; false when the box is empty.
bool boxKeys(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box, int lo[3], int hi[3]) {
  if (box.isEmpty()) return false;
  const double inset = 0.25 * tree.getResolution();  // a face-aligned corner belongs inside
  for (int a = 0; a < 3; ++a) {
    const double res = tree.getResolution();
    const double lo_m = std::min(box.min()[a] + inset, box.max()[a]);
    const double hi_m = std::max(box.max()[a] - inset, lo_m);
    lo[a] = std::clamp(static_cast<int>(std::floor(lo_m / res)) + 32768, 0, kMaxKey);
    hi[a] = std::clamp(static_cast<int>(std::floor(hi_m / res)) + 32768, 0, kMaxKey);
  }
  return true;
}

bool knownFree(const octomap::OcTree& tree, const octomap::OcTreeKey& key) {
  const octomap::OcTreeNode* node = tree.search(key);
  return node != nullptr && !tree.isNodeOccupied(node);
}

// Every voxel touching the ball of radius_m around p is known free.
bool ballFree(const octomap::OcTree& tree, const Eigen::Vector3d& p, double radius_m) {
  octomap::OcTreeKey centre;
  if (!tree.coordToKeyChecked(p.x(), p.y(), p.z(), centre)) return false;
  const double res = tree.getResolution();
  const int r = static_cast<int>(std::ceil(radius_m / res));
  for (int dz = -r; dz <= r; ++dz) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int k[3] = {centre[0] + dx, centre[1] + dy, centre[2] + dz};
        if (k[0] < 0 || k[1] < 0 || k[2] < 0 || k[0] > kMaxKey || k[1] > kMaxKey ||
            k[2] > kMaxKey) {
          return false;
        }
        // Distance from p to the voxel's cube.
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a) {
          const double c = keyCentre(static_cast<std::uint32_t>(k[a]), res);
          const double d = std::max(0.0, std::abs(p[a] - c) - 0.5 * res);
          d2 += d * d;
        }
        // Touching counts (with a margin for rounding): a voxel tangent to the ball is checked.
        const double reach_m = radius_m + 1e-6;
        if (d2 > reach_m * reach_m) continue;
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(k[0]),
                                     static_cast<octomap::key_type>(k[1]),
                                     static_cast<octomap::key_type>(k[2]));
        if (!knownFree(tree, key)) return false;
      }
    }
  }
  return true;
}

// Distinct unknown voxels seen from p along a fixed fan of rays (see FrontierViewpoint).
std::size_t informationGain(const octomap::OcTree& tree, const Eigen::Vector3d& p, double range_m,
                            octomap::KeyRay& ray, VoxelKeySet& seen) {
  constexpr int kAzimuths = 24;
  constexpr int kElevations = 5;
  seen.clear();
  const octomap::point3d origin(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                static_cast<float>(p.z()));
  for (int e = 0; e < kElevations; ++e) {
    const double el = (-30.0 + 15.0 * e) * std::numbers::pi / 180.0;
    for (int a = 0; a < kAzimuths; ++a) {
      const double az = 2.0 * std::numbers::pi * a / kAzimuths;
      const Eigen::Vector3d end =
          p + range_m * Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                        std::sin(el));
      const octomap::point3d end_point(static_cast<float>(end.x()), static_cast<float>(end.y()),
                                       static_cast<float>(end.z()));
      if (!tree.computeRayKeys(origin, end_point, ray)) continue;
      for (const octomap::OcTreeKey& k : ray) {
        const octomap::OcTreeNode* node = tree.search(k);
        if (node == nullptr) {
          seen.insert(packKey(k[0], k[1], k[2]));
        } else if (tree.isNodeOccupied(node)) {
          break;
        }
      }
    }
  }
  return seen.size();
}

}  // namespace

void validate(const FrontierParams& p) {
  require(std::isfinite(p.surface_shell_m) && p.surface_shell_m >= 0.0 && p.surface_shell_m <= 2.0,
          "surface_shell_m", "0 .. 2 m", p.surface_shell_m);
  require(p.min_unknown_depth_voxels >= 1 && p.min_unknown_depth_voxels <= 8,
          "min_unknown_depth_voxels", "1 .. 8", p.min_unknown_depth_voxels);
  require(p.opening_half_width_voxels >= 0 && p.opening_half_width_voxels <= 8,
          "opening_half_width_voxels", "0 .. 8", p.opening_half_width_voxels);
  require(p.min_cluster_voxels >= 1, "min_cluster_voxels", ">= 1", p.min_cluster_voxels);
  require(std::isfinite(p.viewpoint_standoff_m) && p.viewpoint_standoff_m > 0.0,
          "viewpoint_standoff_m", "> 0 m", p.viewpoint_standoff_m);
  require(std::isfinite(p.viewpoint_max_distance_m) &&
              p.viewpoint_max_distance_m >= p.viewpoint_standoff_m,
          "viewpoint_max_distance_m", ">= viewpoint_standoff_m", p.viewpoint_max_distance_m);
  require(std::isfinite(p.vehicle_radius_m) && p.vehicle_radius_m >= 0.0, "vehicle_radius_m",
          ">= 0 m", p.vehicle_radius_m);
  require(std::isfinite(p.gain_range_m) && p.gain_range_m > 0.0, "gain_range_m", "> 0 m",
          p.gain_range_m);
  require(p.max_viewpoints_per_cluster >= 0 && p.max_viewpoints_per_cluster <= 48,
          "max_viewpoints_per_cluster", "0 .. 48", p.max_viewpoints_per_cluster);
  if (!p.bounds_world.isEmpty()) {
    require(!p.bounds_world.min().hasNaN() && !p.bounds_world.max().hasNaN(), "bounds_world",
            "a box without NaN (or an empty box)", 0.0);
  }
}

FrontierTracker::FrontierTracker(const FrontierParams& params) : params_(params) {
  validate(params_);
}

int FrontierTracker::reachVoxels() const {
  const int shell =
      resolution_m_ > 0.0
          ? static_cast<int>(std::ceil(params_.surface_shell_m / resolution_m_ - 1e-9))
          : 0;
  return std::max(
      {params_.min_unknown_depth_voxels, 1 + params_.opening_half_width_voxels, 1 + shell});
}

void FrontierTracker::update(const OccupancyMap& map,
                             const Eigen::AlignedBox3d& updated_box_world) {
  const octomap::OcTree& tree = map.tree();
  resolution_m_ = tree.getResolution();
  int lo[3], hi[3];
  if (!boxKeys(tree, updated_box_world, lo, hi)) return;
  const int reach = reachVoxels();
  std::uint32_t a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<std::uint32_t>(std::max(0, lo[i] - reach));
    b[i] = static_cast<std::uint32_t>(std::min(kMaxKey, hi[i] + reach));
  }
  std::erase_if(frontier_, [&](PackedKey k) {
    const std::uint32_t c[3] = {keyX(k), keyY(k), keyZ(k)};
    return c[0] >= a[0] && c[0] <= b[0] && c[1] >= a[1] && c[1] <= b[1] && c[2] >= a[2] &&
           c[2] <= b[2];
  });
  examine(map, a, b);
  frontier_.insert(frontier_.end(), found_.begin(), found_.end());
  std::sort(frontier_.begin(), frontier_.end());
}

void FrontierTracker::recompute(const OccupancyMap& map) {
  const octomap::OcTree& tree = map.tree();
  resolution_m_ = tree.getResolution();
  frontier_.clear();
  if (tree.size() == 0) return;
  double min_m[3], max_m[3];
  tree.getMetricMin(min_m[0], min_m[1], min_m[2]);
  tree.getMetricMax(max_m[0], max_m[1], max_m[2]);
  int lo[3], hi[3];
  if (!boxKeys(tree,
               Eigen::AlignedBox3d(Eigen::Vector3d(min_m[0], min_m[1], min_m[2]),
                                   Eigen::Vector3d(max_m[0], max_m[1], max_m[2])),
               lo, hi)) {
    return;
  }
  std::uint32_t a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<std::uint32_t>(lo[i]);
    b[i] = static_cast<std::uint32_t>(hi[i]);
  }
  examine(map, a, b);
  frontier_ = found_;
  std::sort(frontier_.begin(), frontier_.end());
}

void FrontierTracker::examine(const OccupancyMap& map, const std::uint32_t lo[3],
                              const std::uint32_t hi[3]) {
  const octomap::OcTree& tree = map.tree();
  const unsigned depth_max = tree.getTreeDepth();
  const int reach = reachVoxels();  // the padding every block needs
  const int shell_voxels =
      static_cast<int>(std::ceil(params_.surface_shell_m / resolution_m_ - 1e-9));
  const int depth = params_.min_unknown_depth_voxels;
  const int half_width = params_.opening_half_width_voxels;
  const bool bounded = !params_.bounds_world.isEmpty();
  found_.clear();

  for (std::uint32_t z0 = lo[2]; z0 <= hi[2]; z0 += kTile) {
    for (std::uint32_t y0 = lo[1]; y0 <= hi[1]; y0 += kTile) {
      for (std::uint32_t x0 = lo[0]; x0 <= hi[0]; x0 += kTile) {
        // Block [a, b] and its padding [pa, pb] (the voxels its test looks at).
        const int a[3] = {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(z0)};
        int b[3], pa[3], pb[3], n[3];
        for (int i = 0; i < 3; ++i) {
          b[i] = std::min(a[i] + kTile - 1, static_cast<int>(hi[i]));
          pa[i] = std::max(0, a[i] - reach);
          pb[i] = std::min(kMaxKey, b[i] + reach);
          n[i] = pb[i] - pa[i] + 1;
        }
        tile_state_.assign(static_cast<std::size_t>(n[0]) * n[1] * n[2], kUnknown);
        const auto index = [&](int x, int y, int z) {
          return (static_cast<std::size_t>(z - pa[2]) * n[1] + (y - pa[1])) * n[0] + (x - pa[0]);
        };
        // Outside the padding only at the key range's edge: unknown there.
        const auto at = [&](int x, int y, int z) {
          if (x < pa[0] || y < pa[1] || z < pa[2] || x > pb[0] || y > pb[1] || z > pb[2]) {
            return kUnknown;
          }
          return tile_state_[index(x, y, z)];
        };

        bool any_free = false;
        const octomap::OcTreeKey key_lo(static_cast<octomap::key_type>(pa[0]),
                                        static_cast<octomap::key_type>(pa[1]),
                                        static_cast<octomap::key_type>(pa[2]));
        const octomap::OcTreeKey key_hi(static_cast<octomap::key_type>(pb[0]),
                                        static_cast<octomap::key_type>(pb[1]),
                                        static_cast<octomap::key_type>(pb[2]));
        for (auto it = tree.begin_leafs_bbx(key_lo, key_hi), end = tree.end_leafs_bbx(); it != end;
             ++it) {
          const octomap::OcTreeKey k = it.getIndexKey();
          const int size = 1 << (depth_max - it.getDepth());
          const std::uint8_t v = tree.isNodeOccupied(*it) ? kOccupied : kFree;
          int from[3], to[3];
          for (int i = 0; i < 3; ++i) {
            from[i] = std::max(static_cast<int>(k[i]), pa[i]);
            to[i] = std::min(static_cast<int>(k[i]) + size - 1, pb[i]);
          }
          any_free = any_free || v == kFree;
          for (int z = from[2]; z <= to[2]; ++z) {
            for (int y = from[1]; y <= to[1]; ++y) {
              std::fill_n(tile_state_.begin() + static_cast<std::ptrdiff_t>(index(from[0], y, z)),
                          to[0] - from[0] + 1, v);
            }
          }
        }
        if (!any_free) continue;

        // Is u (unknown, reached from a free voxel along direction d) an opening?
        const auto opening = [&](int ux, int uy, int uz, const int d[3]) {
          for (int k = 1; k < depth; ++k) {
            if (at(ux + k * d[0], uy + k * d[1], uz + k * d[2]) != kUnknown) return false;
          }
          // A face of unknown space across d, not a crevice: unknown for half_width voxels on
          // both sides of u along the two axes perpendicular to d.
          for (int axis = 0; axis < 3; ++axis) {
            if (d[axis] != 0) continue;
            for (int k = 1; k <= half_width; ++k) {
              int e[3] = {0, 0, 0};
              e[axis] = k;
              if (at(ux + e[0], uy + e[1], uz + e[2]) != kUnknown ||
                  at(ux - e[0], uy - e[1], uz - e[2]) != kUnknown) {
                return false;
              }
            }
          }
          for (int z = uz - shell_voxels; z <= uz + shell_voxels; ++z) {
            for (int y = uy - shell_voxels; y <= uy + shell_voxels; ++y) {
              for (int x = ux - shell_voxels; x <= ux + shell_voxels; ++x) {
                if (at(x, y, z) == kOccupied) return false;
              }
            }
          }
          return true;
        };
        const int directions = params_.vertical_openings ? 6 : 4;
        for (int z = a[2]; z <= b[2]; ++z) {
          for (int y = a[1]; y <= b[1]; ++y) {
            for (int x = a[0]; x <= b[0]; ++x) {
              if (tile_state_[index(x, y, z)] != kFree) continue;
              if (bounded) {
                const Eigen::Vector3d c(keyCentre(static_cast<std::uint32_t>(x), resolution_m_),
                                        keyCentre(static_cast<std::uint32_t>(y), resolution_m_),
                                        keyCentre(static_cast<std::uint32_t>(z), resolution_m_));
                if (!params_.bounds_world.contains(c)) continue;
              }
              for (int i = 0; i < directions; ++i) {
                const int* d = kDirections[i];
                const int ux = x + d[0], uy = y + d[1], uz = z + d[2];
                if (at(ux, uy, uz) == kUnknown && opening(ux, uy, uz, d)) {
                  found_.push_back(packKey(static_cast<std::uint32_t>(x),
                                           static_cast<std::uint32_t>(y),
                                           static_cast<std::uint32_t>(z)));
                  break;
                }
              }
            }
          }
        }
      }
    }
  }
}

std::vector<Eigen::Vector3d> FrontierTracker::voxelCentres() const {
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(frontier_.size());
  for (PackedKey k : frontier_) centres.push_back(keyCentre(k, resolution_m_));
  return centres;
}

std::vector<FrontierCluster> FrontierTracker::clusters(const OccupancyMap& map) const {
  const octomap::OcTree& tree = map.tree();
  const double res = tree.getResolution();
  std::vector<FrontierCluster> out;
  std::vector<bool> visited(frontier_.size(), false);
  std::vector<std::size_t> members;
  octomap::KeyRay ray;
  VoxelKeySet seen;
  const auto find = [&](int x, int y, int z) -> std::ptrdiff_t {
    if (x < 0 || y < 0 || z < 0 || x > kMaxKey || y > kMaxKey || z > kMaxKey) return -1;
    const PackedKey k = packKey(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y),
                                static_cast<std::uint32_t>(z));
    const auto it = std::lower_bound(frontier_.begin(), frontier_.end(), k);
    return it != frontier_.end() && *it == k ? it - frontier_.begin() : -1;
  };

  for (std::size_t seed = 0; seed < frontier_.size(); ++seed) {
    if (visited[seed]) continue;
    visited[seed] = true;
    members.assign(1, seed);
    for (std::size_t m = 0; m < members.size(); ++m) {
      const PackedKey k = frontier_[members[m]];
      const int x = static_cast<int>(keyX(k)), y = static_cast<int>(keyY(k)),
                z = static_cast<int>(keyZ(k));
      for (int dz = -1; dz <= 1; ++dz) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            const std::ptrdiff_t j = find(x + dx, y + dy, z + dz);
            if (j >= 0 && !visited[static_cast<std::size_t>(j)]) {
              visited[static_cast<std::size_t>(j)] = true;
              members.push_back(static_cast<std::size_t>(j));
            }
          }
        }
      }
    }
    if (members.size() < static_cast<std::size_t>(params_.min_cluster_voxels)) continue;

    FrontierCluster c;
    c.id = static_cast<int>(out.size());
    c.voxel_count = members.size();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t m : members) {
      const Eigen::Vector3d p = keyCentre(frontier_[m], res);
      sum += p;
      c.box_world.extend(p - Eigen::Vector3d::Constant(0.5 * res));
      c.box_world.extend(p + Eigen::Vector3d::Constant(0.5 * res));
    }
    c.centroid_world = sum / static_cast<double>(members.size());

    if (params_.max_viewpoints_per_cluster > 0) {
      // Rings of candidates at growing distances, one every ~0.5 m along the ring; the first ring
      // with a free candidate is used (far from where the scans were taken, gaps between beams
      // leave no ball fully known). At most kMaxGainEvaluations of its free candidates, spread
      // evenly, get their gain computed (each costs ~1 ms).
      constexpr double kHeights[3] = {0.0, -0.5, 0.5};
      constexpr std::size_t kMaxGainEvaluations = 24;
      std::vector<Eigen::Vector3d> free_candidates;
      for (double dist = params_.viewpoint_standoff_m;
           dist <= params_.viewpoint_max_distance_m + 1e-9 && free_candidates.empty();
           dist += 0.5 * params_.viewpoint_standoff_m) {
        const int azimuths =
            std::max(16, static_cast<int>(std::ceil(2.0 * std::numbers::pi * dist / 0.5)));
        for (double dz : kHeights) {
          for (int i = 0; i < azimuths; ++i) {
            const double az = 2.0 * std::numbers::pi * i / azimuths;
            const Eigen::Vector3d p =
                c.centroid_world + Eigen::Vector3d(dist * std::cos(az), dist * std::sin(az), dz);
            if (ballFree(tree, p, params_.vehicle_radius_m)) free_candidates.push_back(p);
          }
        }
      }
      const std::size_t n = free_candidates.size();
      const std::size_t evaluated = std::min(n, kMaxGainEvaluations);
      for (std::size_t j = 0; j < evaluated; ++j) {
        const Eigen::Vector3d& p = free_candidates[j * n / evaluated];
        FrontierViewpoint v;
        v.p_world = p;
        v.yaw_rad = std::atan2(c.centroid_world.y() - p.y(), c.centroid_world.x() - p.x());
        v.gain_unknown_voxels = informationGain(tree, p, params_.gain_range_m, ray, seen);
        c.viewpoints.push_back(v);
      }
      // Best gain first; among equals the earlier candidate (deterministic).
      std::stable_sort(c.viewpoints.begin(), c.viewpoints.end(),
                       [](const FrontierViewpoint& l, const FrontierViewpoint& r) {
                         return l.gain_unknown_voxels > r.gain_unknown_voxels;
                       });
      if (c.viewpoints.size() > static_cast<std::size_t>(params_.max_viewpoints_per_cluster)) {
        c.viewpoints.resize(static_cast<std::size_t>(params_.max_viewpoints_per_cluster));
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace hero::maps
