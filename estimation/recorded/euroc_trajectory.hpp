#pragma once
// EuRoC CSV trajectories, the format of EuRoC's ground truth
// (`mav0/state_groundtruth_estimate0/data.csv`) and of the estimates many VIO and SLAM systems
// write: a `#` header, then `t[ns], x, y, z, qw, qx, qy, qz` per line (note: w first). Read them
// with readTrajectory (trajectory_file.hpp).
#include <iosfwd>
#include <string_view>
#include <vector>

#include "estimation/stamped_pose.hpp"

namespace hero::estimation {

// The header line EuRoC writes for the eight pose columns.
inline constexpr std::string_view kEurocTrajectoryHeader =
    "#timestamp [ns], p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
    "q_RS_z []";

// Writes the header, then one line per pose: whole nanoseconds (exact, so readTrajectory gives the
// microsecond stamps back) and 9 significant digits for position (m) and quaternion. Stamps under
// 1e11 ns (a clock counting from 0) are read back as seconds unless the reader is told time_unit ns
// (kNanosecondStampThreshold).
void writeEurocTrajectory(std::ostream& out, const std::vector<StampedPose>& trajectory);

}  // namespace hero::estimation
