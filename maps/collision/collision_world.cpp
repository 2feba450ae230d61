#include "maps/collision/collision_world.hpp"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "maps/collision/clearance_grid.hpp"
#include "maps/collision/voxel_overlap.hpp"

namespace hero::maps {

// FCL's view of the snapshot and of the grown vehicle shape, made once per world.
struct FclModel {
  std::shared_ptr<fcl::OcTree<double>> tree;
  std::shared_ptr<fcl::CollisionGeometry<double>> shape;
};

namespace {

constexpr int kKeyOffset = 32768;  // octomap key of voxel index 0

void requireFinitePositive(double v, const std::string& field) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument("CollisionWorldParams." + field + " must be finite and > 0, got " +
                                std::to_string(v));
  }
}

void requireFiniteNonNegative(double v, const std::string& field) {
  if (!std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument("CollisionWorldParams." + field + " must be finite and >= 0, got " +
                                std::to_string(v));
  }
}

void requireResolution(double resolution_m) {
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw std::invalid_argument("CollisionWorld: resolution_m must be finite and > 0, got " +
                                std::to_string(resolution_m));
  }
}

}  // namespace

void validate(const CollisionWorldParams& params) {
  if (params.vehicle.kind == VehicleShape::Kind::Sphere) {
    requireFinitePositive(params.vehicle.radius_m, "vehicle.radius_m");
  } else {
    for (int a = 0; a < 3; ++a) {
      requireFinitePositive(params.vehicle.half_extents_m[a],
                            "vehicle.half_extents_m[" + std::to_string(a) + "]");
    }
  }
  requireFiniteNonNegative(params.margin_m, "margin_m");
  requireFiniteNonNegative(params.free_bubble_radius_m, "free_bubble_radius_m");
  if (params.free_bubble_center_m && !params.free_bubble_center_m->allFinite()) {
    throw std::invalid_argument("CollisionWorldParams.free_bubble_center_m must be finite");
  }
  if (params.bounds_m) {
    const AlignedBox& b = *params.bounds_m;
    if (!b.min_m.allFinite() || !b.max_m.allFinite() ||
        (b.min_m.array() >= b.max_m.array()).any()) {
      throw std::invalid_argument(
          "CollisionWorldParams.bounds_m must be finite with min_m < max_m on every axis");
    }
  }
}

CollisionWorld::CollisionWorld(std::shared_ptr<const octomap::OcTree> snapshot,
                               const CollisionWorldParams& params)
    : params_(params), tree_(std::move(snapshot)) {
  if (!tree_) throw std::invalid_argument("CollisionWorld: the map snapshot is null");
  validate(params_);
  resolution_m_ = tree_->getResolution();
  if (params_.bounds_m) {
    bounds_ = *params_.bounds_m;
  } else {
    if (tree_->size() == 0) {
      throw std::invalid_argument(
          "CollisionWorld: the map snapshot is empty; give CollisionWorldParams.bounds_m");
    }
    double x0, y0, z0, x1, y1, z1;
    tree_->getMetricMin(x0, y0, z0);
    tree_->getMetricMax(x1, y1, z1);
    bounds_.min_m = Eigen::Vector3d(x0, y0, z0);
    bounds_.max_m = Eigen::Vector3d(x1, y1, z1);
  }

  fcl_ = std::make_unique<FclModel>();
  fcl_->tree = std::make_shared<fcl::OcTree<double>>(tree_);
  if (params_.vehicle.kind == VehicleShape::Kind::Sphere) {
    const double r = params_.vehicle.radius_m + params_.margin_m;
    reach_m_ = Eigen::Vector3d::Constant(r);
    fcl_->shape = std::make_shared<fcl::Sphere<double>>(r);
  } else {
    reach_m_ = params_.vehicle.half_extents_m.array() + params_.margin_m;
    fcl_->shape = std::make_shared<fcl::Box<double>>(2.0 * reach_m_);
  }
  fcl_->tree->computeLocalAABB();
  fcl_->shape->computeLocalAABB();

  if (params_.use_clearance_grid) {
    grid_ = std::make_unique<ClearanceGrid>(*tree_, params_, bounds_, reach_m_);
    stats_.grid_bricks = grid_->bricks();
    stats_.grid_bytes = grid_->bytes();
    stats_.mixed_bricks = grid_->mixedBricks();
  }
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::inBounds(const Eigen::Vector3d& p) const {
  return (p.array() >= bounds_.min_m.array()).all() && (p.array() <= bounds_.max_m.array()).all();
}

bool CollisionWorld::unknownOverlap(const Eigen::Vector3d& p) const {
  if (!params_.unknown_is_occupied) return false;
  const double inv = 1.0 / resolution_m_;
  const double half = 0.5 * resolution_m_;
  const bool sphere = params_.vehicle.kind == VehicleShape::Kind::Sphere;
  const bool bubble = params_.free_bubble_center_m.has_value();
  const double bubble_r2 = params_.free_bubble_radius_m * params_.free_bubble_radius_m;
  Eigen::Vector3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<int>(std::floor((p[a] - reach_m_[a]) * inv));
    hi[a] = static_cast<int>(std::floor((p[a] + reach_m_[a]) * inv));
  }
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3d c = (Eigen::Vector3d(x, y, z).array() + 0.5) * resolution_m_;
        if (!shapeOverlapsVoxel(p, c, half, reach_m_, sphere)) continue;
        const Eigen::Vector3i key = Eigen::Vector3i(x, y, z).array() + kKeyOffset;
        const bool in_tree = (key.array() >= 0).all() && (key.array() <= 65535).all();
        if (in_tree &&
            tree_->search(octomap::OcTreeKey(static_cast<octomap::key_type>(key.x()),
                                             static_cast<octomap::key_type>(key.y()),
                                             static_cast<octomap::key_type>(key.z()))) != nullptr) {
          continue;  // known: FCL judges it
        }
        if (bubble && (c - *params_.free_bubble_center_m).squaredNorm() <= bubble_r2) continue;
        return true;
      }
    }
  }
  return false;
}

bool CollisionWorld::stateFreeExact(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || !inBounds(p)) return false;
  if (unknownOverlap(p)) return false;
  fcl::CollisionRequest<double> request(1, false);
  fcl::CollisionResult<double> result;
  fcl::Transform3d tf_shape = fcl::Transform3d::Identity();
  tf_shape.translation() = p;
  fcl::collide(fcl_->shape.get(), tf_shape, fcl_->tree.get(), fcl::Transform3d::Identity(), request,
               result);
  return !result.isCollision();
}

bool CollisionWorld::stateFree(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || !inBounds(p)) return false;
  if (grid_) {
    ClearanceGrid::Answer answer = grid_->classify(p);
    if (answer == ClearanceGrid::Answer::Unsure) answer = grid_->resolve(p);
    if (answer != ClearanceGrid::Answer::Unsure) return answer == ClearanceGrid::Answer::Free;
  }
  return stateFreeExact(p);
}

bool CollisionWorld::motionFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double resolution_m) const {
  requireResolution(resolution_m);
  if (!a.allFinite() || !b.allFinite()) return false;
  const Eigen::Vector3d d = b - a;
  const int steps = static_cast<int>(std::ceil(d.norm() / resolution_m));
  if (!stateFree(a) || !stateFree(b)) return false;
  for (int i = 1; i < steps; ++i) {
    if (!stateFree(a + d * (static_cast<double>(i) / steps))) return false;
  }
  return true;
}

std::optional<std::size_t> CollisionWorld::firstInvalidSegment(
    std::span<const Eigen::Vector3d> path, std::size_t from_index, double resolution_m) const {
  requireResolution(resolution_m);
  for (std::size_t i = from_index; i + 1 < path.size(); ++i) {
    if (!motionFree(path[i], path[i + 1], resolution_m)) return i;
  }
  return std::nullopt;
}

}  // namespace hero::maps
