// The onboard boundary's messages: every field survives the trip to the bus and back, bad fields
// are refused by name, and a scan sent as its beam grid comes back as the cloud the simulator
// makes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pcl/point_cloud.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "runtime/bus_messages.hpp"
#include "sim/sensors/lidar_cloud.hpp"

using namespace hero;
using ::testing::HasSubstr;

namespace {

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(BusMessages, AVehicleCommandRoundTripsAndABadOneIsRefused) {
  runtime::VehicleCommand c;
  c.stamp_us = 12'345;
  c.mode = controllers::ControlMode::AttitudeLand;
  c.output.motors_armed = true;
  c.output.thrust_n = 13.5;
  c.output.torque_body_nm = {0.01, -0.02, 0.003};
  c.output.q_world_body_sp = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  c.output.body_rate_sp_rad_s = {0.1, 0.2, -0.3};
  const runtime::VehicleCommand back = runtime::fromMessage(runtime::toMessage(c));
  EXPECT_EQ(back.stamp_us, 12'345);
  EXPECT_EQ(back.mode, controllers::ControlMode::AttitudeLand);
  EXPECT_TRUE(back.output.motors_armed);
  EXPECT_EQ(back.output.thrust_n, 13.5);
  EXPECT_EQ(back.output.torque_body_nm, c.output.torque_body_nm);
  EXPECT_TRUE(back.output.q_world_body_sp.isApprox(c.output.q_world_body_sp, 1e-15));
  EXPECT_EQ(back.output.body_rate_sp_rad_s, c.output.body_rate_sp_rad_s);

  hero_lcm::vehicle_command_t bad = runtime::toMessage(c);
  bad.thrust_n = -1.0;
  EXPECT_THAT(refusal([&] { runtime::fromMessage(bad); }), HasSubstr("vehicle_command_t.thrust_n"));
  bad = runtime::toMessage(c);
  bad.mode = 9;
  EXPECT_THAT(refusal([&] { runtime::fromMessage(bad); }), HasSubstr("vehicle_command_t.mode"));
  bad = runtime::toMessage(c);
  bad.torque_body_nm[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(refusal([&] { runtime::fromMessage(bad); }),
              HasSubstr("vehicle_command_t.torque_body_nm: not finite"));
  bad = runtime::toMessage(c);
  bad.q_world_body_sp[0] = 2.0;
  EXPECT_THAT(refusal([&] { runtime::fromMessage(bad); }), HasSubstr("not a unit quaternion"));
}

TEST(BusMessages, VehicleStatusAidAndTreeReinitRoundTrip) {
  runtime::VehicleStatus s;
  s.stamp_us = 7;
  s.armed = true;
  s.contact = {true, false};
  s.battery_fraction = 0.42;
  s.autopilot.valid = true;
  s.autopilot.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()));
  s.autopilot.omega_body = {0.1, 0.0, -0.1};
  s.autopilot.specific_force_body = {0.0, 0.1, 9.8};
  s.autopilot.velocity_valid = true;
  s.autopilot.v_world = {0.5, -0.5, 0.0};
  const runtime::VehicleStatus sb = runtime::fromMessage(runtime::toMessage(s));
  EXPECT_TRUE(sb.armed);
  EXPECT_TRUE(sb.contact.valid);
  EXPECT_FALSE(sb.contact.on_ground);
  EXPECT_EQ(sb.battery_fraction, 0.42);
  EXPECT_TRUE(sb.autopilot.valid);
  EXPECT_TRUE(sb.autopilot.q_world_body.isApprox(s.autopilot.q_world_body, 1e-15));
  EXPECT_EQ(sb.autopilot.specific_force_body, s.autopilot.specific_force_body);
  EXPECT_EQ(sb.autopilot.v_world, s.autopilot.v_world);
  hero_lcm::vehicle_status_t unknown = runtime::toMessage(s);
  unknown.battery_fraction = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(runtime::fromMessage(unknown).battery_fraction)) << "NaN is unknown";
  unknown.battery_fraction = 1.5;
  EXPECT_THAT(refusal([&] { runtime::fromMessage(unknown); }),
              HasSubstr("vehicle_status_t.battery_fraction"));

  controllers::AttitudeAid aid;
  aid.q_world_body = s.autopilot.q_world_body;
  aid.has_velocity = true;
  aid.v_world = {1.0, 2.0, 3.0};
  aid.has_specific_force = true;
  aid.specific_force_body = {0.0, 0.0, 9.81};
  const controllers::AttitudeAid ab = runtime::fromMessage(runtime::toMessage(aid, 5));
  EXPECT_TRUE(ab.q_world_body.isApprox(aid.q_world_body, 1e-15));
  EXPECT_TRUE(ab.has_velocity);
  EXPECT_EQ(ab.v_world, aid.v_world);
  EXPECT_EQ(ab.specific_force_body, aid.specific_force_body);

  mobility::ReinitSelection selection;
  selection.failed = false;
  selection.names = {"vio", "flow"};
  const mobility::ReinitSelection rb = runtime::fromMessage(runtime::toMessage(selection, 9));
  EXPECT_FALSE(rb.failed);
  EXPECT_EQ(rb.names, selection.names);
  hero_lcm::tree_reinit_t lying = runtime::toMessage(selection, 9);
  lying.num_names = 3;
  EXPECT_THAT(refusal([&] { runtime::fromMessage(lying); }), HasSubstr("tree_reinit_t.num_names"));
}

// A scan on the simulator's beam grid, sent as ranges, gives the simulator's own cloud.
TEST(BusMessages, AScanSentAsItsGridComesBackAsTheSimulatorsCloud) {
  sim::LidarScan scan;
  scan.stamp_us = 100'000;
  scan.rings = 4;
  scan.columns = 6;
  scan.elevation_min_rad = -0.26;
  scan.elevation_max_rad = 0.26;
  for (int i = 0; i < scan.rings * scan.columns; ++i) {
    scan.range_m.push_back(i % 5 == 0 ? std::numeric_limits<float>::quiet_NaN()
                                      : 1.0F + 0.25F * static_cast<float>(i));
  }
  pcl::PointCloud<estimation::LidarPoint> expected, got;
  sim::toPointCloud(scan, expected);

  hero_lcm::lidar_scan_t msg{};
  msg.utime = scan.stamp_us;
  msg.rings = static_cast<std::int16_t>(scan.rings);
  msg.columns = static_cast<std::int16_t>(scan.columns);
  for (int r = 0; r < scan.rings; ++r) {
    msg.elevation_rad.push_back(static_cast<float>(sim::lidarRingElevation(scan, r)));
  }
  msg.azimuth_start_rad = 0.0F;
  msg.azimuth_step_rad = static_cast<float>(2.0 * std::numbers::pi / scan.columns);
  msg.num_ranges = static_cast<std::int32_t>(scan.range_m.size());
  msg.range_m = scan.range_m;
  const Eigen::Matrix4d T = Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.1)).matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) msg.body_to_sensor[4 * r + c] = T(r, c);
  }
  EXPECT_TRUE(runtime::checkedBodyToSensor(msg).translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
  runtime::toCloud(msg, got);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_EQ(got.width, expected.width);
  EXPECT_EQ(got.height, expected.height);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got.points[i].ring, expected.points[i].ring) << i;
    if (std::isnan(expected.points[i].x)) {
      EXPECT_TRUE(std::isnan(got.points[i].x)) << i;
      continue;
    }
    // The grid's angles travel as floats: within a micrometre at these ranges.
    EXPECT_NEAR(got.points[i].x, expected.points[i].x, 1e-5) << i;
    EXPECT_NEAR(got.points[i].y, expected.points[i].y, 1e-5) << i;
    EXPECT_NEAR(got.points[i].z, expected.points[i].z, 1e-5) << i;
  }

  hero_lcm::lidar_scan_t short_one = msg;
  short_one.range_m.pop_back();
  EXPECT_THAT(refusal([&] { runtime::toCloud(short_one, got); }),
              HasSubstr("lidar_scan_t.num_ranges"));
  hero_lcm::lidar_scan_t skewed = msg;
  skewed.body_to_sensor[0] = 2.0;
  EXPECT_THAT(refusal([&] { runtime::checkedBodyToSensor(skewed); }),
              HasSubstr("not a rigid transform"));
}

}  // namespace
