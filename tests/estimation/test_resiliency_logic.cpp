#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimation/resiliency_logic.hpp"
#include "estimation/stamped_pose.hpp"

using namespace hero::estimation;
using hero::TimeUs;

namespace {

constexpr TimeUs kPeriod = 50'000;

StampedPose truth(TimeUs t) {
  const double s = hero::toSeconds(t);
  return StampedPose{
      t, Eigen::Vector3d(2.0 * std::cos(0.3 * s), 2.0 * std::sin(0.3 * s), 1.0 + 0.1 * std::sin(s)),
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * s + 1.57, Eigen::Vector3d::UnitZ()))};
}

ResiliencyConfig config(std::size_t n) {
  ResiliencyConfig c;
  for (std::size_t i = 0; i < n; ++i) {
    StreamConfig s;
    s.name = "s" + std::to_string(i);
    s.rank = static_cast<int>(i);
    s.reinit.probation_s = 1.0;
    c.streams.push_back(s);
  }
  return c;
}

// Drives a logic with n pose streams in their own frames; hooks let a test alter samples.
struct Scenario {
  explicit Scenario(ResiliencyConfig c) : logic(std::move(c)), n(logic.streamCount()) {
    for (int i = 0; i < n; ++i) {
      frames_q.emplace_back(Eigen::AngleAxisd(0.4 * i, Eigen::Vector3d::UnitZ()));
      frames_t.emplace_back(3.0 * i, -1.0 * i, 0.0);
      resets.push_back(0);
    }
  }
  OdometrySample sample(int i, TimeUs t) {
    const StampedPose p = truth(t);
    OdometrySample s;
    s.stamp_us = t;
    s.fields = kPosition | kAttitude;
    s.p_world = frames_q[static_cast<std::size_t>(i)] * p.p +
                frames_t[static_cast<std::size_t>(i)] +
                Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    s.q_world_body = frames_q[static_cast<std::size_t>(i)] * p.q;
    s.reset_counter = resets[static_cast<std::size_t>(i)];
    return s;
  }
  // Runs until `end`, calling `alter(i, t, sample) -> bool publish` for every sample.
  template <typename Alter>
  void run(TimeUs end, Alter alter) {
    for (; t_us <= end; t_us += kPeriod) {
      for (int i = 0; i < n; ++i) {
        const TimeUs ts = t_us + 3'000 * i;  // streams are not synchronised
        OdometrySample s = sample(i, ts);
        if (alter(i, ts, s)) logic.addOdometry(i, s);
        const HeroState& st = logic.update(ts);
        record(st);
      }
    }
  }
  void run(TimeUs end) {
    run(end, [](int, TimeUs, OdometrySample&) { return true; });
  }
  void record(const HeroState& st) {
    if (st.valid && st.stamp_us != last_out_stamp) {
      if (last_out_stamp != 0) {
        const double true_step = (truth(st.stamp_us).p - truth(last_out_stamp).p).norm();
        max_step_error =
            std::max(max_step_error, std::abs((st.p_world - last_out_p).norm() - true_step));
      }
      last_out_stamp = st.stamp_us;
      last_out_p = st.p_world;
    }
    for (const auto& e : logic.events()) events.push_back(e);
    for (const auto& r : logic.reinitRequests()) requests.push_back(r);
    logic.clearEvents();
    logic.clearReinitRequests();
  }
  int count(EventKind k) const {
    int c = 0;
    for (const auto& e : events) c += e.kind == k;
    return c;
  }
  const ResiliencyEvent* first(EventKind k, const std::string& stream) const {
    for (const auto& e : events) {
      if (e.kind == k && e.stream == stream) return &e;
    }
    return nullptr;
  }

  ResiliencyLogic logic;
  int n;
  std::vector<Eigen::Quaterniond> frames_q;
  std::vector<Eigen::Vector3d> frames_t;
  std::vector<std::uint32_t> resets;
  std::mt19937 rng{42};
  std::normal_distribution<double> noise{0.0, 0.002};
  TimeUs t_us = 1'000'000;
  TimeUs last_out_stamp = 0;
  Eigen::Vector3d last_out_p = Eigen::Vector3d::Zero();
  double max_step_error = 0.0;
  std::vector<ResiliencyEvent> events;
  std::vector<ReinitRequest> requests;
};

}  // namespace

TEST(ResiliencyLogic, FaultFreeStreamsBecomeHealthyWithoutAlarms) {
  Scenario sc(config(3));
  sc.run(20'000'000);
  const HeroState& st = sc.logic.state();
  EXPECT_TRUE(st.valid);
  EXPECT_EQ(st.selected, 0);
  for (const auto& s : st.streams) EXPECT_EQ(s.state, StreamState::Healthy);
  EXPECT_EQ(sc.count(EventKind::Switch), 1);  // the initial selection only
  EXPECT_EQ(sc.count(EventKind::CheckFailed), 0);
  EXPECT_TRUE(sc.requests.empty());
  EXPECT_EQ(st.quality, (QualityVector{true, true, true, true, true}));
  EXPECT_LT(sc.max_step_error, 0.01);
}

TEST(ResiliencyLogic, NoStreamIsSelectedBeforeProbationEnds) {
  Scenario sc(config(2));
  sc.run(1'900'000);  // probation is 1 s from the first sample at t = 1 s
  EXPECT_FALSE(sc.logic.state().valid);
  EXPECT_EQ(sc.logic.state().selected, -1);
  EXPECT_FALSE(sc.logic.state().quality.p);
}

TEST(ResiliencyLogic, GapOnSelectedStreamIsDetectedWithinThreePeriodsAndSwitchesContinuously) {
  Scenario sc(config(3));
  sc.run(5'000'000);
  const TimeUs gap_start = sc.t_us;
  sc.run(9'000'000, [&](int i, TimeUs t, OdometrySample&) {
    return !(i == 0 && t >= gap_start && t < gap_start + 2'000'000);
  });
  const ResiliencyEvent* failed = sc.first(EventKind::CheckFailed, "s0");
  ASSERT_NE(failed, nullptr);
  EXPECT_NE(failed->reason.find("gap"), std::string::npos);
  EXPECT_LE(failed->stamp_us - gap_start, 3 * kPeriod);
  const ResiliencyEvent* sw = sc.first(EventKind::Switch, "s1");
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sc.logic.state().selected, 1);
  ASSERT_FALSE(sc.requests.empty());
  EXPECT_EQ(sc.requests[0].stream, "s0");
  EXPECT_LT(sc.max_step_error, 0.01);
}

TEST(ResiliencyLogic, JumpFailsTheStreamAtTheSampleThatCarriesIt) {
  Scenario sc(config(3));
  sc.run(5'000'000);
  const TimeUs jump_at = sc.t_us + 1'000;  // s1's sample of the next step
  sc.run(6'000'000, [&](int i, TimeUs t, OdometrySample& s) {
    if (i == 1 && t >= jump_at) s.p_world.x() += 0.5;
    return true;
  });
  const ResiliencyEvent* failed = sc.first(EventKind::CheckFailed, "s1");
  ASSERT_NE(failed, nullptr);
  EXPECT_EQ(failed->stamp_us, jump_at + 2'000);
  EXPECT_NE(failed->reason.find("jump"), std::string::npos);
  EXPECT_EQ(sc.logic.state().selected, 0);  // not the selected stream: no switch
}

TEST(ResiliencyLogic, ReinitializedStreamRestartsAtItsOriginAndReturnsThroughProbation) {
  Scenario sc(config(2));
  sc.run(5'000'000);
  const TimeUs gap_start = sc.t_us;
  bool reset_done = false;
  sc.run(12'000'000, [&](int i, TimeUs t, OdometrySample& s) {
    if (i != 0 || t < gap_start) return true;
    if (!sc.requests.empty() && !reset_done && t > sc.requests[0].stamp_us + 300'000) {
      reset_done = true;
      sc.resets[0] = 1;
      sc.frames_t[0] = Eigen::Vector3d(-50, 20, 3);  // a new origin
      s = sc.sample(0, t);
    }
    return reset_done;
  });
  ASSERT_TRUE(reset_done);
  const HeroState& st = sc.logic.state();
  EXPECT_EQ(st.streams[0].state, StreamState::Healthy);
  EXPECT_EQ(st.streams[0].last_reset_counter, 1u);
  EXPECT_NE(sc.first(EventKind::Reset, "s0"), nullptr);
  EXPECT_EQ(st.selected, 1);  // ranked policy: no switch back
  EXPECT_LT(sc.max_step_error, 0.01);
}

TEST(ResiliencyLogic, SelectedStreamResettingByItselfDoesNotMoveTheOutput) {
  Scenario sc(config(2));
  sc.run(5'000'000);
  sc.resets[0] = 1;
  sc.frames_t[0] = Eigen::Vector3d(10, 10, 10);
  sc.run(8'000'000);
  EXPECT_EQ(sc.logic.state().selected, 0);
  EXPECT_NE(sc.first(EventKind::Reset, "s0"), nullptr);
  EXPECT_LT(sc.max_step_error, 0.01);
}

TEST(ResiliencyLogic, DriftingStreamIsIsolatedByTheVote) {
  Scenario sc(config(3));
  sc.run(5'000'000);
  const TimeUs start = sc.t_us;
  sc.run(10'000'000, [&](int i, TimeUs t, OdometrySample& s) {
    if (i == 0) s.p_world.y() += 0.4 * hero::toSeconds(t - start);
    return true;
  });
  const ResiliencyEvent* failed = sc.first(EventKind::CheckFailed, "s0");
  ASSERT_NE(failed, nullptr);
  EXPECT_NE(failed->reason.find("consistency"), std::string::npos);
  EXPECT_LT(failed->stamp_us - start, 1'500'000);
  EXPECT_EQ(sc.first(EventKind::CheckFailed, "s1"), nullptr);
  EXPECT_EQ(sc.first(EventKind::CheckFailed, "s2"), nullptr);
  EXPECT_EQ(sc.logic.state().selected, 1);
}

TEST(ResiliencyLogic, InvalidSamplesAreRejectedAndNeverReachTheOutput) {
  Scenario sc(config(2));
  sc.run(5'000'000);
  sc.run(6'000'000, [&](int i, TimeUs, OdometrySample& s) {
    if (i == 0) s.p_world.x() = NAN;
    return true;
  });
  EXPECT_TRUE(sc.logic.state().p_world.allFinite());
  EXPECT_EQ(sc.count(EventKind::Rejected), 1);  // one event for the run of bad samples
  EXPECT_EQ(sc.logic.state().selected, 1);
}

// A level IMU at rest at 200 Hz over the sample period that ends at t.
void feedRestingImu(ResiliencyLogic& logic, TimeUs t) {
  for (TimeUs ti = t - kPeriod + 5'000; ti <= t; ti += 5'000) {
    ImuSample imu;
    imu.stamp_us = ti;
    imu.accel_m_s2 = {0, 0, 9.81};
    logic.addImu(imu);
  }
}

TEST(ResiliencyLogic, QualityFollowsWhatHealthyStreamsStillProvide) {
  ResiliencyConfig c = config(2);
  c.streams[1].provides = kHeight | kVerticalVelocity;  // a downward range finder
  c.imu.enabled = true;
  Scenario sc(c);
  auto alter = [&](int i, TimeUs t, OdometrySample& s) {
    if (i == 0) feedRestingImu(sc.logic, t);
    if (i == 1) {
      s.fields = kHeight | kVerticalVelocity;
      s.height_m = 1.0;
      s.vz_m_s = 0.0;
    }
    return true;
  };
  sc.run(5'000'000, alter);
  EXPECT_EQ(sc.logic.state().quality, (QualityVector{true, true, true, true, true}));
  const TimeUs gap = sc.t_us;
  sc.run(7'000'000, [&](int i, TimeUs t, OdometrySample& s) {
    return alter(i, t, s) && !(i == 0 && t >= gap);
  });
  // Position lost; height and vertical velocity remain: closed loop on z (row 4 of the table).
  EXPECT_EQ(sc.logic.state().quality, (QualityVector{false, true, false, true, true}));
  EXPECT_DOUBLE_EQ(sc.logic.state().height_m, 1.0);
}

TEST(ResiliencyLogic, AVelocityItsOwnStreamCallsTooUncertainIsNotGood) {
  // An optical flow stream (velocity, height, vertical velocity) beside a pose stream that stops
  // at 5 s. Degrading in dust and darkness, the flow stays Healthy while it reports a velocity
  // sigma of 0.35 - 0.9 m/s (its samples then scatter by a metre per second; deep-mine campaign
  // seed 7). Above resiliency.max_velocity_sigma_m_s (0.3 m/s) its velocity vouches for nothing
  // and is not dead-reckoned on; its height still counts.
  const auto afterThePoseIsLost = [](double flow_sigma_m_s, double ceiling_m_s) {
    ResiliencyConfig c = config(2);
    c.streams[1].provides = kBodyVelocity | kHeight | kVerticalVelocity;
    c.imu.enabled = true;
    c.max_velocity_sigma_m_s = ceiling_m_s;
    Scenario sc(c);
    auto alter = [&](int i, TimeUs t, OdometrySample& s) {
      if (i == 0) feedRestingImu(sc.logic, t);
      if (i == 1) {
        s.fields = kBodyVelocity | kHeight | kVerticalVelocity;
        s.v_body = {0.0, 0.9, 0.0};
        s.has_v_cov = true;
        s.v_cov = Eigen::Matrix3d::Identity() * flow_sigma_m_s * flow_sigma_m_s;
        s.height_m = 1.0;
        s.vz_m_s = 0.0;
      }
      return true;
    };
    sc.run(5'000'000, alter);
    const TimeUs gap = sc.t_us;
    sc.run(7'000'000, [&](int i, TimeUs t, OdometrySample& s) {
      return alter(i, t, s) && !(i == 0 && t >= gap);
    });
    for (const ResiliencyEvent& e : sc.events) {
      EXPECT_FALSE(e.stream == "s1" && e.from == StreamState::Healthy) << "the flow stays Healthy";
    }
    return sc.logic.state();
  };
  const HeroState trusted = afterThePoseIsLost(0.1, 0.3);
  EXPECT_EQ(trusted.quality, (QualityVector{false, true, true, true, true}));
  EXPECT_NEAR(trusted.v_body.y(), 0.9, 1e-9);
  const HeroState scattering = afterThePoseIsLost(0.5, 0.3);
  EXPECT_EQ(scattering.quality, (QualityVector{false, true, false, false, true}));
  EXPECT_GT(std::abs(scattering.v_body.y() - 0.9), 0.3) << "not the flow's velocity";
  // 0: no ceiling.
  EXPECT_EQ(afterThePoseIsLost(0.5, 0.0).quality, (QualityVector{false, true, true, true, true}));
}

TEST(ResiliencyLogic, ImuFailureMakesEveryFieldBad) {
  ResiliencyConfig c = config(1);
  c.imu.enabled = true;
  Scenario sc(c);
  auto feedImu = [&](TimeUs from, TimeUs to, bool saturate) {
    for (TimeUs t = from; t < to; t += 5'000) {
      ImuSample s;
      s.stamp_us = t;
      s.accel_m_s2 = {0, 0, 9.81};
      if (saturate) s.gyro_rad_s = {50, 0, 0};
      sc.logic.addImu(s);
    }
  };
  feedImu(0, 5'000'000, false);
  sc.run(5'000'000);
  EXPECT_TRUE(sc.logic.state().quality.att);
  EXPECT_TRUE(sc.logic.state().quality.p);
  feedImu(5'000'000, 5'500'000, true);
  sc.run(5'500'000);
  EXPECT_EQ(sc.logic.state().quality, QualityVector{});
  EXPECT_GE(sc.count(EventKind::ImuHealth), 2);
  // The rows say which way the IMU went: good at start (Failed -> Healthy), then bad.
  std::vector<const ResiliencyEvent*> imu;
  for (const auto& e : sc.events) {
    if (e.kind == EventKind::ImuHealth) imu.push_back(&e);
  }
  ASSERT_GE(imu.size(), 2u);
  EXPECT_EQ(imu[0]->from, StreamState::Failed);
  EXPECT_EQ(imu[0]->to, StreamState::Healthy);
  EXPECT_EQ(imu[1]->from, StreamState::Healthy);
  EXPECT_EQ(imu[1]->to, StreamState::Failed);
}

TEST(ResiliencyLogic, QualityWeightedPrefersTheLowerCovarianceStream) {
  ResiliencyConfig c = config(2);
  c.selection = SelectionPolicy::QualityWeighted;
  Scenario sc(c);
  sc.run(5'000'000, [](int i, TimeUs, OdometrySample& s) {
    s.has_pose_cov = true;
    s.pose_cov = Eigen::Matrix<double, 6, 6>::Identity() * (i == 0 ? 0.05 : 0.001);
    return true;
  });
  EXPECT_EQ(sc.logic.state().selected, 1);
}

TEST(ResiliencyLogic, ConsensusPullsTheSelectedStreamsDriftTowardsTheOthers) {
  // s0 drifts slowly (too slowly for the consistency check); four others do not.
  for (const bool consensus : {false, true}) {
    ResiliencyConfig c = config(5);
    c.consensus_correction = consensus;
    Scenario sc(c);
    sc.run(30'000'000, [](int i, TimeUs t, OdometrySample& s) {
      if (i == 0) s.p_world.x() += 0.01 * hero::toSeconds(t);
      return true;
    });
    const Eigen::Vector3d err = sc.logic.state().p_world - truth(sc.logic.state().stamp_us).p;
    EXPECT_EQ(sc.logic.state().selected, 0);
    if (consensus) {
      EXPECT_LT(err.norm(), 0.05);
    } else {
      EXPECT_GT(err.norm(), 0.2);  // 1 cm/s for ~28 s
    }
  }
}

TEST(ResiliencyLogic, AnOutsideReinitRequestAsksTheNamedAndTheFailedStreams) {
  Scenario sc(config(3));
  sc.run(10'000'000);
  ASSERT_TRUE(sc.requests.empty());
  // All Healthy: 'failed' alone asks nobody.
  const std::vector<std::string> none;
  EXPECT_EQ(sc.logic.requestReinit(true, none, sc.t_us, "after landing"), 0);
  // By name: the stream leaves Healthy and its request goes out at the next update.
  const std::vector<std::string> s1{"s1"};
  EXPECT_EQ(sc.logic.requestReinit(true, s1, sc.t_us, "after landing"), 1);
  sc.logic.update(sc.t_us);
  sc.record(sc.logic.state());
  ASSERT_EQ(sc.requests.size(), 1u);
  EXPECT_EQ(sc.requests[0].stream, "s1");
  EXPECT_EQ(sc.requests[0].attempt, 1u);
  EXPECT_EQ(sc.logic.state().streams[1].state, StreamState::Reinitializing);
  // Now s1 is not Healthy: 'failed' reaches it (again), and only it.
  EXPECT_EQ(sc.logic.requestReinit(true, none, sc.t_us, "again"), 1);
  const std::vector<std::string> bad{"s0", "nope"};
  EXPECT_THROW(sc.logic.requestReinit(false, bad, sc.t_us, "typo"), std::invalid_argument);
  EXPECT_EQ(sc.logic.state().streams[0].state, StreamState::Healthy);  // nothing asked
}
