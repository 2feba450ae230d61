#pragma once
// Where "up" lies in a stream's world frame, measured over a window of its poses: from the IMU's
// accelerometer, or, without an IMU, from the attitudes of other streams whose worlds are known to
// be gravity-aligned. A gravity-aligned world has up = +z; a tilted one is levelled by the
// smallest rotation that takes its up onto +z. The window is split in two halves whose directions
// must agree: a world frame is one constant rotation, so a tilt that changes within a window is
// not a tilt (the stream's attitude cannot be reconciled with gravity, or it is not the body's).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <span>

#include "estimation/frames/imu_trace.hpp"
#include "estimation/pose_history.hpp"

namespace hero::estimation {

struct GravityEstimate {
  bool valid = false;                                   // the histories covered the window
  Eigen::Vector3d up_world = Eigen::Vector3d::UnitZ();  // unit, the stream's world frame
  double halves_angle_rad = 0.0;                        // between the two halves' up directions
  // |gravity| the accelerometer implies (IMU only; NaN from peers).
  double magnitude_m_s2 = std::numeric_limits<double>::quiet_NaN();
  double tilt_rad = 0.0;                                        // angle of up_world from +z
  Eigen::Quaterniond q_level = Eigen::Quaterniond::Identity();  // levelled <- stream world
};

// With the IMU (body = IMU frame). Over [t0, t1] the specific force integrates to
// sum R_WB f dt = dv - g T, so up ~ (sum R_WB f dt - dv) / T, dv from the stream's own mean
// velocities over `velocity_span_s` at the ends of each half. Needs the stream's history to cover
// [t0, t1] and the trace to hold the readings in it.
GravityEstimate gravityFromImu(const PoseHistory& stream, const ImuTrace& imu, TimeUs t0, TimeUs t1,
                               double velocity_span_s);

// Without an IMU: the body's up as the `voters` see it (R_i^T z, averaged over the voters with a
// pose at each step), expressed in the stream's world through its attitude, every `step_us`.
GravityEstimate gravityFromPeers(const PoseHistory& stream,
                                 std::span<const PoseHistory* const> voters, TimeUs t0, TimeUs t1,
                                 TimeUs step_us);

}  // namespace hero::estimation
