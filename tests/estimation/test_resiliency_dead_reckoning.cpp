// Dead reckoning while no stream is selected (docs/resiliency_logic.md, Continuity and The quality
// vector): with a Healthy velocity source the position integrates its velocity; without one the
// velocity it had decays instead of being held; at rest on the ground (setAtRest) the position is
// pinned; and with imu_rate_output, a stream selected again after such a time is not replaced by
// the filter's drifted position before the filter has fused a pose again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

#include "estimation/resiliency_logic.hpp"

using namespace hero::estimation;
using hero::TimeUs;

namespace {

constexpr TimeUs kImuPeriod = 5'000;      // 200 Hz
constexpr TimeUs kStreamPeriod = 50'000;  // 20 Hz, both streams
constexpr double kGravity = 9.81;

// A vehicle standing still at `kRestPosition` (level, heading along x) with a VIO-like pose stream
// ("vio") and, optionally, an optical-flow-like velocity stream ("flow"), plus a 200 Hz IMU.
const Eigen::Vector3d kRestPosition(1.0, 2.0, 1.0);

struct Rig {
  Rig(bool with_flow, bool imu_rate_output,
      double bias_rollback_s = ImuThresholds{}.bias_rollback_s)
      : logic(config(with_flow, imu_rate_output, bias_rollback_s)) {
    vio = logic.streamIndex("vio");
    flow = logic.streamIndex("flow");
  }

  static ResiliencyConfig config(bool with_flow, bool imu_rate_output, double bias_rollback_s) {
    ResiliencyConfig c;
    StreamConfig vio;
    vio.name = "vio";
    vio.rank = 0;
    vio.provides = kPosition | kAttitude | kBodyVelocity | kAngularRate;
    vio.reinit.probation_s = 1.0;
    c.streams.push_back(vio);
    if (with_flow) {
      StreamConfig flow;
      flow.name = "flow";
      flow.rank = 1;
      flow.provides = kBodyVelocity | kHeight | kVerticalVelocity;
      flow.reinit.probation_s = 1.0;
      c.streams.push_back(flow);
    }
    c.imu.enabled = true;
    c.imu.bias_rollback_s = bias_rollback_s;
    c.imu_rate_output = imu_rate_output;
    return c;
  }

  // Steps time in IMU periods up to `end`: IMU sample, stream samples when due, update; `observe`
  // sees every state update() returns.
  void run(TimeUs end, const std::function<void(const HeroState&)>& observe = {}) {
    for (; t_us <= end; t_us += kImuPeriod) {
      if (imu_publishing) {
        ImuSample imu;
        imu.stamp_us = t_us;
        imu.accel_m_s2 = Eigen::Vector3d(0, 0, kGravity) + accel_bias;
        logic.addImu(imu);
      }
      if (t_us >= kStreamsStartUs && t_us % kStreamPeriod == 0 && vio_publishing) {
        OdometrySample s;
        s.stamp_us = t_us;
        s.fields = kPosition | kAttitude | kBodyVelocity | kAngularRate;
        s.p_world = vio_origin + kRestPosition + vio_velocity * hero::toSeconds(t_us);
        s.v_body = vio_velocity;  // level, heading along x: body = world
        if (vio_error) {
          const auto [dp, dv] = vio_error(t_us);
          s.p_world += dp;
          s.v_body += dv;
        }
        s.reset_counter = vio_reset_counter;
        logic.addOdometry(vio, s);
      }
      if (flow >= 0 && t_us >= kStreamsStartUs && t_us % kStreamPeriod == kStreamPeriod / 2) {
        OdometrySample s;
        s.stamp_us = t_us;
        s.fields = kBodyVelocity | kHeight | kVerticalVelocity;
        s.v_body = flow_v_body;
        s.height_m = kRestPosition.z();
        s.vz_m_s = 0.0;
        logic.addOdometry(flow, s);
      }
      const HeroState& st = logic.update(t_us);
      if (st.quality.p) last_good = st;
      if (observe) observe(st);
    }
  }

  // Runs the fault-free start (vio selected, the filter has learnt the IMU at rest), then stops
  // vio and from then on applies `bias` to the accelerometer, for `bad_for` after vio went Bad
  // (`observe` sees the states of that time).
  void loseVio(const Eigen::Vector3d& bias, TimeUs bad_for,
               const std::function<void(const HeroState&)>& observe = {}) {
    run(6'000'000);
    ASSERT_TRUE(logic.state().quality.p);
    ASSERT_EQ(logic.state().selected, vio);
    vio_publishing = false;
    accel_bias = bias;
    while (logic.state().quality.p && t_us < 7'000'000) run(t_us);
    ASSERT_FALSE(logic.state().quality.p);
    at_loss = last_good;
    run(t_us + bad_for, [&](const HeroState& st) {
      EXPECT_FALSE(st.quality.p);
      EXPECT_TRUE(st.quality.att);
      if (observe) observe(st);
    });
  }

  static constexpr TimeUs kStreamsStartUs = 1'000'000;  // the IMU runs from t = 0

  ResiliencyLogic logic;
  int vio = -1;
  int flow = -1;
  TimeUs t_us = 0;
  bool vio_publishing = true;
  bool imu_publishing = true;
  std::uint32_t vio_reset_counter = 0;
  Eigen::Vector3d vio_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d vio_velocity = Eigen::Vector3d::Zero();  // world, constant
  Eigen::Vector3d flow_v_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  // A failing vio's error (position, velocity) at a time, when set.
  std::function<std::pair<Eigen::Vector3d, Eigen::Vector3d>(TimeUs)> vio_error;
  HeroState last_good;  // the last state with p Good
  HeroState at_loss;    // last_good when vio went Bad
};

constexpr TimeUs kBadFor = 10'000'000;
// Accelerometer bias once vio is lost. Integrated twice it would be 0.5 * 0.2 * 10^2 = 10 m in 10
// s; the filter's gravity update takes part of it for a tilt, and its IMU-only position still
// drifts metres (about 2.7 m here), far beyond what the velocity source's dead reckoning allows.
const Eigen::Vector3d kAccelBias(0.2, 0.0, 0.0);

}  // namespace

TEST(ResiliencyDeadReckoning, StandingStillWithAVelocitySourceThePositionDoesNotDriftWithTheImu) {
  Rig rig(/*with_flow=*/true, /*imu_rate_output=*/false);
  ASSERT_NO_FATAL_FAILURE(rig.loseVio(kAccelBias, kBadFor));
  const HeroState& st = rig.logic.state();
  EXPECT_TRUE(st.quality.vxy);  // flow is the velocity source
  EXPECT_EQ(st.streams[static_cast<std::size_t>(rig.flow)].state, StreamState::Healthy);
  EXPECT_LT((rig.at_loss.p_world - kRestPosition).norm(), 0.02);
  const double moved = (st.p_world - rig.at_loss.p_world).norm();
  RecordProperty("moved_m", std::to_string(moved));
  EXPECT_LT(moved, 0.03);
}

TEST(ResiliencyDeadReckoning,
     WithAVelocitySourceThePositionIntegratesItsVelocityRotatedToTheWorld) {
  Rig rig(/*with_flow=*/true, /*imu_rate_output=*/false);
  rig.run(6'000'000);
  const Eigen::Vector3d v_body(0.5, 0.0, 0.0);  // level, heading x: 0.5 m/s along world x
  rig.flow_v_body = v_body;
  // p += R v dt with R the filter's attitude at each step (the accelerometer bias tilts it by
  // about bias / g, so a little of the motion goes into z).
  Eigen::Vector3d integrated = Eigen::Vector3d::Zero();
  TimeUs prev_us = 0;
  rig.loseVio(kAccelBias, kBadFor, [&](const HeroState& st) {
    if (prev_us == 0) prev_us = rig.at_loss.stamp_us;
    integrated += st.q_world_body * v_body * hero::toSeconds(st.stamp_us - prev_us);
    prev_us = st.stamp_us;
  });
  ASSERT_FALSE(HasFatalFailure());
  const HeroState& st = rig.logic.state();
  EXPECT_TRUE(st.quality.vxy);
  EXPECT_EQ(st.streams[static_cast<std::size_t>(rig.flow)].state, StreamState::Healthy);
  const double dt = hero::toSeconds(st.stamp_us - rig.at_loss.stamp_us);
  EXPECT_GT(dt, 9.9);
  const Eigen::Vector3d moved = st.p_world - rig.at_loss.p_world;
  RecordProperty("moved_x_m", std::to_string(moved.x()));
  RecordProperty("moved_z_m", std::to_string(moved.z()));
  EXPECT_LT((moved - integrated).norm(), 0.01);
  EXPECT_NEAR(moved.x(), 0.5 * dt, 0.05);
  EXPECT_NEAR(moved.y(), 0.0, 0.05);
  EXPECT_LT(std::abs(moved.z()), 0.25);  // tilt well under 0.05 rad
}

TEST(ResiliencyDeadReckoning, WithoutAVelocitySourceTheImuBiasDoesNotDriftThePosition) {
  // Standing still when the last velocity source is lost: the IMU-only velocity would run away
  // with the accelerometer bias (the filter's own position drifts metres); the output's does not.
  Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false);
  ASSERT_NO_FATAL_FAILURE(rig.loseVio(kAccelBias, kBadFor));
  const HeroState& st = rig.logic.state();
  EXPECT_FALSE(st.quality.vxy);
  const Eigen::Vector3d moved = st.p_world - rig.at_loss.p_world;
  RecordProperty("moved_m", std::to_string(moved.norm()));
  EXPECT_LT(moved.norm(), 0.05);
}

TEST(ResiliencyDeadReckoning, WithoutAVelocitySourceTheLastVelocityDecaysInsteadOfBeingHeld) {
  // Flying at 1 m/s along x when the pose stream is lost (the IMU sees no acceleration): held,
  // the output would fly on 10 m in 10 s; it decays with dead_reckoning_decay_s (2 s).
  Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false);
  rig.vio_velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
  ASSERT_NO_FATAL_FAILURE(rig.loseVio(Eigen::Vector3d::Zero(), kBadFor));
  const HeroState& st = rig.logic.state();
  const Eigen::Vector3d moved = st.p_world - rig.at_loss.p_world;
  RecordProperty("moved_x_m", std::to_string(moved.x()));
  EXPECT_NEAR(moved.x(), 2.0, 0.3);  // 1 m/s x 2 s x (1 - e^-5)
  EXPECT_LT(st.v_body.norm(), 0.05);
}

TEST(ResiliencyDeadReckoning, AFailedStreamsLastWindowDoesNotStayInTheImuBiases) {
  // Standing still on an accelerometer with a +0.08 m/s^2 z bias, which the filter learns from
  // vio. Then vio fails slowly: for 1 s it reports the vehicle sinking at 0.3 m/s^2, then it stops
  // (a rate gap fails it). The filter explains that sinking with its z accelerometer bias; kept,
  // the output's vertical acceleration reads that error from then on, and an attitude landing
  // integrating it descends ever faster (the campaign's VIO-only seed 11 touched down at 0.66 m/s,
  // seed 15 crashed). With the biases rolled back (imu.bias_rollback_s) it reads the vehicle's.
  for (const double rollback_s : {0.0, 2.0}) {
    Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false, rollback_s);
    rig.accel_bias = Eigen::Vector3d(0.0, 0.0, 0.08);
    rig.run(8'000'000);
    ASSERT_EQ(rig.logic.state().selected, rig.vio);
    const double before = rig.logic.state().a_body.z();
    constexpr TimeUs kSinkFromUs = 8'000'000;
    rig.vio_error = [](TimeUs t) {
      const double s = hero::toSeconds(t - kSinkFromUs);
      return std::pair(Eigen::Vector3d(0, 0, -0.15 * s * s), Eigen::Vector3d(0, 0, -0.3 * s));
    };
    rig.run(9'000'000);
    rig.vio_publishing = false;
    rig.run(11'000'000);
    const HeroState& st = rig.logic.state();
    ASSERT_EQ(st.selected, -1) << "vio failed";
    ASSERT_TRUE(st.quality.att);
    std::printf(
        "rollback %.1f s: vertical acceleration at rest %.4f m/s^2 before vio failed, %.4f "
        "after\n",
        rollback_s, before, st.a_body.z());
    EXPECT_LT(std::abs(before), 0.02);
    if (rollback_s > 0.0) {
      EXPECT_LT(std::abs(st.a_body.z()), 0.02);
    } else {
      EXPECT_GT(std::abs(st.a_body.z()), 0.05) << "the failing window moved the bias";
    }
  }
}

TEST(ResiliencyDeadReckoning, AtRestOnTheGroundThePositionIsPinned) {
  // The pose stream is lost while the vehicle still moves at 1 m/s (a touchdown sliding on, say);
  // once it reports being at rest on the ground, the dead-reckoned position stops at once and the
  // velocity is zero — else it would coast on for another ~2 m.
  for (const bool at_rest : {false, true}) {
    Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false);
    rig.vio_velocity = Eigen::Vector3d(1.0, 0.0, 0.0);
    ASSERT_NO_FATAL_FAILURE(rig.loseVio(Eigen::Vector3d::Zero(), 100'000));
    rig.logic.setAtRest(at_rest);
    const Eigen::Vector3d landed_at = rig.logic.state().p_world;
    rig.run(rig.t_us + 18'000'000);
    const HeroState& st = rig.logic.state();
    const double moved = (st.p_world - landed_at).norm();
    RecordProperty(at_rest ? "moved_at_rest_m" : "moved_not_at_rest_m", std::to_string(moved));
    if (at_rest) {
      EXPECT_LT(moved, 1e-9);
      EXPECT_LT(st.v_body.norm(), 1e-9);
    } else {
      EXPECT_GT(moved, 1.5);
    }
  }
}

TEST(ResiliencyDeadReckoning, AStreamSelectedAgainAfterDeadReckoningContinuesWithoutASpike) {
  Rig rig(/*with_flow=*/true, /*imu_rate_output=*/true);
  ASSERT_NO_FATAL_FAILURE(rig.loseVio(kAccelBias, kBadFor));
  const Eigen::Vector3d before = rig.at_loss.p_world;
  // vio re-initialised by itself: a new origin, the reset counter bumped.
  rig.vio_reset_counter = 1;
  rig.vio_origin = Eigen::Vector3d(-30.0, 12.0, 2.0);
  rig.vio_publishing = true;
  bool selected_again = false;
  double max_offset = 0.0;
  int good_updates = 0;
  rig.run(rig.t_us + 5'000'000, [&](const HeroState& st) {
    selected_again |= st.quality.p;
    if (!selected_again) return;
    EXPECT_TRUE(st.quality.p);
    ++good_updates;
    max_offset = std::max(max_offset, (st.p_world - before).norm());
  });
  ASSERT_TRUE(selected_again);
  EXPECT_EQ(rig.logic.state().selected, rig.vio);
  EXPECT_GT(good_updates, 100);
  RecordProperty("max_offset_m", std::to_string(max_offset));
  EXPECT_LT(max_offset, 0.2);
}

// Nothing tracks the motion while the IMU and the only pose stream are both away: the position
// when the stream is back is a guess, and HeRO says so (HeroState::frame_breaks), so a map built
// before is not trusted with it. With dead reckoning on a velocity source bridging the loss, the
// frame holds.
TEST(ResiliencyDeadReckoning, AStreamBackAfterATimeWithNothingTrackingTheMotionBreaksTheFrame) {
  Rig rig(/*with_flow=*/false, /*imu_rate_output=*/true);
  rig.run(6'000'000);
  ASSERT_TRUE(rig.logic.state().quality.p);
  EXPECT_EQ(rig.logic.state().frame_breaks, 0u);
  rig.vio_publishing = false;
  rig.imu_publishing = false;
  rig.run(9'000'000);
  EXPECT_FALSE(rig.logic.state().quality.att);
  rig.vio_publishing = true;
  rig.imu_publishing = true;
  rig.vio_reset_counter = 1;
  rig.vio_origin = Eigen::Vector3d(-30.0, 12.0, 2.0);
  rig.run(15'000'000);
  ASSERT_TRUE(rig.logic.state().quality.p);
  EXPECT_EQ(rig.logic.state().frame_breaks, 1u);
  // The break is an event too, naming the stream and why.
  int named = 0;
  for (const auto& e : rig.logic.events()) {
    named += e.kind == EventKind::Frame && e.stream == "vio" &&
             e.reason.find("position frame broke (1 so far): nothing tracked the motion") == 0;
  }
  EXPECT_EQ(named, 1);

  Rig bridged(/*with_flow=*/true, /*imu_rate_output=*/true);
  ASSERT_NO_FATAL_FAILURE(bridged.loseVio(Eigen::Vector3d::Zero(), 3'000'000));
  bridged.vio_publishing = true;
  bridged.vio_reset_counter = 1;
  bridged.vio_origin = Eigen::Vector3d(-30.0, 12.0, 2.0);
  bridged.run(bridged.t_us + 6'000'000);
  ASSERT_TRUE(bridged.logic.state().quality.p);
  EXPECT_GE(bridged.logic.state().reanchors, 1u);
  EXPECT_EQ(bridged.logic.state().frame_breaks, 0u);
}

TEST(ResiliencyDeadReckoning, AStreamBackAfterLongBlindDeadReckoningBreaksTheFrame) {
  // No velocity source, 10 s of dead reckoning on a decayed velocity: the position is a guess by
  // then, so the re-initialised stream starts a new frame. Landed (at rest) it is not a guess.
  for (const bool at_rest : {false, true}) {
    Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false);
    ASSERT_NO_FATAL_FAILURE(rig.loseVio(Eigen::Vector3d::Zero(), 1'000'000));
    rig.logic.setAtRest(at_rest);
    rig.run(rig.t_us + 9'000'000);
    rig.vio_publishing = true;
    rig.vio_reset_counter = 1;
    rig.vio_origin = Eigen::Vector3d(-30.0, 12.0, 2.0);
    rig.run(rig.t_us + 5'000'000);
    ASSERT_TRUE(rig.logic.state().quality.p);
    EXPECT_EQ(rig.logic.state().frame_breaks, at_rest ? 0u : 1u) << "at rest: " << at_rest;
  }
  // A short blind stretch (within dead_reckoning_decay_s + 1 s) is bridged.
  Rig rig(/*with_flow=*/false, /*imu_rate_output=*/false);
  ASSERT_NO_FATAL_FAILURE(rig.loseVio(Eigen::Vector3d::Zero(), 1'500'000));
  rig.vio_publishing = true;
  rig.vio_reset_counter = 1;
  rig.run(rig.t_us + 5'000'000);
  ASSERT_TRUE(rig.logic.state().quality.p);
  EXPECT_EQ(rig.logic.state().frame_breaks, 0u);
}
