#pragma once
// The vocabulary of trajectory files: which text format a file is in and which unit its stamps
// are in, with the names configuration files and messages use for them.
#include <optional>
#include <string_view>

namespace hero::estimation {

enum class TrajectoryFormat {
  Tum,       // `t x y z qx qy qz qw`, blank-separated (TUM RGB-D benchmark)
  EurocCsv,  // `#timestamp [ns], p_RS_R_x [m], ..., q_RS_w [], q_RS_x [], ...`, comma-separated
};

enum class TimeUnit {
  Seconds,
  Nanoseconds,
};

// "tum" and "euroc_csv"; "s" and "ns". Configuration files add "auto" for "detect it".
std::string_view formatName(TrajectoryFormat format);
std::string_view timeUnitName(TimeUnit unit);

// The inverse of the names above; nullopt for any other text (including "auto").
std::optional<TrajectoryFormat> trajectoryFormatFromName(std::string_view name);
std::optional<TimeUnit> timeUnitFromName(std::string_view name);

}  // namespace hero::estimation
