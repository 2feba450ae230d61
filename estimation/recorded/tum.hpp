#pragma once
// TUM trajectory files (`t x y z qx qy qz qw` per line, `#` comments): the exchange format of
// the odometry recordings and ground truths that `hero replay` and the trajectory evaluation read.
// readTrajectory (trajectory_file.hpp) reads them too, and EuRoC CSV, and says what it detected.
#include <iosfwd>
#include <string>
#include <vector>

#include "estimation/recorded/trajectory_format.hpp"
#include "estimation/stamped_pose.hpp"

namespace hero::estimation {

// readTrajectory(in, source_name) with the format fixed to TUM and the time unit detected (seconds,
// or whole nanoseconds when the first stamp is >= 1e11), returning the poses: sorted, strictly
// increasing stamps; a line repeating the previous stamp is dropped. Throws RecordedDataError
// (`source:line: ...`) on a bad line or a stamp that goes back.
std::vector<StampedPose> readTum(std::istream& in, const std::string& source_name);

// readTum on the file at `path`; throws RecordedDataError naming the path when it cannot be read.
std::vector<StampedPose> readTumFile(const std::string& path);

// Writes one line per pose: the stamp exact to the microsecond (seconds with 6 decimals, or whole
// nanoseconds), so readTum gives the stamps back, and 9 significant digits for position (m) and
// quaternion. Nanosecond stamps under 1e11 (a clock counting from 0) are read back as seconds
// unless the reader is told time_unit ns (kNanosecondStampThreshold).
void writeTum(std::ostream& out, const std::vector<StampedPose>& trajectory,
              TimeUnit time_unit = TimeUnit::Seconds);

}  // namespace hero::estimation
