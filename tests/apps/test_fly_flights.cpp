// Closed-loop flights in the test tunnel with the whole estimation stack in the loop: emulated
// VIO, LIO and optical flow feed the resiliency logic, and the flight controller flies on its
// HeroState, never on the truth. The figures asserted here are the issue's: hover within 0.1 m,
// bounded waypoint tracking, velocity tracking, attitude-only landing below 0.5 m/s, open-loop
// landing without a crash, a visual stream failing in dust and recovering after re-init.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "apps/fly/fly_mission.hpp"
#include "apps/fly/fly_report.hpp"
#include "apps/fly/fly_runner.hpp"

namespace hero::fly {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(HERO_SOURCE_DIR) + "/missions/fly";

const sim::MineWorld& tunnel() {
  static const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_SOURCE_DIR) + "/missions/worlds/test_tunnel.yaml");
  return world;
}

FlyResult fly(const FlyMission& m) {
  FlyRun run(m, tunnel());
  run.runToEnd();
  return run.result();
}

const SegmentResult& segment(const FlyResult& r, std::size_t i) {
  return r.segments.at(i);
}

// The calm mission, flown once for all its tests.
const FlyResult& calm() {
  static const FlyResult r = fly(loadFlyMission(kDir + "/tunnel_calm.yaml"));
  return r;
}

TEST(FlyCalm, FliesEverySegmentAndLandsWithoutACrash) {
  const FlyResult& r = calm();
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  ASSERT_EQ(r.segments.size(), 7u);
  for (const SegmentResult& s : r.segments) EXPECT_TRUE(s.completed) << s.label;
  // The estimate the controller flew on stayed close to the truth.
  EXPECT_LT(r.max_position_error_m, 0.3);
}

TEST(FlyCalm, HoverHoldsWithinTenCentimetres) {
  for (std::size_t i : {1u, 3u}) {
    const SegmentResult& s = segment(calm(), i);
    ASSERT_EQ(s.type, SegmentType::Hover);
    EXPECT_LT(s.max_error, 0.1) << s.label;
  }
}

TEST(FlyCalm, WaypointAndVelocityTrackingErrorsAreBounded) {
  const SegmentResult& wp = segment(calm(), 2);
  ASSERT_EQ(wp.type, SegmentType::Waypoints);
  EXPECT_LT(wp.rms_error, 0.3);
  EXPECT_LT(wp.max_error, 0.8);
  const SegmentResult& vel = segment(calm(), 4);
  ASSERT_EQ(vel.type, SegmentType::Velocity);
  EXPECT_EQ(vel.tracked, "velocity (m/s)");
  EXPECT_LT(vel.rms_error, 0.1);
  const SegmentResult& alt = segment(calm(), 5);
  ASSERT_EQ(alt.type, SegmentType::AltitudeHold);
  EXPECT_LT(alt.rms_error, 0.15);
}

TEST(FlyCalm, AttitudeOnlyLandingFromTwoMetresTouchesDownBelowHalfAMetrePerSecond) {
  const FlyResult& r = calm();
  const SegmentResult& land = segment(r, 6);
  ASSERT_EQ(land.type, SegmentType::AttitudeLand);
  for (const StateRow& row : r.rows) {
    if (row.t_s >= land.start_s) {
      EXPECT_GT(row.height_true_m, 1.9);  // it starts from 2 m above the floor
      break;
    }
  }
  ASSERT_TRUE(r.last_touchdown.has_value());
  EXPECT_LT(r.last_touchdown->vertical_speed_m_s, 0.5);
  EXPECT_GT(r.last_touchdown->vertical_speed_m_s, 0.05);  // it did come down, not drop a few mm
}

TEST(FlyCalm, SummaryAndCsvHoldTheFigures) {
  const FlyMission m = loadFlyMission(kDir + "/tunnel_calm.yaml");
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "hero_test_fly_calm";
  std::filesystem::remove_all(out);
  writeFlyReport(m, calm(), out.string());
  std::ifstream summary(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["crashed"], false);
  EXPECT_EQ(j["landed"], true);
  EXPECT_EQ(j["all_segments_completed"], true);
  EXPECT_LT(j["touchdown_vertical_speed_m_s"].get<double>(), 0.5);
  EXPECT_EQ(j["segments"].size(), 7u);
  EXPECT_EQ(j["segments"][1]["type"], "hover");
  EXPECT_TRUE(j.contains("max_position_error_m"));
  std::ifstream csv(out / "state.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr("t_s,segment,x_true,y_true,z_true,x_est,y_est,z_est"));
  std::size_t rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, calm().rows.size());
  EXPECT_GT(rows, 1000u);  // 50 Hz over a flight of about 50 s
  std::filesystem::remove_all(out);
}

TEST(FlyDeterminism, SameSeedSameFlightOtherSeedOtherFlight) {
  FlyMission m = loadFlyMission(kDir + "/tunnel_calm.yaml");
  m.max_duration_s = 12.0;
  const FlyResult a = fly(m);
  const FlyResult b = fly(m);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].p_true, b.rows[i].p_true) << i;
    ASSERT_EQ(a.rows[i].p_est, b.rows[i].p_est) << i;
  }
  m.seed += 1;
  const FlyResult c = fly(m);
  ASSERT_EQ(a.rows.size(), c.rows.size());
  EXPECT_NE(a.rows.back().p_est, c.rows.back().p_est);
}

TEST(FlyDust, VisualStreamFailsInTheCloudAndRecoversAfterReinit) {
  const FlyMission m = loadFlyMission(kDir + "/tunnel_dust.yaml");
  const FlyResult r = fly(m);
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  // The cloud stands 9-19 m down the tunnel (world frame); the vehicle starts at x = 5.
  double vio_failed_s = -1.0, lio_selected_s = -1.0, vio_restarted_s = -1.0, vio_healthy_s = -1.0;
  for (const std::string& e : r.event_log) {
    const double t = std::stod(e);
    if (vio_failed_s < 0 && e.find("transition,vio,Healthy,Failed") != std::string::npos) {
      vio_failed_s = t;
    }
    if (vio_failed_s >= 0 && lio_selected_s < 0 && e.find("switch,lio") != std::string::npos) {
      lio_selected_s = t;
    }
    if (vio_failed_s >= 0 && vio_restarted_s < 0 && e.find("reset,vio") != std::string::npos) {
      vio_restarted_s = t;
    }
    if (vio_restarted_s >= 0 && vio_healthy_s < 0 &&
        e.find("transition,vio,Probation,Healthy") != std::string::npos) {
      vio_healthy_s = t;
    }
  }
  ASSERT_GT(vio_failed_s, 0.0) << "the VIO never failed";
  EXPECT_GE(lio_selected_s, vio_failed_s);
  EXPECT_LT(lio_selected_s - vio_failed_s, 0.5);
  // Where it failed: inside the cloud.
  const StateRow* at_failure = nullptr;
  for (const StateRow& row : r.rows) {
    if (row.t_s >= vio_failed_s) {
      at_failure = &row;
      break;
    }
  }
  ASSERT_NE(at_failure, nullptr);
  EXPECT_GT(at_failure->dust_density, 0.2);
  ASSERT_GT(vio_restarted_s, vio_failed_s) << "the VIO never restarted";
  ASSERT_GT(vio_healthy_s, vio_restarted_s) << "the VIO never became Healthy again";
  // Through it all the estimate stayed usable: no crash, the error bounded.
  EXPECT_LT(r.max_position_error_m, 0.6);
}

FlyMission inlineMission(const std::string& setpoints) {
  const std::string text =
      "name: inline\n"
      "world: ../worlds/test_tunnel.yaml\n"
      "start: {x_m: 5, y_m: 0}\n"
      "resiliency: {imu: {nominal_rate_hz: 200}, imu_rate_output: true}\n"
      "streams:\n"
      "  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity]}\n"
      "  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity]}\n"
      "emulated_streams:\n"
      "  - {name: vio, kind: vio}\n"
      "  - {name: lio, kind: lio}\n"
      "setpoints:\n" +
      setpoints;
  return parseFlyMission(text, kDir + "/inline.yaml");
}

TEST(FlyLandings, OpenLoopLandingFromTwoMetresReachesTheFloorWithoutACrash) {
  // The IMU drops out for good as the landing starts: nothing is trusted any more.
  const FlyMission m = loadFlyMission(kDir + "/tunnel_imu_failure.yaml");
  const FlyResult r = fly(m);
  EXPECT_FALSE(r.crashed);
  ASSERT_EQ(r.segments.size(), 3u);
  EXPECT_EQ(r.segments[2].type, SegmentType::OpenLoopLand);
  EXPECT_TRUE(r.segments[2].completed);
  EXPECT_TRUE(r.landed);
  ASSERT_TRUE(r.last_touchdown.has_value());
  EXPECT_GT(r.last_touchdown->stamp_us * 1e-6, r.segments[2].start_s);
  EXPECT_LT(r.last_touchdown->vertical_speed_m_s, 1.0);
  // The estimate really was gone: the attitude group is Bad after the IMU dropout.
  EXPECT_FALSE(r.rows.back().quality.att);
}

TEST(FlyCrash, FlyingIntoTheWallEndsTheRunAsACrashWithTimeAndPlace) {
  // The tunnel is 4 m wide: y = 3 m is inside the left wall.
  const FlyResult r =
      fly(inlineMission("  - {type: takeoff, height_m: 1.5}\n"
                        "  - {type: waypoints, points_m: [[0, 3, 1.5]]}\n"));
  ASSERT_TRUE(r.crashed);
  ASSERT_TRUE(r.crash.has_value());
  EXPECT_GT(r.crash->p_world.y(), 1.0);
  EXPECT_NEAR(r.crash->contact_world.y(), 2.0, 0.2);
  EXPECT_FALSE(r.segments.back().completed);
  EXPECT_FALSE(r.landed);
}

// test_tunnel's centre line in the world frame: (0, 0) to (30, 0), then 15 m at 30 degrees to the
// closed end at (42.99, 7.5); 4 m wide. The signed horizontal offset from it (+ left of the
// direction of travel from the start), worked out here from the world file's geometry.
constexpr double kBend = 30.0 * 3.14159265358979323846 / 180.0;
const Eigen::Vector2d kBendAt(30.0, 0.0);
const Eigen::Vector2d kEnd(42.990381, 7.5);
double tunnelOffset(const Eigen::Vector2d& p) {
  const Eigen::Vector2d u2(std::cos(kBend), std::sin(kBend));
  const double first = p.y();  // leg 1 runs along +x
  const double along2 = (p - kBendAt).dot(u2);
  const double second = u2.x() * (p - kBendAt).y() - u2.y() * (p - kBendAt).x();
  if (p.x() <= kBendAt.x() && along2 <= 0.0) return first;
  const double d1 = p.x() <= kBendAt.x() ? std::abs(first) : (p - kBendAt).norm();
  const double d2 = along2 >= 0.0 ? std::abs(second) : (p - kBendAt).norm();
  return d1 <= d2 ? first : second;
}

// The vehicle starts at rest at world (5, 0) facing +x: mission frame = world shifted by 5 m in x.
Eigen::Vector2d worldXy(const StateRow& row) {
  return row.p_true.head<2>() + Eigen::Vector2d(5.0, 0.0);
}

const FlyResult& wallFollow() {
  static const FlyResult r = fly(loadFlyMission(kDir + "/tunnel_wall_follow.yaml"));
  return r;
}

TEST(FlyWallFollow, FollowsTheTunnelThroughTheBendCentredAndStopsBeforeTheClosedEnd) {
  const FlyResult& r = wallFollow();
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  ASSERT_EQ(r.segments.size(), 5u);
  for (const SegmentResult& s : r.segments) EXPECT_TRUE(s.completed) << s.label;
  const SegmentResult& wf = r.segments[2];
  ASSERT_EQ(wf.type, SegmentType::WallFollow);
  EXPECT_EQ(wf.local_status, "DeadEnd");  // it ended stopped at the closed end, not on time
  EXPECT_LT(wf.end_s - wf.start_s, 80.0);

  double sum_sq = 0.0, max_offset = 0.0, furthest_along_leg2 = -1e9;
  int n = 0;
  const Eigen::Vector2d u2(std::cos(kBend), std::sin(kBend));
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  for (const StateRow& row : r.rows) {
    if (row.segment != 2 || row.t_s < wf.start_s + 1.0) continue;
    const Eigen::Vector2d p = worldXy(row);
    const double offset = tunnelOffset(p);
    sum_sq += offset * offset;
    max_offset = std::max(max_offset, std::abs(offset));
    ++n;
    furthest_along_leg2 = std::max(furthest_along_leg2, (p - kBendAt).dot(u2));
    last = p;
    // The runner's offset from the world geometry agrees with this one.
    EXPECT_NEAR(row.offset_true_m, offset, 1e-6) << row.t_s;
  }
  ASSERT_GT(n, 100);
  const double rms = std::sqrt(sum_sq / n);
  const double to_end = (kEnd - last).dot(u2);
  std::printf(
      "wall_follow: lateral offset rms %.3f m, max %.3f m; mean speed %.2f m/s; %.1f m "
      "along the second leg; stopped %.2f m before the closed end after %.1f s\n",
      rms, max_offset, wf.mean_speed_m_s, furthest_along_leg2, to_end, wf.end_s - wf.start_s);
  EXPECT_LT(rms, 0.25);
  EXPECT_LT(max_offset, 0.6);
  EXPECT_GT(furthest_along_leg2, 8.0) << "it did not get through the bend";
  EXPECT_GT(to_end, 0.8) << "too close to the closed end";
  EXPECT_LT(to_end, 2.5) << "stopped too early";
  EXPECT_GT(wf.mean_speed_m_s, 0.6);
  EXPECT_NEAR(wf.rms_error, rms, 0.05);  // the runner's own figure, from the same geometry
}

TEST(FlyWallFollow, LocalHoverAfterTheStopDriftsLittle) {
  const FlyResult& r = wallFollow();
  ASSERT_GE(r.segments.size(), 4u);
  for (std::size_t i : {1u, 3u}) {
    const SegmentResult& s = r.segments[i];
    ASSERT_EQ(s.type, SegmentType::LocalHover);
    EXPECT_EQ(s.tracked, "horizontal drift (m)");
    EXPECT_LT(s.max_error, i == 1u ? 0.1 : 0.3) << s.label;
  }
}

TEST(FlyWallFollow, LeftWallModeHoldsItsDistanceAndADistanceGoalEndsTheSegment) {
  const FlyResult r = fly(inlineMission(
      "  - {type: takeoff, height_m: 1.5}\n"
      "  - {type: wall_follow, mode: left, wall_distance_m: 1.2, speed_m_s: 1.0, distance_m: 12}\n"
      "  - {type: local_hover, duration_s: 2}\n"));
  EXPECT_FALSE(r.crashed);
  ASSERT_EQ(r.segments.size(), 3u);
  const SegmentResult& wf = r.segments[1];
  EXPECT_TRUE(wf.completed);
  double start_x = std::nan(""), end_x = 0.0, sum = 0.0;
  int n = 0;
  for (const StateRow& row : r.rows) {
    if (row.segment != 1) continue;
    if (std::isnan(start_x)) start_x = worldXy(row).x();
    end_x = worldXy(row).x();
    if (row.t_s > wf.start_s + 4.0) {
      sum += tunnelOffset(worldXy(row));
      ++n;
    }
  }
  ASSERT_GT(n, 50);
  // 1.2 m from the left wall of a 4 m tunnel: 0.8 m left of the centre.
  EXPECT_NEAR(sum / n, 0.8, 0.15);
  EXPECT_NEAR(end_x - start_x, 12.0, 1.0);
  EXPECT_LT(wf.rms_error, 0.2);
}

TEST(FlyWallFollow, ThroughAStandingDustCloudItNeitherStopsNorLeavesTheCentre) {
  // The muck-pile cloud of tunnel_dust (density 0.7, 9-19 m down the tunnel) on the path: the
  // LiDAR sees spurious near returns and dropouts there, the VIO fails and the LIO takes over.
  const std::string text =
      "name: dusty_wall_follow\n"
      "world: ../worlds/test_tunnel.yaml\n"
      "start: {x_m: 5, y_m: 0}\n"
      "resiliency: {imu: {nominal_rate_hz: 200}, imu_rate_output: true}\n"
      "streams:\n"
      "  - {name: vio, rank: 0, nominal_rate_hz: 20, provides: [position, attitude, velocity]}\n"
      "  - {name: lio, rank: 1, nominal_rate_hz: 10, provides: [position, attitude, velocity]}\n"
      "emulated_streams:\n"
      "  - {name: vio, kind: vio}\n"
      "  - {name: lio, kind: lio}\n"
      "environment:\n"
      "  dust_clouds:\n"
      "    - {name: muck_pile, sphere: {center: [14, 0, 1.5], radius_m: 3.5, edge_m: 1.5},\n"
      "       hold_s: 1000, peak_density: 0.7}\n"
      "setpoints:\n"
      "  - {type: takeoff, height_m: 1.5}\n"
      "  - {type: wall_follow, speed_m_s: 1.0, distance_m: 16}\n"
      "  - {type: local_hover, duration_s: 2}\n";
  const FlyResult r = fly(parseFlyMission(text, kDir + "/dusty_wall_follow.yaml"));
  EXPECT_FALSE(r.crashed);
  ASSERT_EQ(r.segments.size(), 3u);
  const SegmentResult& wf = r.segments[1];
  EXPECT_TRUE(wf.completed);
  EXPECT_EQ(wf.local_status, "Following");  // it ended on its distance, never stopped
  double max_dust = 0.0, max_offset = 0.0, min_speed_in_dust = 1e9;
  for (const StateRow& row : r.rows) {
    if (row.segment != 1 || row.t_s < wf.start_s + 3.0) continue;
    max_dust = std::max(max_dust, row.dust_density);
    max_offset = std::max(max_offset, std::abs(tunnelOffset(worldXy(row))));
    if (row.dust_density > 0.5) {
      min_speed_in_dust = std::min(min_speed_in_dust, row.v_true.head<2>().norm());
    }
  }
  std::printf(
      "wall_follow in dust: max density %.2f, max offset %.3f m, min speed in it %.2f m/s\n",
      max_dust, max_offset, min_speed_in_dust);
  ASSERT_GT(max_dust, 0.6) << "the vehicle should have flown through the cloud";
  EXPECT_GT(min_speed_in_dust, 0.7);
  EXPECT_LT(max_offset, 0.3);
}

TEST(FlyLocalHover, HoversWithoutPositionAndNeedsNoLidar) {
  const FlyResult r =
      fly(inlineMission("  - {type: takeoff, height_m: 1.5}\n"
                        "  - {type: local_hover, duration_s: 6}\n"));
  EXPECT_FALSE(r.crashed);
  ASSERT_EQ(r.segments.size(), 2u);
  const SegmentResult& hover = r.segments[1];
  EXPECT_TRUE(hover.completed);
  EXPECT_EQ(hover.local_status, "Hovering");
  EXPECT_LT(hover.max_error, 0.1);
  // No wall_follow, no scans: the corridor columns stay empty.
  EXPECT_TRUE(std::isnan(r.rows.back().offset_true_m));
  EXPECT_TRUE(std::isnan(r.rows.back().free_ahead_est_m));
}

TEST(FlyWallFollow, DownTheRoughAditPastTheBendAndTheAlcoveAtOneAndAHalfMetresPerSecond) {
  const FlyMission m = loadFlyMission(kDir + "/adit_wall_follow.yaml");
  const sim::MineWorld world = sim::MineWorld::load(m.world_path);
  FlyRun run(m, world);
  run.runToEnd();
  const FlyResult r = run.result();
  EXPECT_FALSE(r.crashed);
  EXPECT_TRUE(r.landed);
  ASSERT_EQ(r.segments.size(), 4u);
  const SegmentResult& wf = r.segments[1];
  EXPECT_TRUE(wf.completed);
  EXPECT_EQ(wf.local_status, "Following");  // it ended on its distance
  // The start is at x = 40 facing along the adit's first leg (2.4 deg): the mission frame's x runs
  // along it; 150 m takes it past the alcove (x = 174 - 186).
  double furthest_x = 0.0;
  for (const StateRow& row : r.rows) furthest_x = std::max(furthest_x, 40.0 + row.p_true.x());
  std::printf(
      "adit wall_follow: offset from the centre line rms %.3f m, max %.3f m; mean speed "
      "%.2f m/s; reached x ~ %.1f\n",
      wf.rms_error, wf.max_error, wf.mean_speed_m_s, furthest_x);
  EXPECT_GT(furthest_x, 186.0);
  EXPECT_LT(wf.rms_error, 0.1);
  EXPECT_LT(wf.max_error, 0.4);
  EXPECT_GT(wf.mean_speed_m_s, 1.3);
}

}  // namespace
}  // namespace hero::fly
