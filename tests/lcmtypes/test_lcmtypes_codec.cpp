// The generated hero_lcm types encode and decode every field, and a decoder refuses bytes that are
// not its type or are cut short, so a subscriber never sees a half-filled message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <hero_lcm/hero_state_t.hpp>
#include <hero_lcm/imu_t.hpp>
#include <hero_lcm/lidar_scan_t.hpp>
#include <hero_lcm/odometry_t.hpp>
#include <hero_lcm/reinit_request_t.hpp>
#include <hero_lcm/resiliency_event_t.hpp>
#include <hero_lcm/tree_reinit_t.hpp>
#include <hero_lcm/vehicle_command_t.hpp>
#include <limits>
#include <string>
#include <vector>

#include "controllers/control_setpoint.hpp"

namespace {

template <class Message>
std::vector<std::uint8_t> encode(const Message& msg) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
  EXPECT_EQ(msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

template <class Message>
Message decode(const std::vector<std::uint8_t>& bytes) {
  Message msg;
  EXPECT_EQ(msg.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return msg;
}

TEST(LcmTypes, OdometryKeepsEveryFieldAndNaN) {
  hero_lcm::odometry_t m{};
  m.utime = 1'700'000'123'456;
  m.fields = hero_lcm::odometry_t::FIELD_POSITION | hero_lcm::odometry_t::FIELD_HEIGHT;
  for (int i = 0; i < 3; ++i) {
    m.position[i] = 1.5 + i;
    m.velocity_body[i] = -0.25 * i;
    m.angular_velocity_body[i] = 0.01 * i;
  }
  m.orientation[0] = 0.5;
  m.orientation[1] = -0.5;
  m.orientation[2] = 0.5;
  m.orientation[3] = -0.5;
  m.height_m = 2.75;
  m.vertical_velocity_m_s = std::nan("");
  m.has_pose_covariance = true;
  for (int i = 0; i < 36; ++i) m.pose_covariance[i] = i * 0.001;
  m.has_velocity_covariance = false;
  for (int i = 0; i < 9; ++i) m.velocity_covariance[i] = 9.0 - i;
  m.reset_counter = 4'294'967'295;
  m.tracked_features = 120;
  m.inliers = std::nan("");
  m.fitness = 0.03;
  m.degeneracy = std::nan("");

  const auto d = decode<hero_lcm::odometry_t>(encode(m));
  EXPECT_EQ(d.utime, m.utime);
  EXPECT_EQ(d.fields, m.fields);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(d.position[i], m.position[i]);
    EXPECT_EQ(d.velocity_body[i], m.velocity_body[i]);
    EXPECT_EQ(d.angular_velocity_body[i], m.angular_velocity_body[i]);
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.orientation[i], m.orientation[i]);
  EXPECT_EQ(d.height_m, m.height_m);
  EXPECT_TRUE(std::isnan(d.vertical_velocity_m_s));
  EXPECT_TRUE(d.has_pose_covariance);
  for (int i = 0; i < 36; ++i) EXPECT_EQ(d.pose_covariance[i], m.pose_covariance[i]);
  EXPECT_FALSE(d.has_velocity_covariance);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(d.velocity_covariance[i], m.velocity_covariance[i]);
  EXPECT_EQ(d.reset_counter, m.reset_counter);
  EXPECT_EQ(d.tracked_features, 120);
  EXPECT_TRUE(std::isnan(d.inliers));
  EXPECT_EQ(d.fitness, 0.03);
  EXPECT_TRUE(std::isnan(d.degeneracy));
}

TEST(LcmTypes, ImuRoundTrips) {
  hero_lcm::imu_t m{};
  m.utime = 42;
  m.gyro[0] = 0.1;
  m.gyro[2] = -3.0;
  m.accel[1] = 9.81;
  const auto d = decode<hero_lcm::imu_t>(encode(m));
  EXPECT_EQ(d.utime, 42);
  EXPECT_EQ(d.gyro[0], 0.1);
  EXPECT_EQ(d.gyro[2], -3.0);
  EXPECT_EQ(d.accel[1], 9.81);
}

TEST(LcmTypes, HeroStateCarriesNestedQualityAndStreams) {
  hero_lcm::hero_state_t m{};
  m.utime = 7;
  m.valid = true;
  m.position[2] = 1.25;
  m.orientation[0] = 1.0;
  m.acceleration_body[0] = 0.5;
  m.angular_acceleration_body[1] = -0.5;
  m.height_m = std::nan("");
  m.quality.p = true;
  m.quality.vz = true;
  m.selected = "vio";
  m.num_streams = 2;
  m.streams.resize(2);
  m.streams[0].name = "lio";
  m.streams[0].state = hero_lcm::stream_status_t::STATE_FAILED;
  m.streams[0].reinit_attempts = 2;
  m.streams[0].gave_up = true;
  m.streams[0].last_reset_counter = 3;
  m.streams[1].name = "vio";
  m.streams[1].state = hero_lcm::stream_status_t::STATE_HEALTHY;

  const auto d = decode<hero_lcm::hero_state_t>(encode(m));
  EXPECT_EQ(d.utime, 7);
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.position[2], 1.25);
  EXPECT_EQ(d.orientation[0], 1.0);
  EXPECT_EQ(d.acceleration_body[0], 0.5);
  EXPECT_EQ(d.angular_acceleration_body[1], -0.5);
  EXPECT_TRUE(std::isnan(d.height_m));
  EXPECT_TRUE(d.quality.p);
  EXPECT_FALSE(d.quality.gpz);
  EXPECT_FALSE(d.quality.vxy);
  EXPECT_TRUE(d.quality.vz);
  EXPECT_FALSE(d.quality.att);
  EXPECT_EQ(d.selected, "vio");
  ASSERT_EQ(d.num_streams, 2);
  ASSERT_EQ(d.streams.size(), 2u);
  EXPECT_EQ(d.streams[0].name, "lio");
  EXPECT_EQ(d.streams[0].state, hero_lcm::stream_status_t::STATE_FAILED);
  EXPECT_EQ(d.streams[0].reinit_attempts, 2);
  EXPECT_TRUE(d.streams[0].gave_up);
  EXPECT_EQ(d.streams[0].last_reset_counter, 3);
  EXPECT_EQ(d.streams[1].name, "vio");
  EXPECT_EQ(d.streams[1].state, hero_lcm::stream_status_t::STATE_HEALTHY);
}

TEST(LcmTypes, ReinitRequestAndEventRoundTrip) {
  hero_lcm::reinit_request_t r{};
  r.utime = 11;
  r.stream = "lio";
  r.attempt = 3;
  r.reason = "rate: no sample for 0.3 s";
  const auto dr = decode<hero_lcm::reinit_request_t>(encode(r));
  EXPECT_EQ(dr.utime, 11);
  EXPECT_EQ(dr.stream, "lio");
  EXPECT_EQ(dr.attempt, 3);
  EXPECT_EQ(dr.reason, r.reason);

  hero_lcm::resiliency_event_t e{};
  e.utime = 12;
  e.kind = hero_lcm::resiliency_event_t::KIND_TRANSITION;
  e.stream = "vio";
  e.from_state = hero_lcm::stream_status_t::STATE_HEALTHY;
  e.to_state = hero_lcm::stream_status_t::STATE_FAILED;
  e.reason = "jump";
  const auto de = decode<hero_lcm::resiliency_event_t>(encode(e));
  EXPECT_EQ(de.utime, 12);
  EXPECT_EQ(de.kind, hero_lcm::resiliency_event_t::KIND_TRANSITION);
  EXPECT_EQ(de.stream, "vio");
  EXPECT_EQ(de.from_state, hero_lcm::stream_status_t::STATE_HEALTHY);
  EXPECT_EQ(de.to_state, hero_lcm::stream_status_t::STATE_FAILED);
  EXPECT_EQ(de.reason, "jump");
}

// The onboard boundary: a scan's variable-length grid and a tree re-init's names survive, and the
// command's modes are the controller's.
TEST(LcmTypes, OnboardBoundaryMessagesRoundTrip) {
  hero_lcm::lidar_scan_t scan{};
  scan.utime = 100'000;
  scan.rings = 2;
  scan.columns = 3;
  scan.elevation_rad = {-0.2F, 0.2F};
  scan.azimuth_start_rad = -3.0F;
  scan.azimuth_step_rad = 2.0F;
  scan.num_ranges = 6;
  scan.range_m = {1.0F, 2.0F, std::numeric_limits<float>::quiet_NaN(), 4.0F, 5.0F, 6.0F};
  scan.body_to_sensor[15] = 1.0;
  const auto ds = decode<hero_lcm::lidar_scan_t>(encode(scan));
  EXPECT_EQ(ds.rings, 2);
  EXPECT_EQ(ds.columns, 3);
  ASSERT_EQ(ds.range_m.size(), 6u);
  EXPECT_TRUE(std::isnan(ds.range_m[2]));
  EXPECT_EQ(ds.range_m[5], 6.0F);
  EXPECT_EQ(ds.elevation_rad[1], 0.2F);
  EXPECT_EQ(ds.body_to_sensor[15], 1.0);

  hero_lcm::tree_reinit_t reinit{};
  reinit.utime = 7;
  reinit.failed = true;
  reinit.num_names = 2;
  reinit.names = {"vio", "lio"};
  const auto dr = decode<hero_lcm::tree_reinit_t>(encode(reinit));
  EXPECT_TRUE(dr.failed);
  EXPECT_EQ(dr.names, (std::vector<std::string>{"vio", "lio"}));

  using hero::controllers::ControlMode;
  using hero_lcm::vehicle_command_t;
  EXPECT_EQ(vehicle_command_t::MODE_IDLE, static_cast<int>(ControlMode::Idle));
  EXPECT_EQ(vehicle_command_t::MODE_TAKEOFF, static_cast<int>(ControlMode::Takeoff));
  EXPECT_EQ(vehicle_command_t::MODE_POSITION, static_cast<int>(ControlMode::Position));
  EXPECT_EQ(vehicle_command_t::MODE_VELOCITY, static_cast<int>(ControlMode::Velocity));
  EXPECT_EQ(vehicle_command_t::MODE_ALTITUDE_HOLD, static_cast<int>(ControlMode::AltitudeHold));
  EXPECT_EQ(vehicle_command_t::MODE_ATTITUDE_LAND, static_cast<int>(ControlMode::AttitudeLand));
  EXPECT_EQ(vehicle_command_t::MODE_OPEN_LOOP_LAND, static_cast<int>(ControlMode::OpenLoopLand));
}

TEST(LcmTypes, DecoderRefusesOtherTypesAndShortBuffers) {
  hero_lcm::imu_t imu{};
  const auto imu_bytes = encode(imu);
  hero_lcm::odometry_t odom{};
  EXPECT_LT(odom.decode(imu_bytes.data(), 0, static_cast<int>(imu_bytes.size())), 0);

  const auto odom_bytes = encode(odom);
  EXPECT_LT(odom.decode(odom_bytes.data(), 0, static_cast<int>(odom_bytes.size()) - 1), 0);
}

}  // namespace
