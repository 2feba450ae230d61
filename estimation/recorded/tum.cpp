#include "estimation/recorded/tum.hpp"

#include <fstream>
#include <iomanip>
#include <istream>
#include <ostream>
#include <sstream>

#include "estimation/recorded/recorded_data_error.hpp"
#include "estimation/recorded/text_fields.hpp"
#include "estimation/recorded/trajectory_file.hpp"

namespace hero::estimation {

std::vector<StampedPose> readTum(std::istream& in, const std::string& source_name) {
  return readTrajectory(in, source_name, TrajectoryReadOptions{TrajectoryFormat::Tum, std::nullopt})
      .poses;
}

std::vector<StampedPose> readTumFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw RecordedDataError(path, "cannot open for reading, expected a readable TUM trajectory");
  }
  return readTum(in, path);
}

void writeTum(std::ostream& out, const std::vector<StampedPose>& trajectory, TimeUnit time_unit) {
  // Formatted in a local stream so the caller's stream keeps its own precision and flags.
  std::ostringstream line;
  line << std::setprecision(9);
  for (const StampedPose& pose : trajectory) {
    line.str("");
    line << (time_unit == TimeUnit::Seconds ? text_fields::formatSeconds(pose.stamp_us)
                                            : text_fields::formatNanoseconds(pose.stamp_us))
         << ' ' << pose.p.x() << ' ' << pose.p.y() << ' ' << pose.p.z() << ' ' << pose.q.x() << ' '
         << pose.q.y() << ' ' << pose.q.z() << ' ' << pose.q.w() << '\n';
    out << line.str();
  }
}

}  // namespace hero::estimation
