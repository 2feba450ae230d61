#pragma once
// Whether a near LiDAR return is a surface or airborne dust: dust returns are independent per
// beam, while a wall changes its range by millimetres from one column to the next. Shared by the
// corridor estimate and NearRock.
#include <cstddef>

namespace pcl {
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace hero::estimation {
struct LidarPoint;
}  // namespace hero::estimation

namespace hero::planners {

// True when the `columns` columns on each side of point i in its ring (the cloud organised as
// width = columns, height = rings, point ring * width + column; the ring wraps around) return
// within tolerance_m of range_m, point i's own range: a run of 2 columns + 1 beams. At dust
// density 1 about 0.09 of a beam's neighbours agree by chance (tolerance 0.12 m), so a run of five
// survives ~6e-5 of the time. The caller checks that the cloud is organised.
bool coherentReturn(const pcl::PointCloud<estimation::LidarPoint>& cloud, std::size_t i,
                    double range_m, double tolerance_m, int columns);

}  // namespace hero::planners
