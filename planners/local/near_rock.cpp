#include "planners/local/near_rock.hpp"

#include <pcl/point_cloud.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "estimation/sensor_checks/lidar_checks.hpp"
#include "planners/local/scan_coherence.hpp"

namespace hero::planners {
namespace {

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("NearRockParams.") + field + " must be " + expected +
                                ", got " + std::to_string(value));
  }
}

}  // namespace

void validate(const NearRockParams& p) {
  require(p.reach_m > 0.0 && p.reach_m <= 5.0, "reach_m", "in (0, 5]", p.reach_m);
  require(p.band_below_m >= 0.0 && p.band_below_m <= 1.0, "band_below_m", "in [0, 1]",
          p.band_below_m);
  require(p.band_above_m > 0.0 && p.band_above_m <= 10.0, "band_above_m", "in (0, 10]",
          p.band_above_m);
  require(p.min_range_m >= 0.0 && p.min_range_m < p.reach_m, "min_range_m", "in [0, reach_m)",
          p.min_range_m);
  require(std::isfinite(p.coherence_tolerance_m) && p.coherence_tolerance_m > 0.0,
          "coherence_tolerance_m", "finite and > 0", p.coherence_tolerance_m);
  require(p.coherence_columns >= 1 && p.coherence_columns <= 16, "coherence_columns", "in [1, 16]",
          p.coherence_columns);
  require(p.min_sector_points >= 1 && p.min_sector_points <= 16, "min_sector_points", "in [1, 16]",
          p.min_sector_points);
}

NearRock::NearRock(const NearRockParams& params) : params_((validate(params), params)) {}

RockAround NearRock::observe(const pcl::PointCloud<estimation::LidarPoint>& cloud,
                             const Eigen::Isometry3d& T_world_sensor,
                             const Eigen::Isometry3d& T_body_sensor, TimeUs stamp_us) {
  const NearRockParams& p = params_;
  RockAround out;
  out.stamp_us = stamp_us;
  out.reach_m = p.reach_m;
  for (Sector& s : sectors_) s.count = 0;
  // Only the rotation is used: a position that is NaN (none known) does not blind it.
  if (!T_world_sensor.linear().allFinite() || !T_body_sensor.matrix().allFinite()) return out;

  const Eigen::Matrix3d R = T_world_sensor.linear();
  const Eigen::Vector3d body_in_sensor = T_body_sensor.inverse().translation();
  const std::size_t size = cloud.points.size();
  const bool organised = cloud.height > 1 && cloud.width > 2 &&
                         static_cast<std::size_t>(cloud.width) * cloud.height == size;
  const double reach2 = p.reach_m * p.reach_m;
  const auto k = static_cast<std::size_t>(p.min_sector_points);
  for (std::size_t i = 0; i < size; ++i) {
    const auto& q = cloud.points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const Eigen::Vector3d q_sensor(q.x, q.y, q.z);
    const double r = q_sensor.norm();
    if (r < p.min_range_m) continue;
    const Eigen::Vector3d d = R * (q_sensor - body_in_sensor);  // from the body origin
    if (d.z() < -p.band_below_m || d.z() > p.band_above_m) continue;
    const double h2 = d.x() * d.x() + d.y() * d.y();
    if (h2 >= reach2 || h2 < 1e-12) continue;
    if (organised && !coherentReturn(cloud, i, r, p.coherence_tolerance_m, p.coherence_columns)) {
      continue;
    }
    const double h = std::sqrt(h2);
    const double azimuth = std::atan2(d.y(), d.x()) + std::numbers::pi;  // [0, 2 pi]
    const int index =
        std::min(kSectors - 1, static_cast<int>(azimuth / (2.0 * std::numbers::pi) * kSectors));
    Sector& s = sectors_[static_cast<std::size_t>(index)];
    // Insertion into the k nearest, sorted.
    const auto n = static_cast<std::size_t>(s.count);
    if (n == k && h >= s.distance_m[k - 1]) continue;
    std::size_t at = n < k ? n : k - 1;
    while (at > 0 && s.distance_m[at - 1] > h) {
      s.distance_m[at] = s.distance_m[at - 1];
      s.kept[at] = s.kept[at - 1];
      --at;
    }
    s.distance_m[at] = h;
    s.kept[at] = d.head<2>();
    if (n < k) s.count = static_cast<int>(n + 1);
  }

  Eigen::Vector2d away = Eigen::Vector2d::Zero();
  for (const Sector& s : sectors_) {
    if (s.count < p.min_sector_points) continue;
    const double distance = s.distance_m[k - 1];
    ++out.sectors;
    out.nearest_m = std::min(out.nearest_m, distance);
    away -= (p.reach_m - distance) * s.kept[k - 1] / distance;
  }
  // Two walls pushing equally leave no direction worth flying.
  if (away.norm() > 1e-6 * p.reach_m) out.away_world = away.normalized();
  return out;
}

}  // namespace hero::planners
