#include <gtest/gtest.h>

#include <cmath>

#include "estimation/imu/so3.hpp"
#include "tests/sim/odometry/flight.hpp"

using namespace hero::sim;
using hero::fromSeconds;
using hero::TimeUs;
using hero::estimation::OdometrySample;
using test::Flight;
using test::Keyframe;
using test::Published;
using test::Trajectory;

namespace {

Trajectory resting(const Eigen::Vector3d& p = Eigen::Vector3d::Zero(), double yaw = 0.0) {
  return Trajectory({{0.0, p, yaw, true}});
}

// A cloud everywhere from start_s on, at `density`, holding for the rest of the run.
EnvironmentSpec dustEverywhere(double start_s, double density) {
  EnvironmentSpec spec;
  DustCloud c;
  c.start_us = fromSeconds(start_s);
  c.rise_s = 0.0;
  c.hold_s = 1e6;
  c.peak_density = density;
  spec.dust_clouds.push_back(c);
  return spec;
}

const EmulatedStreamSpec kVio = defaultSpec(EmulatedKind::Vio, "vio");
const EmulatedStreamSpec kLio = defaultSpec(EmulatedKind::Lio, "lio");
const EmulatedStreamSpec kFlow = defaultSpec(EmulatedKind::Flow, "flow");

}  // namespace

TEST(EmulatedStream, InitialisesOnTheGroundAtItsOwnOrigin) {
  // Resting at (5, 3, 0) with yaw 1 rad; take off and fly 10 m along world x, heading kept.
  const double yaw = 1.0;
  Flight f({}, {kVio, kLio}, 1,
           Trajectory({{0.0, {5, 3, 0}, yaw, true},
                       {3.0, {5, 3, 0}, yaw, false},
                       {5.0, {5, 3, 1.5}, yaw, false},
                       {15.0, {15, 3, 1.5}, yaw, false}}));
  f.runUntil(0.9);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Initializing);
  EXPECT_TRUE(f.of(0).empty()) << "nothing before the init time";
  EXPECT_FALSE(f.of(1).empty()) << "the LIO initialises in 0.5 s";
  f.runUntil(16.0);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto samples = f.of(i);
    ASSERT_FALSE(samples.empty());
    const OdometrySample& first = samples.front().sample;
    EXPECT_NEAR(first.p_world.norm(), 0.0, 0.02) << "origin where it initialised";
    EXPECT_NEAR(hero::estimation::so3::headingOf(first.q_world_body), 0.0, 0.01)
        << "x along the heading at init";
    EXPECT_EQ(first.reset_counter, 0u);
    EXPECT_EQ(first.fields, hero::estimation::kPosition | hero::estimation::kAttitude |
                                hero::estimation::kBodyVelocity | hero::estimation::kAngularRate);
    EXPECT_TRUE(first.has_pose_cov);
    EXPECT_TRUE(first.has_v_cov);
    // The world displacement (10, 0, 1.5) seen in the frame turned by -yaw.
    const OdometrySample& last = samples.back().sample;
    EXPECT_NEAR(last.p_world.x(), 10 * std::cos(yaw), 0.3);
    EXPECT_NEAR(last.p_world.y(), -10 * std::sin(yaw), 0.3);
    EXPECT_NEAR(last.p_world.z(), 1.5, 0.2);
    EXPECT_NEAR(hero::estimation::so3::headingOf(last.q_world_body), 0.0, 0.05);
    EXPECT_EQ(f.streams[i].status(), EmulatedStatus::Tracking);
  }
  EXPECT_NEAR(f.of(0).front().sample.metrics.tracked_features, 150, 25);
  EXPECT_NEAR(f.of(1).front().sample.metrics.fitness, 0.02, 1e-9);
  EXPECT_TRUE(std::isnan(f.of(1).front().sample.metrics.tracked_features));
}

TEST(EmulatedStream, RateAndLatencyAreRespected) {
  Flight f({}, {kVio, kLio, kFlow}, 2, resting());
  f.runUntil(12.0);
  const EmulatedStreamSpec specs[] = {kVio, kLio, kFlow};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto samples = f.of(i, 2.0, 12.0);
    EXPECT_NEAR(static_cast<double>(samples.size()), 10.0 * specs[i].rate_hz, 1.0) << specs[i].name;
    const TimeUs period = fromSeconds(1.0 / specs[i].rate_hz);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      EXPECT_EQ(samples[k].publish_us - samples[k].sample.stamp_us, specs[i].latency_us);
      if (k > 0) {
        EXPECT_EQ(samples[k].sample.stamp_us - samples[k - 1].sample.stamp_us, period);
      }
    }
  }
}

TEST(EmulatedStream, VioFailsInDustAndRecoversAfterReinitOnceItSettles) {
  // Into a 0.9 cloud at about 14 s, landed in it at 22 s, a re-init request at 23 s.
  Flight f(test::cloudAhead(0.9), {kVio}, 3, test::intoTheCloudAndLand());
  f.runUntil(13.9);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
  f.runUntil(16.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Lost);
  const auto before = f.of(0, 0.0, 16.0);
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(before.back().sample.metrics.tracked_features, 0.0) << "features collapse first";
  EXPECT_LT(before.back().publish_us, fromSeconds(14.6)) << "then it stops publishing";

  f.runUntil(23.0);
  f.streams[0].requestReinit(f.now_us);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Initializing);
  f.runUntil(35.0);  // dust density 0.9 exp(-5/3) = 0.17 > max_dust 0.1
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Initializing) << "refused while dust persists";
  EXPECT_TRUE(f.of(0, 16.0, 35.0).empty());
  EXPECT_EQ(f.streams[0].resetCounter(), 0u);

  f.runUntil(45.0);  // below 0.1 at 36.6 s, plus the 1 s init time
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
  EXPECT_EQ(f.streams[0].resetCounter(), 1u);
  const auto after = f.of(0, 35.0, 45.0);
  ASSERT_FALSE(after.empty());
  EXPECT_GT(after.front().sample.stamp_us, fromSeconds(37.5));
  EXPECT_LT(after.front().sample.stamp_us, fromSeconds(38.0));
  EXPECT_EQ(after.front().sample.reset_counter, 1u);
  EXPECT_NEAR(after.front().sample.p_world.norm(), 0.0, 0.05) << "at its new origin";
  EXPECT_NEAR(after.front().sample.metrics.tracked_features, 150.0 * (0.5 - 0.06) / 0.5, 30);
}

TEST(EmulatedStream, RotorWashBlindsTheVioUntilTheDustSettlesAfterLanding) {
  // A dusty floor; hover at 0.4 m from 3 s, land at 11 s (motors stop), ask for a re-init at 11.5
  // s.
  EnvironmentSpec env;
  env.rotor_wash.floor_dust = 0.6;
  Flight f(env, {kVio}, 9,
           Trajectory({{0.0, {0, 0, 0}, 0.0, true},
                       {2.0, {0, 0, 0}, 0.0, false},
                       {3.0, {0, 0, 0.4}, 0.0, false},
                       {10.0, {0, 0, 0.4}, 0.0, false},
                       {11.0, {0, 0, 0}, 0.0, true}}));
  f.runUntil(2.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking) << "no wash with the motors stopped";
  f.runUntil(10.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Lost);
  f.runUntil(11.5);
  f.streams[0].requestReinit(f.now_us);
  f.runUntil(17.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Initializing) << "the wash has not settled";
  // 0.6 exp(-t / 4 s) falls below max_dust 0.1 about 7.2 s after the motors stopped.
  f.runUntil(21.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
  EXPECT_EQ(f.streams[0].resetCounter(), 1u);
  const auto after = f.of(0, 11.5, 21.0);
  ASSERT_FALSE(after.empty());
  EXPECT_GT(after.front().sample.stamp_us, fromSeconds(18.5));
}

TEST(EmulatedStream, ReinitRestartsAHealthyStreamAtANewOrigin) {
  Flight f({}, {kVio}, 4, Trajectory({{0.0, {0, 0, 0}, 0.0, true}, {2.0, {4, 2, 0}, 0.5, true}}));
  f.runUntil(5.0);
  f.streams[0].requestReinit(f.now_us);
  f.streams[0].requestReinit(f.now_us);  // a second request while initialising changes nothing
  f.runUntil(5.9);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Initializing);
  f.runUntil(8.0);
  const auto after = f.of(0, 5.9, 8.0);
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(f.streams[0].resetCounter(), 1u);
  EXPECT_EQ(after.front().sample.reset_counter, 1u);
  EXPECT_NEAR(after.front().sample.p_world.norm(), 0.0, 0.02);
  EXPECT_NEAR(hero::estimation::so3::headingOf(after.front().sample.q_world_body), 0.0, 0.01);
}

TEST(EmulatedStream, LioDegradesOnlyInHeavyDust) {
  struct Case {
    double density;
    EmulatedStatus lio, vio;
  };
  for (const Case& k : {Case{0.4, EmulatedStatus::Tracking, EmulatedStatus::Degraded},
                        Case{0.8, EmulatedStatus::Degraded, EmulatedStatus::Lost},
                        Case{0.97, EmulatedStatus::Lost, EmulatedStatus::Lost}}) {
    Flight f(dustEverywhere(5.0, k.density), {kLio, kVio}, 5, resting());
    f.runUntil(4.9);
    EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
    f.runUntil(8.0);
    EXPECT_EQ(f.streams[0].status(), k.lio) << "dust " << k.density;
    EXPECT_EQ(f.streams[1].status(), k.vio) << "dust " << k.density;
    const auto clear = f.of(0, 2.0, 5.0);
    const auto dusty = f.of(0, 5.2, 8.0);
    ASSERT_FALSE(clear.empty());
    if (k.lio == EmulatedStatus::Lost) {
      EXPECT_TRUE(f.of(0, 5.7, 8.0).empty());
      continue;
    }
    ASSERT_FALSE(dusty.empty());
    const auto& a = clear.back().sample.metrics;
    const auto& b = dusty.back().sample.metrics;
    if (k.lio == EmulatedStatus::Tracking) {
      EXPECT_DOUBLE_EQ(b.fitness, a.fitness);
      EXPECT_DOUBLE_EQ(b.degeneracy, a.degeneracy);
    } else {
      EXPECT_GT(b.fitness, 5 * a.fitness);
      EXPECT_GT(b.degeneracy, 0.6);
      EXPECT_GT(dusty.back().sample.pose_cov(0, 0), 10 * clear.back().sample.pose_cov(0, 0));
    }
  }
}

TEST(EmulatedStream, DarknessFailsTheVisualStreamsOnly) {
  EnvironmentSpec env;
  env.darkness.push_back({"lamps", {}, {fromSeconds(5.0), fromSeconds(5.0)}, 0.05});
  Flight f(env, {kVio, kLio, kFlow}, 6, resting());
  f.runUntil(4.9);
  for (const auto& s : f.streams) EXPECT_EQ(s.status(), EmulatedStatus::Tracking) << s.spec().name;
  f.runUntil(9.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Lost);
  EXPECT_EQ(f.streams[1].status(), EmulatedStatus::Tracking);
  EXPECT_NE(f.streams[2].status(), EmulatedStatus::Tracking);
  EXPECT_TRUE(f.of(2, 5.5, 9.0).empty());
  // The lamps come back at 10 s: the flow restarts by itself (auto_reinit), the VIO waits for a
  // request.
  f.runUntil(12.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Lost);
  EXPECT_EQ(f.streams[2].status(), EmulatedStatus::Tracking);
  EXPECT_EQ(f.streams[2].resetCounter(), 1u);
  ASSERT_FALSE(f.of(2, 10.0, 12.0).empty());
  EXPECT_EQ(f.of(2, 10.0, 12.0).front().sample.reset_counter, 1u);
}

TEST(EmulatedStream, FeaturelessWallsMakeVisualDriftGrow) {
  // Mean squared position error of a VIO at rest after 40 s, with and without featureless walls.
  const auto meanSquaredError = [](double texture, double& features) {
    double sum = 0.0;
    features = 0.0;
    const int seeds = 40;
    for (int seed = 0; seed < seeds; ++seed) {
      EnvironmentSpec env;
      if (texture < 1.0) env.featureless.push_back({"wall", {}, {}, texture});
      Flight f(env, {kVio}, 100 + seed, resting());
      f.runUntil(41.0);
      const auto s = f.of(0);
      sum += s.back().sample.p_world.squaredNorm();
      features += s.back().sample.metrics.tracked_features / seeds;
    }
    return sum / seeds;
  };
  double features_rock = 0.0, features_smooth = 0.0;
  const double rock = meanSquaredError(1.0, features_rock);
  const double smooth = meanSquaredError(0.35, features_smooth);  // quality 2/3: drift x 2.25
  EXPECT_GT(smooth, 3.0 * rock);
  EXPECT_LT(features_smooth, 0.75 * features_rock);
}

TEST(EmulatedStream, FlowProvidesHeightAndVelocity) {
  Flight f({}, {kFlow}, 7,
           Trajectory({{0.0, {0, 0, 0}, 0.3, true},
                       {1.0, {0, 0, 0}, 0.3, false},
                       {3.0, {0, 0, 1.5}, 0.3, false},
                       {8.0, {6, 2, 1.5}, 0.3, false},
                       {10.0, {6, 2, 12.0}, 0.3, false},
                       {13.0, {6, 2, 12.0}, 0.3, false},
                       {15.0, {6, 2, 2.0}, 0.3, false}}));
  const Trajectory truth_of({{0.0, {0, 0, 0}, 0.3, true},
                             {1.0, {0, 0, 0}, 0.3, false},
                             {3.0, {0, 0, 1.5}, 0.3, false},
                             {8.0, {6, 2, 1.5}, 0.3, false}});
  f.runUntil(8.0);
  const auto samples = f.of(0, 1.0, 8.0);
  ASSERT_GT(samples.size(), 100u);
  for (const auto& p : samples) {
    const OdometrySample& s = p.sample;
    ASSERT_EQ(s.fields, hero::estimation::kBodyVelocity | hero::estimation::kHeight |
                            hero::estimation::kVerticalVelocity);
    const hero::sim::EmulatedTruth t = truth_of.at(s.stamp_us);
    EXPECT_NEAR(s.height_m, t.height_above_floor_m, 0.1);
    EXPECT_NEAR(s.vz_m_s, t.v_world.z(), 0.3);
    EXPECT_LT((s.v_body - t.q_world_body.conjugate() * t.v_world).norm(), 0.35);
    EXPECT_TRUE(s.has_v_cov);
  }
  // Above the 8 m range of the range finder the flow sees no ground; back below it restarts.
  f.runUntil(12.0);
  EXPECT_NE(f.streams[0].status(), EmulatedStatus::Tracking);
  EXPECT_TRUE(f.of(0, 10.0, 12.0).empty());
  f.runUntil(16.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
  EXPECT_EQ(f.streams[0].resetCounter(), 1u);
}

TEST(EmulatedStream, DriftStatisticsMatchTheSpec) {
  // At rest: position error variance per axis ~ sigma^2 t (+ noise^2), yaw ~ sigma_yaw^2 t. Moving
  // 20 m: the relative length error ~ scale_sigma. Stepped at 100 Hz, enough for a 20 Hz stream.
  const int seeds = 200;
  const double t_s = 100.0;
  double var_p = 0.0, var_yaw = 0.0, var_scale = 0.0;
  const Environment env;
  std::vector<OdometrySample> out;
  out.reserve(8);
  for (int seed = 0; seed < seeds; ++seed) {
    EmulatedStream rest(kVio, 1000 + seed), moving(kVio, 5000 + seed);
    OdometrySample last_rest, last_moving;
    for (TimeUs t = 0; t <= fromSeconds(t_s + 1.0 + 0.1); t += 10'000) {
      EmulatedTruth truth;
      truth.stamp_us = t;
      truth.landed = true;
      out.clear();
      rest.step(truth, {}, env, out);
      if (!out.empty()) last_rest = out.back();
      // Moving: 20 m along x during 10 s after the init, then at rest.
      const double u = std::clamp((hero::toSeconds(t) - 2.0) / 10.0, 0.0, 1.0);
      truth.p_world.x() = 20.0 * u;
      truth.landed = u <= 0.0 || u >= 1.0;
      out.clear();
      moving.step(truth, {}, env, out);
      if (!out.empty() && t <= fromSeconds(13.0)) last_moving = out.back();
    }
    var_p += last_rest.p_world.squaredNorm() / (3.0 * seeds);
    var_yaw += std::pow(hero::estimation::so3::headingOf(last_rest.q_world_body), 2) / seeds;
    var_scale += std::pow(last_moving.p_world.x() / 20.0 - 1.0, 2) / seeds;
  }
  const EmulatedDrift& d = kVio.drift;
  const double elapsed = t_s;  // initialised at 1 s, last sample stamped at about 101 s
  EXPECT_NEAR(var_p, std::pow(d.position_m_per_sqrt_s, 2) * elapsed, 0.2 * 1e-2);
  EXPECT_NEAR(var_yaw, std::pow(d.yaw_rad_per_sqrt_s, 2) * elapsed, 0.25 * 1e-4);
  EXPECT_NEAR(std::sqrt(var_scale), d.scale_sigma, 0.25 * d.scale_sigma);
}

TEST(EmulatedStream, SensorDropoutsMakeGapsThenLoss) {
  EnvironmentSpec env;
  env.sensor_faults.push_back(
      {SensorId::StereoCamera, {fromSeconds(5.0), fromSeconds(0.2)}, 0.0, {}});
  env.sensor_faults.push_back({SensorId::Lidar, {fromSeconds(5.0), fromSeconds(1.0)}, 0.0, {}});
  env.sensor_faults.push_back(
      {SensorId::RangeFinder, {fromSeconds(10.0), fromSeconds(10.0)}, 0.5, {}});
  env.sensor_faults.push_back({SensorId::Imu, {fromSeconds(25.0), fromSeconds(1.0)}, 0.0, {}});
  Flight f(env, {kVio, kLio, kFlow}, 8, resting());
  f.runUntil(7.0);
  // A 0.2 s camera dropout: a gap in the VIO, no loss. A 1 s LiDAR dropout: the LIO is lost.
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Tracking);
  EXPECT_EQ(f.streams[1].status(), EmulatedStatus::Lost);
  const auto vio = f.of(0, 4.0, 7.0);
  TimeUs longest = 0;
  for (std::size_t k = 1; k < vio.size(); ++k) {
    longest = std::max(longest, vio[k].sample.stamp_us - vio[k - 1].sample.stamp_us);
  }
  EXPECT_EQ(longest, 250'000);
  // The range finder at half rate: about half the flow's samples.
  f.runUntil(20.0);
  EXPECT_NEAR(static_cast<double>(f.of(2, 10.1, 20.1).size()), 100.0, 25.0);
  // An IMU dropout takes the VIO down (the flow does not use the IMU).
  f.runUntil(27.0);
  EXPECT_EQ(f.streams[0].status(), EmulatedStatus::Lost);
  EXPECT_EQ(f.streams[2].status(), EmulatedStatus::Tracking);
}

TEST(EmulatedStream, DeterministicPerSeed) {
  const auto run = [](std::uint64_t seed) {
    Flight f(dustEverywhere(6.0, 0.3), {kVio, kLio, kFlow}, seed,
             Trajectory({{0.0, {0, 0, 0}, 0.0, true},
                         {2.0, {0, 0, 0}, 0.0, false},
                         {4.0, {1, 2, 1.5}, 0.7, false},
                         {9.0, {8, 2, 1.5}, -0.4, false}}));
    f.runUntil(9.0);
    return f.published;
  };
  const auto a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.size(), b.size());
  bool differs = a.size() != c.size();
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].sample.stamp_us, b[k].sample.stamp_us);
    EXPECT_EQ(a[k].sample.p_world, b[k].sample.p_world);
    EXPECT_EQ(a[k].sample.v_body, b[k].sample.v_body);
    EXPECT_EQ(a[k].sample.q_world_body.coeffs(), b[k].sample.q_world_body.coeffs());
    if (!differs && k < c.size()) differs = a[k].sample.v_body != c[k].sample.v_body;
  }
  EXPECT_TRUE(differs);
}

TEST(EmulatedStream, RejectsTimeGoingBackwards) {
  EmulatedStream s(kVio, 1);
  const Environment env;
  std::vector<OdometrySample> out;
  EmulatedTruth t;
  t.stamp_us = 1000;
  s.step(t, {}, env, out);
  t.stamp_us = 999;
  EXPECT_THROW(s.step(t, {}, env, out), std::invalid_argument);
}
