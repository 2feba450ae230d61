#pragma once
// Reading the trajectory files odometry algorithms and ground-truth systems write: TUM and EuRoC
// CSV, with stamps in seconds or nanoseconds, each detected unless the caller says which. The
// poses come out on the microsecond time base, strictly increasing, so replay and evaluation can
// use them as they are.
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "estimation/recorded/trajectory_format.hpp"
#include "estimation/stamped_pose.hpp"

namespace hero::estimation {

// What to assume about a file; nullopt means detect it:
// - format: EuRoC CSV when the first data line holds a comma, or when a `#` line before it names
//   the EuRoC columns (`p_RS_R_x`); TUM otherwise.
// - time_unit: nanoseconds when the first data line's stamp has |t| >= kNanosecondStampThreshold,
//   seconds otherwise. Decided once per file; a later stamp on the other side of the threshold is
//   an error naming its line (a file mixing units, or one stamp missing its digits). Nanosecond
//   stamps that start near zero (a simulator clock) fall under the threshold: say time_unit ns for
//   them.
struct TrajectoryReadOptions {
  std::optional<TrajectoryFormat> format;
  std::optional<TimeUnit> time_unit;
};

// 1e11: as seconds the year 5138, as nanoseconds 100 s after 1970. No recording has stamps in
// seconds above it and no real clock has nanosecond stamps below it, except one counting from 0.
inline constexpr double kNanosecondStampThreshold = 1e11;

// How many duplicate line numbers TrajectoryFile lists (the count covers all of them).
inline constexpr std::size_t kListedDuplicateLines = 5;

// What a trajectory file held.
struct TrajectoryFile {
  std::vector<StampedPose> poses;                   // stamp_us strictly increasing
  TrajectoryFormat format = TrajectoryFormat::Tum;  // as given or detected (TUM for an empty file)
  TimeUnit time_unit = TimeUnit::Seconds;           // as given or detected (s for an empty file)
  // Lines whose stamp, in microseconds, equals the previous kept line's: dropped, the first kept.
  std::size_t duplicates_dropped = 0;
  std::vector<std::size_t> duplicate_lines;  // the first kListedDuplicateLines of them, from 1
};

// Reads every pose of `in`; `source_name` is the name used in error messages. Blank and `#` lines
// are skipped. TUM lines have exactly 8 blank-separated columns `t x y z qx qy qz qw`; EuRoC CSV
// lines at least 8 comma-separated ones `t, x, y, z, qw, qx, qy, qz` (blanks around commas are
// allowed; the columns of a ground-truth file beyond the 8th, velocity and biases, are ignored).
// Quaternions within 1e-2 of unit norm are normalised. Seconds round to the nearest microsecond;
// whole nanoseconds convert exactly (truncated to the microsecond).
// Throws RecordedDataError (`source:line: what is wrong, what was expected`) on a wrong column
// count, a non-numeric or non-finite field, a zero or far-from-unit quaternion, a stamp out of the
// range of the time base or on the wrong side of the unit threshold, or a stamp that goes back.
TrajectoryFile readTrajectory(std::istream& in, const std::string& source_name,
                              const TrajectoryReadOptions& options = {});

// readTrajectory on the file at `path`; throws RecordedDataError naming the path when it cannot be
// read.
TrajectoryFile readTrajectoryFile(const std::string& path,
                                  const TrajectoryReadOptions& options = {});

// A one-line note on the dropped duplicates for a log or a summary, "" when there were none:
// `SOURCE: dropped 3 lines repeating the previous line's timestamp (lines 5, 9, 12), kept the
// first of each`.
std::string duplicatesNote(const TrajectoryFile& file, const std::string& source_name);

}  // namespace hero::estimation
