// hero fly mission files: the shipped ones load; bad ones fail with file:line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "apps/fly/fly_mission.hpp"

namespace hero::fly {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(HERO_SOURCE_DIR) + "/missions/fly";

// A mission whose setpoints (and anything else) are `tail`, with three supervised and emulated
// streams; `file` sits in missions/fly so that the world path resolves.
std::string mission(const std::string& tail) {
  return "name: t\n"
         "world: ../worlds/test_tunnel.yaml\n"
         "start: {x_m: 5, y_m: 0}\n"
         "streams:\n"
         "  - {name: vio, rank: 0, nominal_rate_hz: 20}\n"
         "emulated_streams:\n"
         "  - {name: vio, kind: vio}\n" +
         tail;
}

std::string errorOf(const std::string& text) {
  try {
    parseFlyMission(text, kDir + "/t.yaml");
  } catch (const MissionError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FlyMission, ShippedMissionsLoad) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const FlyMission m = loadFlyMission(entry.path().string());
    EXPECT_FALSE(m.segments.empty()) << entry.path();
    EXPECT_TRUE(std::filesystem::exists(m.world_path)) << m.world_path;
    EXPECT_EQ(m.resiliency.streams.size(), m.emulated_streams.size()) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(FlyMission, ParsesSegmentsWithTheirDefaultsAndUnits) {
  const FlyMission m = parseFlyMission(
      mission("seed: 9\n"
              "setpoints:\n"
              "  - {type: takeoff, height_m: 2.0}\n"
              "  - {type: waypoints, points_m: [[1, 2, 3], [4, 5, 6]], yaw_deg: 90}\n"
              "  - {type: velocity, velocity_m_s: [1, 0, 0], yaw_rate_deg_s: 10, duration_s: 4}\n"
              "  - {type: wait, duration_s: 5}\n"),
      kDir + "/t.yaml");
  EXPECT_EQ(m.seed, 9u);
  ASSERT_EQ(m.segments.size(), 4u);
  EXPECT_EQ(m.segments[0].type, SegmentType::Takeoff);
  EXPECT_DOUBLE_EQ(m.segments[0].height_m, 2.0);
  EXPECT_DOUBLE_EQ(m.segments[0].timeout_s, 30.0);
  EXPECT_EQ(m.segments[1].points_m.size(), 2u);
  EXPECT_NEAR(*m.segments[1].yaw_rad, 1.5707963, 1e-6);
  EXPECT_NEAR(m.segments[2].yaw_rate_rad_s, 0.1745329, 1e-6);
  EXPECT_EQ(m.segments[3].label, "3 wait");
  EXPECT_TRUE(isTimed(SegmentType::Wait));
  EXPECT_FALSE(isTimed(SegmentType::AttitudeLand));
  EXPECT_EQ(m.world_path, std::filesystem::path(std::string(HERO_SOURCE_DIR) +
                                                "/missions/worlds/test_tunnel.yaml")
                              .lexically_normal()
                              .string());
}

TEST(FlyMission, ErrorsNameTheFileLineAndKey) {
  EXPECT_THAT(errorOf(mission("setpoints:\n  - {type: hoover, duration_s: 1}\n")),
              HasSubstr("t.yaml:9: setpoints[0].type: unknown segment type 'hoover' (takeoff, "
                        "hover, waypoints, velocity, altitude_hold, attitude_land, "
                        "open_loop_land, wait, wall_follow, local_hover)"));
  EXPECT_THAT(errorOf(mission("setpoints:\n  - {type: hover}\n")),
              HasSubstr("t.yaml:9: setpoints[0]: missing required key 'duration_s'"));
  EXPECT_THAT(errorOf(mission("setpoints:\n  - {type: waypoints, points_m: []}\n")),
              HasSubstr("setpoints[0].points_m: expected a non-empty list of [x, y, z]"));
  EXPECT_THAT(errorOf(mission("setpoints:\n  - {type: takeoff, height_m: 500}\n")),
              HasSubstr("setpoints[0].height_m: value 500 out of range"));
  EXPECT_THAT(errorOf(mission("setpoints:\n  - {type: hover, duration_s: 1, colour: red}\n")),
              HasSubstr("t.yaml:9: setpoints[0]: unknown key 'colour'"));
  EXPECT_THAT(errorOf(mission("")), HasSubstr("missing required key 'setpoints'"));
  EXPECT_THAT(errorOf(mission("setpoints: [{type: wait, duration_s: 1}]\nwind: 3\n")),
              HasSubstr("t.yaml:9: (root): unknown key 'wind'"));
  EXPECT_THAT(errorOf("name: t\nworld: w.yaml\nstreams:\n  - {name: vio, rank: 0}\n"
                      "setpoints: [{type: wait, duration_s: 1}]\n"),
              HasSubstr("stream 'vio' is supervised (streams:) but not emulated"));
  EXPECT_THAT(errorOf(mission("setpoints: [{type: wait, duration_s: 1}]\n"
                              "environment: {dust_clouds: [{peak_density: 2}]}\n")),
              HasSubstr("environment.dust_clouds[0].peak_density: value 2 out of range"));
  EXPECT_THAT(errorOf("name: [oops\n"), HasSubstr("t.yaml:2: malformed YAML"));
  EXPECT_THAT(errorOf("- a list\n"), HasSubstr("t.yaml:1: expected a map"));
}

TEST(FlyMission, UnreadableFile) {
  EXPECT_THROW(loadFlyMission("/nonexistent/m.yaml"), MissionError);
}

TEST(FlyMission, ParsesLocalSegments) {
  const FlyMission m = parseFlyMission(
      mission("setpoints:\n"
              "  - {type: takeoff}\n"
              "  - {type: local_hover, duration_s: 2}\n"
              "  - {type: wall_follow, mode: left, wall_distance_m: 1.2, speed_m_s: 0.8, "
              "distance_m: 12, height_m: 1.4}\n"
              "  - {type: wall_follow, duration_s: 30}\n"),
      kDir + "/t.yaml");
  ASSERT_EQ(m.segments.size(), 4u);
  EXPECT_EQ(m.segments[1].type, SegmentType::LocalHover);
  EXPECT_DOUBLE_EQ(m.segments[1].duration_s, 2.0);
  const Segment& left = m.segments[2];
  EXPECT_EQ(left.type, SegmentType::WallFollow);
  EXPECT_EQ(left.wall_mode, planners::WallMode::Left);
  EXPECT_DOUBLE_EQ(left.wall_distance_m, 1.2);
  EXPECT_DOUBLE_EQ(left.speed_m_s, 0.8);
  EXPECT_DOUBLE_EQ(left.distance_m, 12.0);
  ASSERT_TRUE(left.hold_height_m.has_value());
  EXPECT_DOUBLE_EQ(*left.hold_height_m, 1.4);
  const Segment& centre = m.segments[3];
  EXPECT_EQ(centre.wall_mode, planners::WallMode::Centre);
  EXPECT_DOUBLE_EQ(centre.duration_s, 30.0);
  EXPECT_DOUBLE_EQ(centre.stop_distance_m, 1.5);
  EXPECT_FALSE(centre.hold_height_m.has_value());
}

TEST(FlyMission, BadLocalSegmentsNameTheLineAndKey) {
  EXPECT_THAT(errorOf(mission("setpoints:\n"
                              "  - {type: wall_follow, speed_m_s: 1}\n")),
              HasSubstr("t.yaml:9: setpoints[0]: wall_follow needs duration_s or distance_m"));
  EXPECT_THAT(errorOf(mission("setpoints:\n"
                              "  - {type: wall_follow, duration_s: 5, mode: middle}\n")),
              HasSubstr("mode: expected centre, left or right, got 'middle'"));
  EXPECT_THAT(errorOf(mission("setpoints:\n"
                              "  - {type: wall_follow, duration_s: 5, speed_m_s: 9}\n")),
              HasSubstr("speed_m_s"));
  EXPECT_THAT(errorOf(mission("setpoints:\n"
                              "  - {type: local_hover}\n")),
              HasSubstr("missing required key 'duration_s'"));
}

}  // namespace
}  // namespace hero::fly

namespace hero::fly {
namespace {

const std::string kLand = "setpoints:\n  - {type: takeoff, height_m: 1}\n";

TEST(FlyMission, ImusHeroVotesOverAndTheAutopilotsOwn) {
  const FlyMission m = parseFlyMission(mission("imus:\n"
                                               "  - {name: a, gyro_bias_rad_s: [0.01, 0, 0]}\n"
                                               "  - {name: b, accel_bias_m_s2: [0, 0.1, 0]}\n"
                                               "  - {name: fcu}\n"
                                               "autopilot: {imu: fcu}\n"
                                               "resiliency:\n  imu: {sources: [a, b]}\n"
                                               "environment:\n  sensor_faults:\n"
                                               "    - {sensor: imu, imu: [a, b], start_s: 3}\n"
                                               "    - {sensor: imu, imu: fcu, start_s: 9}\n" +
                                               kLand),
                                       kDir + "/t.yaml");
  ASSERT_EQ(m.imus.size(), 3u);
  EXPECT_EQ(m.imus[0].name, "a");
  EXPECT_DOUBLE_EQ(m.imus[0].initial_gyro_bias_rad_s.x(), 0.01);
  EXPECT_DOUBLE_EQ(m.imus[1].initial_accel_bias_m_s2.y(), 0.1);
  EXPECT_EQ(m.autopilot_imu, "fcu");
  EXPECT_EQ(m.resiliency.imu.sources, (std::vector<std::string>{"a", "b"}));
  // The VIO integrates the first IMU HeRO reads unless it names its own.
  ASSERT_EQ(m.emulated_streams.size(), 1u);
  EXPECT_EQ(m.emulated_streams[0].imu, "a");
  ASSERT_EQ(m.environment.sensor_faults.size(), 2u);
  EXPECT_EQ(m.environment.sensor_faults[0].imus, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(m.environment.sensor_faults[1].imus, (std::vector<std::string>{"fcu"}));
  // Without the keys: one IMU named imu, the attitude loop on HeRO's attitude.
  const FlyMission plain = parseFlyMission(mission(kLand), kDir + "/t.yaml");
  ASSERT_EQ(plain.imus.size(), 1u);
  EXPECT_EQ(plain.imus[0].name, "imu");
  EXPECT_TRUE(plain.autopilot_imu.empty());
}

TEST(FlyMission, AnImuNamedThatTheVehicleDoesNotCarryNamesTheLine) {
  const std::string imus = "imus:\n  - {name: a}\n  - {name: b}\n";
  EXPECT_THAT(errorOf(mission(imus + "autopilot: {imu: c}\n" + kLand)),
              HasSubstr("t.yaml:11: autopilot.imu: no IMU named 'c' on the vehicle (imus: a, b)"));
  EXPECT_THAT(errorOf(mission(imus + "resiliency:\n  imu: {sources: [a, x]}\n" + kLand)),
              HasSubstr("t.yaml:12: resiliency.imu.sources: no IMU named 'x'"));
  EXPECT_THAT(errorOf(mission(imus +
                              "environment:\n  sensor_faults:\n"
                              "    - {sensor: imu, imu: z, start_s: 1}\n" +
                              kLand)),
              HasSubstr("t.yaml:13: environment.sensor_faults[0].imu: no IMU named 'z'"));
  EXPECT_THAT(errorOf(mission("imus:\n  - {name: a}\n  - {name: a}\n" + kLand)),
              HasSubstr("duplicate IMU name 'a'"));
  EXPECT_THAT(errorOf(mission("environment:\n  sensor_faults:\n"
                              "    - {sensor: lidar, imu: imu, start_s: 1}\n" +
                              kLand)),
              HasSubstr("only a fault of sensor imu names an IMU"));
}

TEST(FlyMission, ABatteryAndOperatorCommandsForTheTree) {
  const FlyMission m = parseFlyMission(mission("battery: {capacity_wh: 5, initial_fraction: 0.9}\n"
                                               "operator:\n"
                                               "  - {at_s: 30, command: return_home}\n"
                                               "  - {at_s: 45, command: abort}\n" +
                                               kLand),
                                       kDir + "/t.yaml");
  ASSERT_TRUE(m.battery);
  EXPECT_DOUBLE_EQ(m.battery->capacity_wh, 5.0);
  EXPECT_DOUBLE_EQ(m.battery->initial_fraction, 0.9);
  EXPECT_DOUBLE_EQ(m.battery->figure_of_merit, 0.6) << "a default";
  ASSERT_EQ(m.operator_commands.size(), 2u);
  EXPECT_DOUBLE_EQ(m.operator_commands[0].at_s, 30.0);
  EXPECT_EQ(m.operator_commands[0].command, bt::domain::OperatorCommand::ReturnHome);
  EXPECT_EQ(m.operator_commands[1].command, bt::domain::OperatorCommand::Abort);
  const FlyMission plain = parseFlyMission(mission(kLand), kDir + "/t.yaml");
  EXPECT_FALSE(plain.battery);
  EXPECT_TRUE(plain.operator_commands.empty());
  EXPECT_THAT(errorOf(mission("operator:\n  - {at_s: 3, command: land}\n" + kLand)),
              HasSubstr("t.yaml:9: operator[0].command: expected abort, return_home or resume"));
  EXPECT_THAT(errorOf(mission("operator:\n  - {at_s: 3, command: abort}\n"
                              "  - {at_s: 2, command: resume}\n" +
                              kLand)),
              HasSubstr("t.yaml:10: operator[1].at_s: operator commands must be in time order"));
  EXPECT_THAT(errorOf(mission("battery: {capacity_wh: 0}\n" + kLand)),
              HasSubstr("t.yaml:8: battery.capacity_wh"));
}

}  // namespace
}  // namespace hero::fly
