// HeRO's vote over redundant IMUs (estimation/checks/imu_vote.hpp, docs/resiliency_logic.md "IMU
// vote"): one IMU behaves as ImuHealth alone did; a dead IMU is left for the next good one with the
// pair's measured bias difference; three outvote one that drifts; two that disagree are reported
// and kept; in the logic, an outage of one of two IMUs leaves the attitude Good and continuous.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "estimation/checks/imu_vote.hpp"
#include "estimation/imu/so3.hpp"
#include "estimation/resiliency_logic.hpp"

using namespace hero::estimation;
using hero::TimeUs;

namespace {

constexpr TimeUs kPeriod = 5'000;  // 200 Hz

// The same motion for every IMU of one body: a slow wobble in rate and force.
ImuSample motion(TimeUs t) {
  const double s = hero::toSeconds(t);
  ImuSample m;
  m.stamp_us = t;
  m.gyro_rad_s = Eigen::Vector3d(0.2 * std::sin(1.3 * s), 0.15 * std::cos(0.7 * s), 0.1);
  m.accel_m_s2 = Eigen::Vector3d(0.5 * std::sin(0.9 * s), 0.3 * std::cos(1.1 * s), 9.81);
  return m;
}

ImuSample withBias(ImuSample m, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  m.gyro_rad_s += gyro;
  m.accel_m_s2 += accel;
  return m;
}

ImuThresholds thresholds(std::vector<std::string> names) {
  ImuThresholds t;
  t.enabled = true;
  t.sources = std::move(names);
  return t;
}

int countKind(const EventLog& log, EventKind kind, const std::string& subject = "") {
  int n = 0;
  for (const auto& e : log.events) n += e.kind == kind && (subject.empty() || e.stream == subject);
  return n;
}

}  // namespace

TEST(ImuVote, OneImuIsItsOwnHealthCheck) {
  ImuVote vote(thresholds({}));
  ASSERT_EQ(vote.size(), 1u);
  EXPECT_EQ(vote.name(0), "imu");
  EventLog log;
  TimeUs t = 0;
  for (; t <= 2'000'000; t += kPeriod) {
    EXPECT_TRUE(vote.addSample(0, motion(t)));
    vote.evaluate(t, log);
  }
  EXPECT_TRUE(vote.ok());
  ASSERT_EQ(log.events.size(), 1u);
  EXPECT_EQ(log.events[0].kind, EventKind::ImuHealth);
  EXPECT_EQ(log.events[0].stream, "imu");
  EXPECT_EQ(log.events[0].reason, "IMU good");
  // Silence: the rate check fails it; nothing to switch to.
  const ImuVote::Change c = vote.evaluate(t + 100'000, log);
  EXPECT_FALSE(c.changed);
  EXPECT_FALSE(vote.ok());
  ASSERT_EQ(log.events.size(), 2u);
  EXPECT_EQ(log.events[1].to, StreamState::Failed);
  EXPECT_NE(log.events[1].reason.find("rate"), std::string::npos) << log.events[1].reason;
}

TEST(ImuVote, LeavesADeadImuForTheNextWithThePairsBiasDifference) {
  const Eigen::Vector3d ga(0.004, -0.003, 0.002), aa(0.08, -0.05, 0.10);
  const Eigen::Vector3d gb(-0.003, 0.002, -0.004), ab(-0.06, 0.07, -0.08);
  ImuVote vote(thresholds({"a", "b"}));
  EventLog log;
  TimeUs t = 0;
  for (; t <= 10'000'000; t += kPeriod) {
    EXPECT_TRUE(vote.addSample(0, withBias(motion(t), ga, aa)));
    EXPECT_FALSE(vote.addSample(1, withBias(motion(t), gb, ab)));  // read, not integrated
    EXPECT_FALSE(vote.evaluate(t, log).changed);
  }
  EXPECT_EQ(vote.selected(), 0);
  // a stops: b takes over with b - a as the bias change.
  ImuVote::Change change;
  for (; t <= 10'200'000 && !change.changed; t += kPeriod) {
    vote.addSample(1, withBias(motion(t), gb, ab));
    change = vote.evaluate(t, log);
  }
  ASSERT_TRUE(change.changed);
  EXPECT_EQ(change.from, 0);
  EXPECT_EQ(change.to, 1);
  EXPECT_TRUE(change.offset_known);
  EXPECT_LT((change.gyro_delta_rad_s - (gb - ga)).norm(), 5e-4) << change.gyro_delta_rad_s;
  EXPECT_LT((change.accel_delta_m_s2 - (ab - aa)).norm(), 5e-3) << change.accel_delta_m_s2;
  EXPECT_TRUE(vote.ok());
  EXPECT_EQ(vote.selected(), 1);
  EXPECT_EQ(countKind(log, EventKind::ImuSwitch, "b"), 1);
  EXPECT_EQ(countKind(log, EventKind::ImuHealth, "a"), 2);  // good, then failed
  EXPECT_TRUE(vote.addSample(1, withBias(motion(t), gb, ab)));
  // a back: b stays (no switching back and forth).
  for (TimeUs end = t + 3'000'000; t <= end; t += kPeriod) {
    EXPECT_FALSE(vote.addSample(0, withBias(motion(t), ga, aa)));
    vote.addSample(1, withBias(motion(t), gb, ab));
    EXPECT_FALSE(vote.evaluate(t, log).changed);
  }
  EXPECT_TRUE(vote.good(0));
  EXPECT_EQ(vote.selected(), 1);
}

TEST(ImuVote, ThreeOutvoteOneWhoseReadingsDriftAwayWhileItsOwnChecksPass) {
  ImuVote vote(thresholds({"a", "b", "c"}));
  EventLog log;
  const Eigen::Vector3d drift(0.0, 0.0, 0.5);  // rad/s on a, from 3 s: a stuck axis
  ImuVote::Change change;
  TimeUs switched_us = -1;
  for (TimeUs t = 0; t <= 6'000'000; t += kPeriod) {
    const ImuSample m = motion(t);
    vote.addSample(0, t >= 3'000'000 ? withBias(m, drift, Eigen::Vector3d::Zero()) : m);
    vote.addSample(1, m);
    vote.addSample(2, m);
    const ImuVote::Change c = vote.evaluate(t, log);
    if (c.changed) {
      change = c;
      switched_us = t;
    }
  }
  ASSERT_TRUE(change.changed);
  EXPECT_EQ(change.from, 0);
  EXPECT_EQ(change.to, 1);
  // The low-pass settles in a few of its time constants, then the hold.
  EXPECT_GE(switched_us, 3'000'000 + 500'000);
  EXPECT_LE(switched_us, 3'000'000 + 800'000);
  EXPECT_FALSE(vote.good(0));
  EXPECT_TRUE(vote.good(1));
  EXPECT_TRUE(vote.good(2));
  bool named = false;
  for (const auto& e : log.events)
    named |= e.kind == EventKind::CheckFailed && e.stream == "a" &&
             e.reason.find("imu_vote") != std::string::npos;
  EXPECT_TRUE(named);
  // Its offset stopped counting while it was out: the switch carried the pair's bias difference
  // from before the drift (zero here), not the drift.
  EXPECT_LT(change.gyro_delta_rad_s.norm(), 0.05);
}

TEST(ImuVote, TwoThatDisagreeAreReportedOnceAndTheSelectedIsKept) {
  ImuVote vote(thresholds({"a", "b"}));
  EventLog log;
  for (TimeUs t = 0; t <= 5'000'000; t += kPeriod) {
    const ImuSample m = motion(t);
    vote.addSample(0, m);
    vote.addSample(1, t >= 2'000'000
                          ? withBias(m, Eigen::Vector3d::Zero(), Eigen::Vector3d(3.0, 0.0, 0.0))
                          : m);
    EXPECT_FALSE(vote.evaluate(t, log).changed);
  }
  EXPECT_EQ(vote.selected(), 0);
  EXPECT_TRUE(vote.good(0));
  EXPECT_TRUE(vote.good(1));  // nobody can tell
  int reports = 0;
  for (const auto& e : log.events) reports += e.reason.find("disagree") != std::string::npos;
  EXPECT_EQ(reports, 1);
}

TEST(ImuVote, ConfigNamesTheImusAndRefusesBadLists) {
  const auto parse = [](const std::string& imu) {
    return parseResiliencyConfig(
        YAML::Load("resiliency:\n  imu: " + imu + "\nstreams:\n  - {name: vio}\n"), "cfg.yaml", {});
  };
  const ResiliencyConfig c = parse("{sources: [hero_a, hero_b, fcu], vote_hold_s: 0.25}");
  EXPECT_EQ(c.imu.sources, (std::vector<std::string>{"hero_a", "hero_b", "fcu"}));
  EXPECT_DOUBLE_EQ(c.imu.vote_hold_s, 0.25);
  const auto error = [&](const std::string& imu) {
    try {
      parse(imu);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{sources: [a, a]}").find("duplicate IMU name 'a'"), std::string::npos);
  EXPECT_NE(error("{sources: [a, b, c, d, e]}").find("1 to 4"), std::string::npos);
  EXPECT_NE(error("{sources: []}").find("cfg.yaml:2"), std::string::npos);
  EXPECT_NE(error("{sources: a}").find("sources"), std::string::npos);
}

namespace {

// A level vehicle turning slowly about z, a VIO-like pose stream at 20 Hz and two IMUs.
struct TwoImuRig {
  explicit TwoImuRig(std::vector<std::string> imus) : logic(config(std::move(imus))) {}
  static ResiliencyConfig config(std::vector<std::string> imus) {
    ResiliencyConfig c;
    StreamConfig vio;
    vio.name = "vio";
    vio.provides = kPosition | kAttitude | kBodyVelocity | kAngularRate;
    vio.reinit.probation_s = 1.0;
    c.streams.push_back(vio);
    c.imu.enabled = true;
    c.imu.sources = std::move(imus);
    c.imu_rate_output = true;
    return c;
  }
  static constexpr double kYawRate = 0.1;
  void run(TimeUs end, bool a_alive, const std::function<void(const HeroState&)>& observe) {
    for (; t <= end; t += kPeriod) {
      ImuSample m;
      m.stamp_us = t;
      m.gyro_rad_s = Eigen::Vector3d(0, 0, kYawRate);
      m.accel_m_s2 = Eigen::Vector3d(0, 0, 9.81);
      if (a_alive)
        logic.addImu(0, withBias(m, Eigen::Vector3d(0, 0, 0.01), Eigen::Vector3d::Zero()));
      if (logic.imuSourceCount() > 1)
        logic.addImu(1, withBias(m, Eigen::Vector3d(0, 0, -0.01), Eigen::Vector3d::Zero()));
      if (t % 50'000 == 0 && t > 0) {
        OdometrySample s;
        s.stamp_us = t;
        s.fields = kPosition | kAttitude | kBodyVelocity | kAngularRate;
        s.p_world = Eigen::Vector3d(1, 2, 1);
        s.q_world_body = so3::yawRotation(kYawRate * hero::toSeconds(t));
        s.omega_body = Eigen::Vector3d(0, 0, kYawRate);
        logic.addOdometry(0, s);
      }
      observe(logic.update(t));
    }
  }
  ResiliencyLogic logic;
  TimeUs t = 0;
};

}  // namespace

TEST(ImuVote, InTheLogicAnOutageOfOneOfTwoImusLeavesTheAttitudeGoodAndSmooth) {
  TwoImuRig rig({"a", "b"});
  ASSERT_EQ(rig.logic.imuSourceCount(), 2);
  EXPECT_EQ(rig.logic.imuSourceIndex("b"), 1);
  rig.run(10'000'000, true, [](const HeroState&) {});
  ASSERT_TRUE(rig.logic.state().quality.att);
  double prev_yaw = so3::headingOf(rig.logic.state().q_world_body);
  bool always_good = true;
  double worst_step = 0.0, worst_rate_error = 0.0;
  rig.run(14'000'000, false, [&](const HeroState& s) {
    always_good &= s.quality.att && s.quality.p;
    const double yaw = so3::headingOf(s.q_world_body);
    worst_step = std::max(worst_step, std::abs(std::remainder(yaw - prev_yaw, 2.0 * M_PI)));
    prev_yaw = yaw;
    worst_rate_error = std::max(worst_rate_error, std::abs(s.omega_body.z() - TwoImuRig::kYawRate));
  });
  EXPECT_TRUE(always_good);
  EXPECT_LT(worst_step, 0.01);         // 0.1 rad/s x 5 ms = 0.0005 rad per update, no kick
  EXPECT_LT(worst_rate_error, 0.005);  // the 0.02 rad/s bias difference carried over
  int switches = 0;
  for (const auto& e : rig.logic.events())
    switches += e.kind == EventKind::ImuSwitch && e.stream == "b";
  EXPECT_EQ(switches, 1);
}

TEST(ImuVote, InTheLogicTheOnlyImuLostLeavesTheAttitudeBad) {
  TwoImuRig rig({"a"});
  rig.run(10'000'000, true, [](const HeroState&) {});
  ASSERT_TRUE(rig.logic.state().quality.att);
  rig.run(11'000'000, false, [](const HeroState&) {});
  EXPECT_FALSE(rig.logic.state().quality.att);
}
