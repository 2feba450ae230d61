// The one translation unit of runtime/ that sees PCL: a lidar_scan_t as an organised cloud.
#include <pcl/point_cloud.h>

#include <cmath>
#include <limits>

#include "estimation/sensor_checks/lidar_checks.hpp"
#include "runtime/bus_messages.hpp"

namespace hero::runtime {

void toCloud(const hero_lcm::lidar_scan_t& scan, pcl::PointCloud<estimation::LidarPoint>& out) {
  checkedBodyToSensor(scan);
  const auto columns = static_cast<std::size_t>(scan.columns);
  const auto rings = static_cast<std::size_t>(scan.rings);
  out.resize(rings * columns);
  out.width = static_cast<std::uint32_t>(columns);
  out.height = static_cast<std::uint32_t>(rings);
  out.is_dense = false;
  out.header.stamp = static_cast<std::uint64_t>(scan.utime);
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t column = 0; column < columns; ++column) {
    const double azimuth = static_cast<double>(scan.azimuth_start_rad) +
                           static_cast<double>(scan.azimuth_step_rad) * static_cast<double>(column);
    const double cos_azimuth = std::cos(azimuth), sin_azimuth = std::sin(azimuth);
    for (std::size_t ring = 0; ring < rings; ++ring) {
      const std::size_t i = ring * columns + column;
      estimation::LidarPoint& p = out.points[i];
      p.ring = static_cast<std::uint16_t>(ring);
      p.intensity = 0.0F;
      const float range_m = scan.range_m[i];
      if (!std::isfinite(range_m) || range_m <= 0.0F) {
        p.x = p.y = p.z = kNaN;
        continue;
      }
      const double elevation = scan.elevation_rad[ring];
      const double horizontal_m = range_m * std::cos(elevation);
      p.x = static_cast<float>(horizontal_m * cos_azimuth);
      p.y = static_cast<float>(horizontal_m * sin_azimuth);
      p.z = static_cast<float>(range_m * std::sin(elevation));
    }
  }
}

}  // namespace hero::runtime
