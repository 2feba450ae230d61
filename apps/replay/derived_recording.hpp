#pragma once
// A recording re-expressed as another odometry algorithm would have published it, so that one
// real recording can stand for the heterogeneous streams HeRO meets: the pose of a sensor other
// than the body (a camera), a world frame that is not gravity-aligned, an irregular rate with
// holes, duplicated timestamps, and the other file formats. The result is the text of the file
// that algorithm would have written; `hero replay` reads it back through the same reader as any
// user's file (and writes it into the run folder).
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "estimation/frames/sensor_to_body.hpp"
#include "estimation/recorded/trajectory_format.hpp"
#include "estimation/stamped_pose.hpp"

namespace YAML {
class Node;
}

namespace hero::replay {

struct DerivedRecording {
  // Publish the pose of this sensor, T_WS = T_WB * T_BS, instead of the body's.
  bool publish_sensor = false;
  estimation::SensorToBody sensor;
  // The world frame rotated: p' = q p, q' = q q (a world that starts at a tilted camera pose).
  bool rotate_world = false;
  Eigen::Quaterniond q_world = Eigen::Quaterniond::Identity();
  // Keep samples at random intervals between 1/max_hz and 1/min_hz, and drop `hole_s` of them
  // every `hole_every_s` (0: no holes); seeded, so a configuration always gives the same file.
  bool irregular = false;
  double min_hz = 5.0;
  double max_hz = 12.0;
  double hole_every_s = 0.0;
  double hole_s = 0.6;
  std::uint32_t seed = 1;
  // Every n-th published line is written twice with the same stamp (0: none).
  std::size_t duplicate_every = 0;
  estimation::TrajectoryFormat write_as = estimation::TrajectoryFormat::Tum;
  estimation::TimeUnit time_unit = estimation::TimeUnit::Seconds;  // EuRoC CSV is always ns
};

// The file text, from the recording (body poses in a gravity-aligned world).
std::string deriveRecordingText(const std::vector<estimation::StampedPose>& recording,
                                const DerivedRecording& d);

// The file extension that format is written with: ".tum" or ".csv".
const char* derivedExtension(const DerivedRecording& d);

// Parses a stream's `derive:` map; errors name the file and line. Sensor files are resolved
// against `data_dir`.
DerivedRecording parseDerivedRecording(const YAML::Node& node, const std::string& file,
                                       const std::string& where, const std::string& data_dir);

}  // namespace hero::replay
