#include "planners/local/scan_coherence.hpp"

#include <pcl/point_cloud.h>

#include <cmath>

#include "estimation/sensor_checks/lidar_checks.hpp"

namespace hero::planners {

bool coherentReturn(const pcl::PointCloud<estimation::LidarPoint>& cloud, std::size_t i,
                    double range_m, double tolerance_m, int columns) {
  const std::size_t width = cloud.width;
  const std::size_t column = i % width;
  const std::size_t row_start = i - column;
  const auto agrees = [&](std::size_t j) {
    const auto& n = cloud.points[j];
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
    const double r = std::sqrt(static_cast<double>(n.x) * n.x + static_cast<double>(n.y) * n.y +
                               static_cast<double>(n.z) * n.z);
    return std::abs(r - range_m) <= tolerance_m;
  };
  for (std::size_t j = 1; j <= static_cast<std::size_t>(columns); ++j) {
    if (!agrees(row_start + (column + width - j % width) % width) ||
        !agrees(row_start + (column + j) % width)) {
      return false;
    }
  }
  return true;
}

}  // namespace hero::planners
