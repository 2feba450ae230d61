#pragma once
// The output of HeRO: one continuous state estimate in the HeRO world frame (the frame of the first
// selected stream; it never jumps when the source changes), the quality of each field, which stream
// is selected and the state of every stream.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <vector>

#include "estimation/quality_vector.hpp"
#include "estimation/stream_state.hpp"
#include "estimation/time.hpp"

namespace hero::estimation {

struct StreamStatus {
  StreamState state = StreamState::Probation;
  std::uint32_t reinit_attempts = 0;  // requests sent since the stream was last Healthy
  bool gave_up = false;               // attempts exhausted: no more requests will be sent
  std::uint32_t last_reset_counter = 0;
};

struct HeroState {
  TimeUs stamp_us = 0;
  bool valid = false;  // false until a stream has been selected at least once
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_body = Eigen::Vector3d::Zero();            // m/s
  Eigen::Vector3d omega_body = Eigen::Vector3d::Zero();        // rad/s
  Eigen::Vector3d a_body = Eigen::Vector3d::Zero();            // m/s^2, gravity removed
  Eigen::Vector3d alpha_body = Eigen::Vector3d::Zero();        // rad/s^2
  double height_m = std::numeric_limits<double>::quiet_NaN();  // above ground, when known
  // height_m is a height source's measurement above the floor (a range finder's), not p_world.z
  // copied in for want of one.
  bool height_measured = false;
  QualityVector quality;
  int selected = -1;  // index into the configured streams, -1 when none is selected
  // Times the output was re-anchored (a switch, a restart of the selected stream, a return after a
  // time without any): the pose at such a step moves exactly as its new source does.
  std::uint32_t reanchors = 0;
  // Times the position lost its tie to the one before: a stream selected again after more than
  // 1 s in which nothing tracked the motion (no stream selected and no dead reckoning that tracks
  // it: no IMU, the filter restarting after an IMU gap, or dead reckoning without a velocity
  // source beyond dead_reckoning_decay_s, unless at rest). Positions before and after a break are
  // not comparable (a map built before it no longer fits); the output stays continuous only by
  // assumption.
  std::uint32_t frame_breaks = 0;
  std::vector<StreamStatus> streams;  // one per configured stream, sized once at construction
};

}  // namespace hero::estimation
