#include "maps/occupancy/occupancy_map.hpp"

#include <octomap/OcTree.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "estimation/sensor_checks/lidar_checks.hpp"
#include "maps/occupancy/voxel_key_set.hpp"

namespace hero::maps {
namespace {

void require(bool ok, const std::string& field, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument("OccupancyMapParams." + field + " = " + std::to_string(value) +
                                ": expected " + expected);
  }
}

bool probability(double p) {
  return std::isfinite(p) && p > 0.0 && p < 1.0;
}

PackedKey pack(const octomap::OcTreeKey& k) {
  return packKey(k[0], k[1], k[2]);
}

// Morton (z-order) code of a key: bit b of x, y, z at bits 3b, 3b + 1, 3b + 2, so the 3-bit group
// b is the child index OctoMap takes at depth 15 - b, and sorting by code groups every subtree.
std::uint64_t spreadBits(std::uint32_t v) {
  std::uint64_t x = v & 0xFFFFu;
  x = (x | (x << 16)) & 0x0000FF0000FFull;
  x = (x | (x << 8)) & 0x00F00F00F00Full;
  x = (x | (x << 4)) & 0x0C30C30C30C3ull;
  x = (x | (x << 2)) & 0x249249249249ull;
  return x;
}
std::uint32_t compactBits(std::uint64_t x) {
  x &= 0x249249249249ull;
  x = (x | (x >> 2)) & 0x0C30C30C30C3ull;
  x = (x | (x >> 4)) & 0x00F00F00F00Full;
  x = (x | (x >> 8)) & 0x0000FF0000FFull;
  x = (x | (x >> 16)) & 0xFFFFull;
  return static_cast<std::uint32_t>(x);
}
std::uint64_t morton(PackedKey k) {
  return spreadBits(keyX(k)) | (spreadBits(keyY(k)) << 1) | (spreadBits(keyZ(k)) << 2);
}
octomap::OcTreeKey fromMorton(std::uint64_t m) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(compactBits(m)),
                            static_cast<octomap::key_type>(compactBits(m >> 1)),
                            static_cast<octomap::key_type>(compactBits(m >> 2)));
}
constexpr std::uint64_t kMortonMask = (std::uint64_t{1} << 48) - 1;
constexpr std::uint64_t kHitFlag = std::uint64_t{1} << 63;

// Sorts by the low 48 bits (LSD radix, 8-bit digits); `tmp` is scratch of any size.
void radixSort48(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp) {
  tmp.resize(v.size());
  for (int shift = 0; shift < 48; shift += 8) {
    std::size_t count[257] = {};
    for (std::uint64_t x : v) ++count[((x >> shift) & 0xFFu) + 1];
    for (int i = 0; i < 256; ++i) count[i + 1] += count[i];
    for (std::uint64_t x : v) tmp[count[(x >> shift) & 0xFFu]++] = x;
    v.swap(tmp);
  }
}

void applySensorModel(const OccupancyMapParams& p, octomap::OcTree& tree) {
  tree.setProbHit(p.hit_probability);
  tree.setProbMiss(p.miss_probability);
  tree.setClampingThresMin(p.clamping_min);
  tree.setClampingThresMax(p.clamping_max);
  tree.setOccupancyThres(p.occupancy_threshold);
}

}  // namespace

void validate(const OccupancyMapParams& p) {
  require(std::isfinite(p.resolution_m) && p.resolution_m >= 0.01 && p.resolution_m <= 10.0,
          "resolution_m", "0.01 .. 10 m", p.resolution_m);
  require(std::isfinite(p.min_range_m) && p.min_range_m >= 0.0, "min_range_m", ">= 0 m",
          p.min_range_m);
  require(std::isfinite(p.max_range_m) && p.max_range_m > p.min_range_m && p.max_range_m <= 1000.0,
          "max_range_m", "min_range_m < max_range_m <= 1000 m", p.max_range_m);
  require(probability(p.hit_probability) && p.hit_probability > 0.5, "hit_probability",
          "0.5 < p < 1", p.hit_probability);
  require(probability(p.miss_probability) && p.miss_probability < 0.5, "miss_probability",
          "0 < p < 0.5", p.miss_probability);
  require(probability(p.occupancy_threshold), "occupancy_threshold", "0 < p < 1",
          p.occupancy_threshold);
  require(probability(p.clamping_min) && p.clamping_min < p.occupancy_threshold, "clamping_min",
          "0 < p < occupancy_threshold", p.clamping_min);
  require(probability(p.clamping_max) && p.clamping_max > p.occupancy_threshold, "clamping_max",
          "occupancy_threshold < p < 1", p.clamping_max);
  const double leaf = p.voxel_filter_leaf_m == 0.0 ? p.resolution_m : p.voxel_filter_leaf_m;
  require(std::isfinite(p.voxel_filter_leaf_m) && leaf >= p.resolution_m / 4.0 && leaf <= 10.0,
          "voxel_filter_leaf_m", "0 (the resolution) or resolution_m / 4 .. 10 m",
          p.voxel_filter_leaf_m);
  // PCL's VoxelGrid indexes its cells with 32-bit integers over the cloud's extent (at most a
  // sphere of max_range_m); beyond that it silently skips filtering.
  const double cells_per_axis = 2.0 * p.max_range_m / leaf + 1.0;
  require(cells_per_axis * cells_per_axis * cells_per_axis <
              static_cast<double>(std::numeric_limits<std::int32_t>::max()),
          "voxel_filter_leaf_m", "(2 max_range_m / leaf)^3 < 2^31 (PCL's VoxelGrid index range)",
          leaf);
  require(p.max_points_per_scan >= 1, "max_points_per_scan", ">= 1", p.max_points_per_scan);
  require(std::isfinite(p.no_return_elevation_min_deg) && p.no_return_elevation_min_deg >= -90.0,
          "no_return_elevation_min_deg", "-90 .. no_return_elevation_max_deg",
          p.no_return_elevation_min_deg);
  require(std::isfinite(p.no_return_elevation_max_deg) && p.no_return_elevation_max_deg <= 90.0 &&
              p.no_return_elevation_max_deg >= p.no_return_elevation_min_deg,
          "no_return_elevation_max_deg", "no_return_elevation_min_deg .. 90",
          p.no_return_elevation_max_deg);
}

struct OccupancyMap::Scratch {
  pcl::PointCloud<pcl::PointXYZ>::Ptr hits{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ>::Ptr free_ends{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::PointXYZ> hits_filtered;
  pcl::PointCloud<pcl::PointXYZ> free_ends_filtered;
  pcl::VoxelGrid<pcl::PointXYZ> voxel_grid;
  octomap::KeyRay ray;
  VoxelKeySet free_keys;
  VoxelKeySet occupied_keys;
  std::vector<std::uint64_t> updates;  // Morton code | kHitFlag, sorted
  std::vector<std::uint64_t> sort_tmp;
  // No-return beam directions (sensor frame) for an organised cloud of this layout.
  std::uint32_t directions_width = 0;
  std::uint32_t directions_height = 0;
  std::vector<Eigen::Vector3f> directions;
};

OccupancyMap::OccupancyMap(const OccupancyMapParams& params) : OccupancyMap(params, nullptr) {}

OccupancyMap::OccupancyMap(const OccupancyMapParams& params, std::unique_ptr<octomap::OcTree> tree)
    : params_(params), tree_(std::move(tree)), scratch_(std::make_unique<Scratch>()) {
  if (tree_) params_.resolution_m = tree_->getResolution();
  validate(params_);
  if (!tree_) tree_ = std::make_unique<octomap::OcTree>(params_.resolution_m);
  applySensorModel(params_, *tree_);
}

OccupancyMap OccupancyMap::load(const std::string& path, OccupancyMapParams params) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open OctoMap file '" + path + "'");
  auto tree = std::make_unique<octomap::OcTree>(params.resolution_m);
  if (!tree->readBinary(in)) {
    throw std::runtime_error("'" + path + "' is not a binary OctoMap (.bt) file");
  }
  return OccupancyMap(params, std::move(tree));
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

ScanInsertStats OccupancyMap::insertScan(const pcl::PointCloud<estimation::LidarPoint>& cloud,
                                         const Eigen::Isometry3d& T_world_sensor) {
  if (!T_world_sensor.matrix().allFinite()) {
    throw std::invalid_argument("OccupancyMap::insertScan: T_world_sensor is not finite");
  }
  const bool organised = cloud.height > 1 && cloud.width * cloud.height == cloud.size();
  if (params_.clear_no_return_rays && !organised) {
    throw std::invalid_argument(
        "OccupancyMap::insertScan: clear_no_return_rays needs an organised cloud (height = rings, "
        "width = columns)");
  }
  Scratch& s = *scratch_;
  ScanInsertStats stats;
  stats.points_in = cloud.size();

  // 1. Valid returns to the world frame; beyond max range a return only clears to max range.
  const Eigen::Matrix3f R = T_world_sensor.linear().cast<float>();
  const Eigen::Vector3f origin = T_world_sensor.translation().cast<float>();
  const float min_range = static_cast<float>(params_.min_range_m);
  const float max_range = static_cast<float>(params_.max_range_m);
  s.hits->clear();
  s.free_ends->clear();
  if (params_.clear_no_return_rays &&
      (s.directions_width != cloud.width || s.directions_height != cloud.height)) {
    s.directions.resize(cloud.size());
    const double el0 = params_.no_return_elevation_min_deg * std::numbers::pi / 180.0;
    const double el1 = params_.no_return_elevation_max_deg * std::numbers::pi / 180.0;
    for (std::uint32_t row = 0; row < cloud.height; ++row) {
      const double el = el0 + (el1 - el0) * row / (cloud.height - 1);
      for (std::uint32_t col = 0; col < cloud.width; ++col) {
        const double az = 2.0 * std::numbers::pi * col / cloud.width;
        s.directions[row * cloud.width + col] =
            Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el))
                .cast<float>();
      }
    }
    s.directions_width = cloud.width;
    s.directions_height = cloud.height;
  }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    const Eigen::Vector3f p_sensor(p.x, p.y, p.z);
    if (!p_sensor.allFinite()) {
      if (params_.clear_no_return_rays) {
        const Eigen::Vector3f end = origin + R * (s.directions[i] * max_range);
        s.free_ends->push_back(pcl::PointXYZ(end.x(), end.y(), end.z()));
        ++stats.points_no_return;
      }
      continue;
    }
    const float range = p_sensor.norm();
    if (range < min_range) continue;
    ++stats.points_valid;
    if (range > max_range) {
      const Eigen::Vector3f end = origin + R * (p_sensor * (max_range / range));
      s.free_ends->push_back(pcl::PointXYZ(end.x(), end.y(), end.z()));
    } else {
      const Eigen::Vector3f end = origin + R * p_sensor;
      s.hits->push_back(pcl::PointXYZ(end.x(), end.y(), end.z()));
    }
  }

  // 2. One point per filter cell (the cell's centroid), so each hit voxel costs one ray.
  const float leaf = static_cast<float>(
      params_.voxel_filter_leaf_m == 0.0 ? params_.resolution_m : params_.voxel_filter_leaf_m);
  s.voxel_grid.setLeafSize(leaf, leaf, leaf);
  const auto filter = [&](const pcl::PointCloud<pcl::PointXYZ>::Ptr& in,
                          pcl::PointCloud<pcl::PointXYZ>& out) {
    out.clear();
    if (in->empty()) return;
    s.voxel_grid.setInputCloud(in);
    s.voxel_grid.filter(out);
  };
  filter(s.hits, s.hits_filtered);
  filter(s.free_ends, s.free_ends_filtered);
  const std::size_t n_hits = s.hits_filtered.size();
  const std::size_t total = n_hits + s.free_ends_filtered.size();
  stats.points_after_filter = total;

  // 3. Rays, evenly thinned to the cap; crossed voxels and hit voxels collected once each.
  const std::size_t cap = static_cast<std::size_t>(params_.max_points_per_scan);
  const std::size_t rays = std::min(total, cap);
  s.free_keys.clear();
  s.occupied_keys.clear();
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  octomap::OcTreeKey origin_key;
  const bool origin_in_map = tree_->coordToKeyChecked(o, origin_key);
  for (std::size_t r = 0; r < rays && origin_in_map; ++r) {
    const std::size_t i = total <= cap ? r : r * total / cap;
    const bool hit = i < n_hits;
    const pcl::PointXYZ& e = hit ? s.hits_filtered.points[i] : s.free_ends_filtered[i - n_hits];
    const octomap::point3d end(e.x, e.y, e.z);
    if (!tree_->computeRayKeys(o, end, s.ray)) continue;  // leaves the octree's key range
    ++stats.points_inserted;
    for (const octomap::OcTreeKey& k : s.ray) s.free_keys.insert(pack(k));
    octomap::OcTreeKey end_key;
    if (!tree_->coordToKeyChecked(end, end_key)) continue;
    if (hit) {
      s.occupied_keys.insert(pack(end_key));
    } else {
      s.free_keys.insert(pack(end_key));
    }
  }

  // 4. Update the tree: hits win over crossings within one scan (OctoMap's rule).
  std::uint32_t lo[3] = {0xFFFFu, 0xFFFFu, 0xFFFFu}, hi[3] = {0, 0, 0};
  const auto extend = [&](PackedKey k) {
    const std::uint32_t c[3] = {keyX(k), keyY(k), keyZ(k)};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  };
  s.updates.clear();
  for (PackedKey k : s.free_keys.keys()) {
    if (s.occupied_keys.contains(k)) continue;
    s.updates.push_back(morton(k));
    ++stats.free_voxels_updated;
    extend(k);
  }
  for (PackedKey k : s.occupied_keys.keys()) {
    s.updates.push_back(morton(k) | kHitFlag);
    ++stats.occupied_voxels_updated;
    extend(k);
  }
  applyUpdates(s.updates, s.sort_tmp);
  if (stats.free_voxels_updated + stats.occupied_voxels_updated > 0) {
    const double half = 0.5 * params_.resolution_m;
    const octomap::point3d a = tree_->keyToCoord(octomap::OcTreeKey(
        static_cast<octomap::key_type>(lo[0]), static_cast<octomap::key_type>(lo[1]),
        static_cast<octomap::key_type>(lo[2])));
    const octomap::point3d b = tree_->keyToCoord(octomap::OcTreeKey(
        static_cast<octomap::key_type>(hi[0]), static_cast<octomap::key_type>(hi[1]),
        static_cast<octomap::key_type>(hi[2])));
    stats.updated_box_world =
        Eigen::AlignedBox3d(Eigen::Vector3d(a.x() - half, a.y() - half, a.z() - half),
                            Eigen::Vector3d(b.x() + half, b.y() + half, b.z() + half));
  }
  return stats;
}

// OctoMap's updateNode, for a whole scan at once: the updates in z-order, each descending only
// from the deepest node it shares with the previous one, and every inner node left behind
// refreshed (maximum of its children) and pruned once, bottom-up, instead of on every update's
// way back up. Same leaves and same inner values as updateNode(key, hit, lazy_eval = false) per
// key (tested): a voxel already clamped in the update's direction is left as it is, a pruned leaf
// on the way is expanded, a missing child is created.
void OccupancyMap::applyUpdates(std::vector<std::uint64_t>& updates,
                                std::vector<std::uint64_t>& sort_tmp) {
  if (updates.empty()) return;
  radixSort48(updates, sort_tmp);
  octomap::OcTree& t = *tree_;
  constexpr int kDepth = 16;
  std::size_t first = 0;
  if (t.getRoot() == nullptr) {
    // OctoMap creates the root itself (a protected member); the first update does it.
    t.updateNode(fromMorton(updates[0] & kMortonMask), (updates[0] & kHitFlag) != 0, false);
    first = 1;
  }
  const float hit_log = t.getProbHitLog();
  const float miss_log = t.getProbMissLog();
  const float clamp_min = t.getClampingThresMinLog();
  const float clamp_max = t.getClampingThresMaxLog();
  octomap::OcTreeNode* path[kDepth + 1];
  path[0] = t.getRoot();
  int path_depth = 0;  // path[0 .. path_depth] is the previous update's path
  const auto refresh = [&](octomap::OcTreeNode* node) {
    if (!t.pruneNode(node)) node->updateOccupancyChildren();
  };
  std::uint64_t previous = 0;
  for (std::size_t u = first; u < updates.size(); ++u) {
    const std::uint64_t code = updates[u] & kMortonMask;
    const bool hit = (updates[u] & kHitFlag) != 0;
    // Deepest node shared with the previous update: the depth above their highest differing
    // 3-bit group.
    int shared = 0;
    if (u > first) {
      const std::uint64_t diff = code ^ previous;
      const int top_group = (63 - __builtin_clzll(diff)) / 3;
      shared = kDepth - 1 - top_group;
    }
    previous = code;
    const int keep = std::min(shared, path_depth);
    for (int d = path_depth - 1; d > keep; --d) refresh(path[d]);
    // Children of path[keep] may have been pruned away above only if keep < shared; path[keep]
    // itself is an ancestor of this key and still exists.
    int d = keep;
    octomap::OcTreeNode* node = path[d];
    bool just_created = false;
    const float update = hit ? hit_log : miss_log;
    bool unchanged = false;
    while (d < kDepth) {
      const unsigned child = static_cast<unsigned>((code >> (3 * (kDepth - 1 - d))) & 7u);
      if (!t.nodeChildExists(node, child)) {
        if (!t.nodeHasChildren(node) && !just_created) {
          // A pruned leaf: nothing changes when it is already clamped this way.
          const float l = node->getLogOdds();
          if ((update >= 0.0F && l >= clamp_max) || (update <= 0.0F && l <= clamp_min)) {
            unchanged = true;
            break;
          }
          t.expandNode(node);
          just_created = false;
        } else {
          t.createNodeChild(node, child);
          just_created = true;
        }
      } else {
        just_created = false;
      }
      node = t.getNodeChild(node, child);
      path[++d] = node;
    }
    path_depth = d;
    if (!unchanged) t.updateNodeLogOdds(node, update);
  }
  for (int d = path_depth - 1; d >= 0; --d) refresh(path[d]);
}

void OccupancyMap::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write OctoMap file '" + path + "'");
  if (!tree_->writeBinaryConst(out) || !out.flush()) {
    throw std::runtime_error("writing OctoMap file '" + path + "' failed");
  }
}

std::unique_ptr<octomap::OcTree> OccupancyMap::snapshot() const {
  return std::make_unique<octomap::OcTree>(*tree_);
}

VoxelState OccupancyMap::state(const Eigen::Vector3d& p_world) const {
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(p_world.x(), p_world.y(), p_world.z(), key)) {
    return VoxelState::Unknown;
  }
  const octomap::OcTreeNode* node = tree_->search(key);
  if (node == nullptr) return VoxelState::Unknown;
  return tree_->isNodeOccupied(node) ? VoxelState::Occupied : VoxelState::Free;
}

MapCounts OccupancyMap::counts() const {
  MapCounts c;
  const unsigned depth = tree_->getTreeDepth();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    const std::size_t voxels = std::size_t{1} << (3 * (depth - it.getDepth()));
    if (tree_->isNodeOccupied(*it)) {
      ++c.occupied_leaves;
      c.occupied_voxels += voxels;
    } else {
      ++c.free_leaves;
      c.free_voxels += voxels;
    }
  }
  return c;
}

}  // namespace hero::maps
