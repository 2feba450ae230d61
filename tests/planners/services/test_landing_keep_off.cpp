// A blind attitude landing beside a wall, closed loop: the MobilityStack's attitudeLand() flying
// the FlightController on the simulated quadrotor in the test tunnel (walls at y = +-2 m, floor
// z = 0), the simulator's LiDAR scanning at 10 Hz. Nothing but the attitude is Good, and the
// attitude is 1 deg off level, so the level descent drifts towards the wall at y = 2, as one did
// 1.8 m into the wall in a deep-mine campaign run. The scans' pose is the estimate's (true
// position, the erroneous attitude).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "planners/services/mobility_stack.hpp"
#include "tests/controllers/closed_loop.hpp"
#include "tests/planners/local/scan_fixture.hpp"

namespace hero::planners {
namespace {

using controllers::test::Bench;
using Eigen::Vector3d;

struct Outcome {
  bool crashed = false;
  bool landed = false;
  double touchdown_y = std::numeric_limits<double>::quiet_NaN();
  double hardest_m_s = 0.0;
  double max_y = -std::numeric_limits<double>::infinity();  // nearest the wall
  double end_s = 0.0;                                       // of the landing (or the crash)
  // After the vehicle came nearest the wall: its fastest speed back across the tunnel, and the
  // nearest it came to the opposite wall (y = -2).
  double rebound_m_s = 0.0;
  double min_y_after = std::numeric_limits<double>::infinity();
};

struct Start {
  double y = 0.8;
  double height_m = 1.5;
  double roll_error_deg = 1.0;  // HeRO's roll error: the level descent drifts towards y = 2
  double sideways_m_s = 0.0;    // coasting towards the wall when the landing begins
};

Outcome blindLandingBesideTheWall(bool keep_off, double dust, const Start& start = {}) {
  const sim::MineWorld& tunnel = planners::test::world("test_tunnel");
  Bench b;
  b.quad = sim::Quadrotor(
      b.qp, sim::VehicleWorld{[&](double x, double y) { return tunnel.floorHeightAt(x, y); },
                              [&](const Vector3d& p) { return tunnel.isFree(p); }});
  b.s = b.quad.restingAt(10.0, start.y, 0.0);
  b.takeOffAndHover(start.height_m, 2.0);
  if (start.sideways_m_s > 0.0) {
    controllers::ControlSetpoint coast;
    coast.mode = controllers::ControlMode::Velocity;
    coast.velocity_m_s = {0.0, start.sideways_m_s, 0.0};
    b.run(coast, 1.5);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double roll_error_rad = start.roll_error_deg * std::numbers::pi / 180.0;
  b.perceive = [nan, roll_error_rad](const sim::QuadrotorState& q) {
    estimation::HeroState h = controllers::test::heroStateOf(q);
    h.q_world_body = q.q_world_body * Eigen::AngleAxisd(roll_error_rad, Vector3d::UnitX());
    h.p_world = q.p_world;  // dead-reckoned, not Good: only the scans' pose uses it
    h.v_body.setConstant(nan);
    h.height_m = nan;
    h.quality = {false, false, false, false, true};
    return h;
  };

  MobilityStackParams params;
  params.landing_keep_off_rock = keep_off;
  MobilityStack stack(params);
  planners::test::ScanRig rig(tunnel);
  stack.lander().attitudeLand();
  const TimeUs start_us = b.s.stamp_us;
  Outcome out;
  TimeUs last_touchdown_us = -1;
  controllers::ControlSetpoint sp;
  for (int tick = 0; tick < 20 * 250 && !b.s.crash && !(tick > 0 && stack.lander().landed());
       ++tick) {
    const estimation::HeroState seen = b.perceive(b.s);
    if (tick % 25 == 0) {
      const Eigen::Isometry3d T_true = Eigen::Translation3d(b.s.p_world) * b.s.q_world_body;
      const Eigen::Isometry3d T_seen = Eigen::Translation3d(seen.p_world) * seen.q_world_body;
      stack.onScan(rig.scan(T_true, dust, nullptr, b.s.stamp_us), T_seen * rig.extrinsic(),
                   b.s.stamp_us, false);
    }
    sp = stack.step(b.s.stamp_us, seen, b.fc.status());
    b.tick(sp);
    if (b.s.p_world.y() > out.max_y) {
      out.max_y = b.s.p_world.y();
      out.rebound_m_s = 0.0;
      out.min_y_after = b.s.p_world.y();
    }
    out.rebound_m_s = std::max(out.rebound_m_s, -b.s.v_world.y());
    out.min_y_after = std::min(out.min_y_after, b.s.p_world.y());
    if (b.s.last_touchdown && b.s.last_touchdown->stamp_us != last_touchdown_us) {
      last_touchdown_us = b.s.last_touchdown->stamp_us;
      if (std::isnan(out.touchdown_y)) out.touchdown_y = b.s.p_world.y();
      out.hardest_m_s = std::max(out.hardest_m_s, b.s.last_touchdown->vertical_speed_m_s);
    }
  }
  out.crashed = b.s.crash.has_value();
  out.end_s = toSeconds(b.s.stamp_us - start_us);
  out.landed = stack.lander().landed() && b.s.on_floor;
  return out;
}

TEST(LandingKeepOff, ABlindLandingDriftingTowardsAWallKeepsOffIt) {
  // Level only, as before the keep-off: into the wall.
  const Outcome level = blindLandingBesideTheWall(false, 0.0, Start{});
  std::printf("level only: crashed %d after %.1f s at y = %.2f m\n", level.crashed, level.end_s,
              level.max_y);
  EXPECT_TRUE(level.crashed || level.touchdown_y > 2.0 - 0.35) << "the scenario drifts to the wall";

  // From 1.2 m off the wall (outside the 1 m reach) and from 0.7 m (inside it from the start).
  for (const double start_y : {0.8, 1.3}) {
    for (const double dust : {0.0, 0.97}) {
      const Outcome kept = blindLandingBesideTheWall(true, dust, Start{.y = start_y});
      std::printf(
          "keep-off from y = %.1f, dust %.2f: crashed %d, landed %d after %.1f s, nearest the "
          "wall at y = %.2f m, touchdown at y = %.2f m, %.2f m/s\n",
          start_y, dust, kept.crashed, kept.landed, kept.end_s, kept.max_y, kept.touchdown_y,
          kept.hardest_m_s);
      EXPECT_FALSE(kept.crashed) << start_y << " " << dust;
      EXPECT_TRUE(kept.landed) << start_y << " " << dust;
      // The rotor guard (0.3 m) clear of the wall with room to spare, and a soft touchdown.
      EXPECT_LT(kept.max_y, 2.0 - 0.45) << start_y << " " << dust;
      EXPECT_LT(kept.hardest_m_s, 0.5) << start_y << " " << dust;
    }
  }
}

TEST(LandingKeepOff, AVehicleCoastingIntoTheWallIsStoppedAndDoesNotBounceAcrossTheTunnel) {
  // The landing begins at 2.5 m while the vehicle coasts towards the wall at 0.8 m/s (a velocity
  // lost mid-manoeuvre), with no attitude error: the keep-off has to stop it, and then let it go
  // back only slowly. A push that keeps accelerating it away for as long as the wall is near
  // throws it across the 4 m tunnel at the opposite wall, and back (campaign vio_only seed 6
  // bounced with a growing swing until it struck the wall at 1.3 m/s).
  Start start;
  start.y = -0.5;
  start.height_m = 2.5;
  start.roll_error_deg = 0.0;
  start.sideways_m_s = 0.8;
  for (const double dust : {0.0, 0.97}) {
    const Outcome o = blindLandingBesideTheWall(true, dust, start);
    std::printf(
        "coasting into the wall at 0.8 m/s, dust %.2f: crashed %d, landed %d after %.1f s, nearest "
        "the wall at y = %.2f m, back across at up to %.2f m/s, to y = %.2f m\n",
        dust, o.crashed, o.landed, o.end_s, o.max_y, o.rebound_m_s, o.min_y_after);
    EXPECT_FALSE(o.crashed) << dust;
    EXPECT_TRUE(o.landed) << dust;
    EXPECT_LT(o.max_y, 2.0 - 0.45) << dust;
    EXPECT_LT(o.rebound_m_s, 0.35) << dust;
    EXPECT_GT(o.min_y_after, -2.0 + 1.0) << dust << ": not thrown at the opposite wall";
  }
}

}  // namespace
}  // namespace hero::planners
