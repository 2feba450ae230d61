#pragma once
// Whether the grown vehicle shape centred at p overlaps one map voxel (internal to maps/collision):
// the one test both the exact unknown-voxel scan and the clearance grid's exact band use, so they
// agree on what "overlap" means. Touching does not count here; the grid's conservative stamps treat
// touching as overlap, so the two never disagree on a sure answer.
#include <Eigen/Core>

namespace hero::maps {

// reach_m: the sphere's radius in x (sphere) or the box's half extents, margin included;
// voxel_half_m: half the voxel edge.
inline bool shapeOverlapsVoxel(const Eigen::Vector3d& p, const Eigen::Vector3d& voxel_centre,
                               double voxel_half_m, const Eigen::Vector3d& reach_m, bool sphere) {
  const Eigen::Array3d d = (p - voxel_centre).cwiseAbs().array();
  if (sphere) {
    return (d - voxel_half_m).cwiseMax(0.0).matrix().squaredNorm() < reach_m.x() * reach_m.x();
  }
  return (d < reach_m.array() + voxel_half_m).all();
}

}  // namespace hero::maps
