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
};

Outcome blindLandingBesideTheWall(bool keep_off, double dust, double start_y = 0.8) {
  const sim::MineWorld& tunnel = planners::test::world("test_tunnel");
  Bench b;
  b.quad = sim::Quadrotor(
      b.qp, sim::VehicleWorld{[&](double x, double y) { return tunnel.floorHeightAt(x, y); },
                              [&](const Vector3d& p) { return tunnel.isFree(p); }});
  b.s = b.quad.restingAt(10.0, start_y, 0.0);
  b.takeOffAndHover(1.5, 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  b.perceive = [nan](const sim::QuadrotorState& q) {
    estimation::HeroState h = controllers::test::heroStateOf(q);
    h.q_world_body =
        q.q_world_body * Eigen::AngleAxisd(std::numbers::pi / 180.0, Vector3d::UnitX());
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
    out.max_y = std::max(out.max_y, b.s.p_world.y());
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
  const Outcome level = blindLandingBesideTheWall(false, 0.0);
  std::printf("level only: crashed %d after %.1f s at y = %.2f m\n", level.crashed, level.end_s,
              level.max_y);
  EXPECT_TRUE(level.crashed || level.touchdown_y > 2.0 - 0.35) << "the scenario drifts to the wall";

  // From 1.2 m off the wall (outside the 1 m reach) and from 0.7 m (inside it from the start).
  for (const double start_y : {0.8, 1.3}) {
    for (const double dust : {0.0, 0.97}) {
      const Outcome kept = blindLandingBesideTheWall(true, dust, start_y);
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

}  // namespace
}  // namespace hero::planners
