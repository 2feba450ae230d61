#include "estimation/recorded/trajectory_format.hpp"

namespace hero::estimation {

std::string_view formatName(TrajectoryFormat format) {
  switch (format) {
    case TrajectoryFormat::Tum:
      return "tum";
    case TrajectoryFormat::EurocCsv:
      return "euroc_csv";
  }
  return "?";
}

std::string_view timeUnitName(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::Seconds:
      return "s";
    case TimeUnit::Nanoseconds:
      return "ns";
  }
  return "?";
}

std::optional<TrajectoryFormat> trajectoryFormatFromName(std::string_view name) {
  for (const TrajectoryFormat format : {TrajectoryFormat::Tum, TrajectoryFormat::EurocCsv}) {
    if (name == formatName(format)) return format;
  }
  return std::nullopt;
}

std::optional<TimeUnit> timeUnitFromName(std::string_view name) {
  for (const TimeUnit unit : {TimeUnit::Seconds, TimeUnit::Nanoseconds}) {
    if (name == timeUnitName(unit)) return unit;
  }
  return std::nullopt;
}

}  // namespace hero::estimation
