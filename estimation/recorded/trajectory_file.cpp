#include "estimation/recorded/trajectory_file.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>
#include <string_view>

#include "estimation/recorded/recorded_data_error.hpp"
#include "estimation/recorded/text_fields.hpp"

namespace hero::estimation {

namespace {

constexpr std::size_t kPoseColumns = 8;
// Writers print quaternions to a few digits; beyond this the file holds something else.
constexpr double kUnitNormTolerance = 1e-2;

// How one format lays a pose out on a line: the rest of the reader is the same for all formats.
struct Layout {
  char separator;  // '\0': runs of blanks
  bool extra_columns_allowed;
  std::array<const char*, kPoseColumns> names;  // as the format's header names them, for messages
  std::array<std::size_t, 4> q_wxyz;            // the columns of qw, qx, qy, qz
  const char* quaternion;                       // the quaternion's columns, for messages
  const char* expected_columns;
};

constexpr Layout kTumLayout{
    '\0',         false,         {"t", "x", "y", "z", "qx", "qy", "qz", "qw"},
    {7, 4, 5, 6}, "qx qy qz qw", "8 columns (t x y z qx qy qz qw)"};

constexpr Layout kEurocLayout{
    ',',
    true,
    {"timestamp", "p_RS_R_x", "p_RS_R_y", "p_RS_R_z", "q_RS_w", "q_RS_x", "q_RS_y", "q_RS_z"},
    {4, 5, 6, 7},
    "q_RS_w q_RS_x q_RS_y q_RS_z",
    "at least 8 comma-separated columns (#timestamp [ns], p_RS_R_x, p_RS_R_y, p_RS_R_z, q_RS_w, "
    "q_RS_x, q_RS_y, q_RS_z)"};

// The name of a EuRoC position column: no TUM header has it.
constexpr std::string_view kEurocHeaderMark = "p_RS_R_x";

const Layout& layoutOf(TrajectoryFormat format) {
  return format == TrajectoryFormat::EurocCsv ? kEurocLayout : kTumLayout;
}

TimeUnit unitByMagnitude(double t) {
  return std::abs(t) >= kNanosecondStampThreshold ? TimeUnit::Nanoseconds : TimeUnit::Seconds;
}

std::string_view unitWord(TimeUnit unit) {
  return unit == TimeUnit::Seconds ? "seconds" : "nanoseconds";
}

// One read in progress: what has been decided about the file so far and the last kept stamp.
class Reader {
 public:
  Reader(const std::string& source, const TrajectoryReadOptions& options)
      : source_(source), options_(options) {}

  void comment(std::string_view content) {
    if (content.find(kEurocHeaderMark) != std::string_view::npos) header_names_euroc_ = true;
  }

  void dataLine(std::string_view content, const text_fields::LineRef& where) {
    if (!format_decided_) decideFormat(content);
    const Layout& layout = layoutOf(file_.format);
    const auto fields = layout.separator == '\0' ? text_fields::splitBlanks(content)
                                                 : text_fields::splitOn(content, layout.separator);
    requireColumnCount(layout, fields.size(), content, where);
    double v[kPoseColumns];
    for (std::size_t i = 0; i < kPoseColumns; ++i) {
      v[i] = text_fields::parseFinite(fields[i], where, layout.names[i]);
    }
    const Eigen::Quaterniond q = unitQuaternion(layout, v, where);
    const TimeUnit unit = stampUnit(v[0], fields[0], layout, where);
    const TimeUs stamp_us = text_fields::parseStampUs(fields[0], unit, where, layout.names[0]);
    if (!file_.poses.empty()) {
      const TimeUs previous_us = file_.poses.back().stamp_us;
      if (stamp_us == previous_us) {
        ++file_.duplicates_dropped;
        if (file_.duplicate_lines.size() < kListedDuplicateLines) {
          file_.duplicate_lines.push_back(where.line);
        }
        return;
      }
      text_fields::requireIncreasing(previous_us, stamp_us, where);
    }
    file_.poses.push_back(StampedPose{stamp_us, Eigen::Vector3d(v[1], v[2], v[3]), q});
  }

  TrajectoryFile finish() {
    if (!format_decided_) {
      file_.format = options_.format.value_or(header_names_euroc_ ? TrajectoryFormat::EurocCsv
                                                                  : TrajectoryFormat::Tum);
    }
    if (!unit_decided_) file_.time_unit = options_.time_unit.value_or(TimeUnit::Seconds);
    return std::move(file_);
  }

 private:
  void decideFormat(std::string_view first_data_line) {
    const bool has_comma = first_data_line.find(',') != std::string_view::npos;
    file_.format = options_.format.value_or(
        header_names_euroc_ || has_comma ? TrajectoryFormat::EurocCsv : TrajectoryFormat::Tum);
    format_decided_ = true;
  }

  void requireColumnCount(const Layout& layout, std::size_t columns, std::string_view content,
                          const text_fields::LineRef& where) const {
    if (columns == kPoseColumns || (layout.extra_columns_allowed && columns > kPoseColumns)) {
      return;
    }
    std::string problem =
        std::string("expected ") + layout.expected_columns + ", got " + std::to_string(columns);
    if (file_.format == TrajectoryFormat::Tum && content.find(',') != std::string_view::npos) {
      problem += " (the line is comma-separated: a EuRoC CSV? read it as format euroc_csv)";
    }
    throw RecordedDataError(source_, where.line, problem);
  }

  Eigen::Quaterniond unitQuaternion(const Layout& layout, const double (&v)[kPoseColumns],
                                    const text_fields::LineRef& where) const {
    Eigen::Quaterniond q(v[layout.q_wxyz[0]], v[layout.q_wxyz[1]], v[layout.q_wxyz[2]],
                         v[layout.q_wxyz[3]]);
    const double norm = q.norm();
    if (norm == 0.0) {
      throw RecordedDataError(
          source_, where.line,
          std::string("quaternion is zero, expected a unit quaternion ") + layout.quaternion);
    }
    if (std::abs(norm - 1.0) > kUnitNormTolerance) {
      std::ostringstream problem;
      problem << "quaternion norm is " << norm << ", expected a unit quaternion (norm within "
              << kUnitNormTolerance << " of 1)";
      throw RecordedDataError(source_, where.line, problem.str());
    }
    q.normalize();
    return q;
  }

  // The unit of this line's stamp `t` (written `text`): the one given, or the one the first data
  // line's magnitude decided, which every later line must share.
  TimeUnit stampUnit(double t, std::string_view text, const Layout& layout,
                     const text_fields::LineRef& where) {
    if (!unit_decided_) {
      file_.time_unit = options_.time_unit.value_or(unitByMagnitude(t));
      unit_line_ = options_.time_unit ? 0 : where.line;
      unit_decided_ = true;
      return file_.time_unit;
    }
    if (unit_line_ != 0 && unitByMagnitude(t) != file_.time_unit) {
      throw RecordedDataError(
          source_, where.line,
          "column " + std::string(layout.names[0]) + " is '" + std::string(text) + "', " +
              std::string(unitWord(unitByMagnitude(t))) + " by its magnitude, but line " +
              std::to_string(unit_line_) + "'s stamp made the file's time unit " +
              std::string(unitWord(file_.time_unit)) +
              " (|t| >= 1e11 means nanoseconds), expected every stamp in one unit; set "
              "time_unit to read it in one");
    }
    return file_.time_unit;
  }

  const std::string& source_;
  const TrajectoryReadOptions& options_;
  TrajectoryFile file_;
  bool header_names_euroc_ = false;
  bool format_decided_ = false;
  bool unit_decided_ = false;
  std::size_t unit_line_ = 0;  // the line whose magnitude decided the unit; 0 when it was given
};

}  // namespace

TrajectoryFile readTrajectory(std::istream& in, const std::string& source_name,
                              const TrajectoryReadOptions& options) {
  Reader reader(source_name, options);
  text_fields::forEachLine(
      in, source_name,
      [&](std::string_view content, const text_fields::LineRef&) { reader.comment(content); },
      [&](std::string_view content, const text_fields::LineRef& where) {
        reader.dataLine(content, where);
      });
  return reader.finish();
}

TrajectoryFile readTrajectoryFile(const std::string& path, const TrajectoryReadOptions& options) {
  std::ifstream in(path);
  if (!in) {
    throw RecordedDataError(
        path, "cannot open for reading, expected a readable trajectory (TUM or EuRoC CSV)");
  }
  return readTrajectory(in, path, options);
}

std::string duplicatesNote(const TrajectoryFile& file, const std::string& source_name) {
  if (file.duplicates_dropped == 0) return "";
  std::string note = source_name + ": dropped " + std::to_string(file.duplicates_dropped) +
                     (file.duplicates_dropped == 1 ? " line" : " lines") +
                     " repeating the previous line's timestamp (line";
  note += file.duplicate_lines.size() == 1 ? " " : "s ";
  for (std::size_t i = 0; i < file.duplicate_lines.size(); ++i) {
    note += (i == 0 ? "" : ", ") + std::to_string(file.duplicate_lines[i]);
  }
  if (file.duplicates_dropped > file.duplicate_lines.size()) note += ", ...";
  note += "), kept the first of each";
  return note;
}

}  // namespace hero::estimation
