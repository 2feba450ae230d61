#include "estimation/recorded/euroc_trajectory.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

#include "estimation/recorded/text_fields.hpp"

namespace hero::estimation {

void writeEurocTrajectory(std::ostream& out, const std::vector<StampedPose>& trajectory) {
  // Formatted in a local stream so the caller's stream keeps its own precision and flags.
  std::ostringstream line;
  line << std::setprecision(9);
  out << kEurocTrajectoryHeader << '\n';
  for (const StampedPose& pose : trajectory) {
    line.str("");
    line << text_fields::formatNanoseconds(pose.stamp_us) << ',' << pose.p.x() << ',' << pose.p.y()
         << ',' << pose.p.z() << ',' << pose.q.w() << ',' << pose.q.x() << ',' << pose.q.y() << ','
         << pose.q.z() << '\n';
    out << line.str();
  }
}

}  // namespace hero::estimation
