#include <gtest/gtest.h>

#include <cmath>

#include "sim/environment/environment.hpp"

using namespace hero::sim;
using hero::fromSeconds;
using hero::TimeUs;

namespace {

const Eigen::Vector3d kFar(1000.0, 1000.0, 1000.0);

// Steps the environment at 1 kHz from `from_s` to `to_s` with the vehicle held as given.
void run(Environment& env, double from_s, double to_s, const Eigen::Vector3d& p, double height_m,
         double thrust) {
  for (TimeUs t = fromSeconds(from_s); t <= fromSeconds(to_s); t += 1000) {
    env.step(t, p, height_m, thrust);
  }
}

}  // namespace

TEST(EnvironmentDust, CloudFollowsItsTimeline) {
  DustCloud c;
  c.region = Region::sphere({10, 0, 1}, 5.0);
  c.start_us = fromSeconds(10.0);
  c.rise_s = 2.0;
  c.hold_s = 5.0;
  c.settle_s = 3.0;
  c.peak_density = 0.8;
  EnvironmentSpec spec;
  spec.dust_clouds.push_back(c);
  Environment env(spec);
  const Eigen::Vector3d inside(11, 1, 1);
  const auto densityAt = [&](double t_s) {
    env.step(fromSeconds(t_s), kFar, 5.0, 1.0);
    return env.at(inside).dust_density;
  };
  EXPECT_DOUBLE_EQ(densityAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(densityAt(9.999), 0.0);
  EXPECT_NEAR(densityAt(11.0), 0.4, 1e-9);                   // half way up
  EXPECT_NEAR(densityAt(12.0), 0.8, 1e-9);                   // peak
  EXPECT_NEAR(densityAt(16.9), 0.8, 1e-9);                   // hold
  EXPECT_NEAR(densityAt(20.0), 0.8 * std::exp(-1.0), 1e-6);  // one settle time after the hold
  EXPECT_LT(densityAt(26.0), 0.05 * 0.8);                    // settled after 3 settle times
  // Outside the region (hard boundary) there is no dust, even at the peak.
  Environment at_peak(spec);
  at_peak.step(fromSeconds(13.0), kFar, 5.0, 1.0);
  EXPECT_NEAR(at_peak.at(inside).dust_density, 0.8, 1e-9);
  EXPECT_EQ(at_peak.at({15.01, 0, 1}).dust_density, 0.0);
}

TEST(EnvironmentDust, SoftEdgeAndOverlappingClouds) {
  EnvironmentSpec spec;
  DustCloud a;
  a.region = Region::sphere({0, 0, 0}, 2.0, 2.0);
  a.rise_s = 0.0;
  a.peak_density = 0.5;
  spec.dust_clouds.push_back(a);
  DustCloud b = a;
  b.region = Region::box({-1, -1, -1}, {1, 1, 1});
  spec.dust_clouds.push_back(b);
  Environment env(spec);
  env.step(fromSeconds(1.0), kFar, 5.0, 1.0);
  EXPECT_NEAR(env.at({0, 0, 0}).dust_density, 0.75, 1e-9);  // 1 - (1 - 0.5)^2
  EXPECT_NEAR(env.at({3, 0, 0}).dust_density, 0.25, 1e-9);  // half way through a's edge
  EXPECT_EQ(env.at({4.5, 0, 0}).dust_density, 0.0);
}

TEST(EnvironmentDust, RotorWashRisesWhenHoveringLowAndSettlesAfterLanding) {
  EnvironmentSpec spec;
  spec.rotor_wash.floor_dust = 0.7;
  Environment env(spec);
  const Eigen::Vector3d hover_high(0, 0, 3.0);
  run(env, 0.0, 5.0, hover_high, 3.0, 1.0);
  EXPECT_EQ(env.at(hover_high).dust_density, 0.0) << "no wash at 3 m";

  // Hover at 0.4 m (below full_height_m): the dust builds up to floor_dust with time constant
  // rise_s.
  const Eigen::Vector3d low(0, 0, 0.4);
  run(env, 5.001, 6.0, low, 0.4, 1.0);
  EXPECT_NEAR(env.at(low).dust_density, 0.7 * (1 - std::exp(-1.0)), 0.01);
  run(env, 6.001, 10.0, low, 0.4, 1.0);
  EXPECT_NEAR(env.at(low).dust_density, 0.7, 0.01);
  // Lower thrust raises less; at 1.0 m (between onset and full height) the source is smaller.
  Environment mid(spec);
  run(mid, 0.0, 10.0, {0, 0, 1.0}, 1.0, 1.0);
  EXPECT_NEAR(mid.at({0, 0, 1.0}).dust_density, 0.7 * 0.5, 0.01);
  Environment idle(spec);
  run(idle, 0.0, 10.0, low, 0.4, 0.5);
  EXPECT_NEAR(idle.at(low).dust_density, 0.35, 0.01);

  // Landed, motors stopped: the dust settles with time constant settle_s (4 s).
  const Eigen::Vector3d landed(0, 0, 0.1);
  run(env, 10.001, 14.0, landed, 0.1, 0.0);
  EXPECT_NEAR(env.at(landed).dust_density, 0.7 * std::exp(-1.0), 0.01);
  run(env, 14.001, 30.0, landed, 0.1, 0.0);
  EXPECT_LT(env.at(landed).dust_density, 0.02);
}

TEST(EnvironmentDust, RotorWashCloudStaysWhereItWasRaised) {
  EnvironmentSpec spec;
  spec.rotor_wash.floor_dust = 0.6;
  Environment env(spec);
  run(env, 0.0, 5.0, {0, 0, 0.3}, 0.3, 1.0);
  // Climb to 3 m and fly 10 m away: no more source, the cloud stays near the take-off point.
  run(env, 5.001, 5.5, {10, 0, 3.0}, 3.0, 1.0);
  EXPECT_GT(env.at({0, 0, 1.0}).dust_density, 0.5);
  EXPECT_EQ(env.at({10, 0, 3.0}).dust_density, 0.0);
  EXPECT_GT(env.rotorWashDensity(), 0.5);
}

TEST(EnvironmentLight, DarknessAndFeaturelessRegionsActInTheirWindows) {
  EnvironmentSpec spec;
  spec.darkness.push_back(
      {"dark", Region::box({50, -5, -1}, {80, 5, 5}), {fromSeconds(10), fromSeconds(20)}, 0.05});
  spec.featureless.push_back({"wall", Region::box({100, -5, -1}, {140, 5, 5}), {}, 0.1});
  Environment env(spec);
  const Eigen::Vector3d in_dark(60, 0, 1), in_smooth(120, 0, 1), elsewhere(20, 0, 1);
  env.step(fromSeconds(5), elsewhere, 2.0, 1.0);
  EXPECT_EQ(env.at(in_dark).light_scale, 1.0) << "before its start";
  EXPECT_NEAR(env.at(in_smooth).texture_scale, 0.1, 1e-12) << "no window: always";
  env.step(fromSeconds(15), elsewhere, 2.0, 1.0);
  EXPECT_NEAR(env.at(in_dark).light_scale, 0.05, 1e-12);
  EXPECT_EQ(env.at(in_dark).texture_scale, 1.0);
  EXPECT_EQ(env.at(elsewhere).light_scale, 1.0);
  EXPECT_EQ(env.at(in_smooth).light_scale, 1.0);
  env.step(fromSeconds(30), elsewhere, 2.0, 1.0);
  EXPECT_EQ(env.at(in_dark).light_scale, 1.0) << "after start + duration";
}

TEST(EnvironmentSensors, DropoutWindowsAndRateFactors) {
  EnvironmentSpec spec;
  spec.seed = 3;
  spec.sensor_faults.push_back({SensorId::Lidar, {fromSeconds(10), fromSeconds(5)}, 0.0, {}});
  spec.sensor_faults.push_back(
      {SensorId::StereoCamera, {fromSeconds(20), fromSeconds(10)}, 0.5, {}});
  spec.sensor_faults.push_back(
      {SensorId::StereoCamera, {fromSeconds(25), fromSeconds(2)}, 0.2, {}});
  Environment env(spec);
  env.step(fromSeconds(9.999), kFar, 5.0, 1.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::Lidar), 1.0);
  EXPECT_TRUE(env.delivers(SensorId::Lidar, fromSeconds(9.999)));
  env.step(fromSeconds(10.0), kFar, 5.0, 1.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::Lidar), 0.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::Imu), 1.0);
  for (TimeUs t = fromSeconds(10); t < fromSeconds(11); t += 100'000) {
    EXPECT_FALSE(env.delivers(SensorId::Lidar, t));
    EXPECT_TRUE(env.delivers(SensorId::Imu, t));
  }
  env.step(fromSeconds(15.0), kFar, 5.0, 1.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::Lidar), 1.0) << "window is [start, start + duration)";

  // Rate drop: about half of a 30 Hz camera's frames get through; overlapping faults: the lowest.
  const auto passed = [&](double from_s, double to_s) {
    int n = 0;
    for (TimeUs t = fromSeconds(from_s); t < fromSeconds(to_s); t += 33'333) {
      env.step(t, kFar, 5.0, 1.0);
      n += env.delivers(SensorId::StereoCamera, t) ? 1 : 0;
    }
    return n;
  };
  EXPECT_NEAR(passed(20.0, 25.0), 0.5 * 150, 20);
  EXPECT_NEAR(passed(25.0, 27.0), 0.2 * 60, 7);
  EXPECT_EQ(env.sensorRateFactor(SensorId::StereoCamera), 0.2);

  // The decimation is a function of the stamp (and seed): asking twice gives the same answer.
  env.step(fromSeconds(28.0), kFar, 5.0, 1.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::StereoCamera), 0.5);
  for (TimeUs t = fromSeconds(28); t < fromSeconds(29); t += 33'333) {
    EXPECT_EQ(env.delivers(SensorId::StereoCamera, t), env.delivers(SensorId::StereoCamera, t));
  }
}

TEST(EnvironmentSensors, DecimationIsDeterministicPerSeed) {
  EnvironmentSpec spec;
  spec.sensor_faults.push_back({SensorId::RangeFinder, {}, 0.5, {}});
  Environment a(spec), b(spec);
  spec.seed = 99;
  Environment c(spec);
  a.step(0, kFar, 5.0, 1.0);
  b.step(0, kFar, 5.0, 1.0);
  c.step(0, kFar, 5.0, 1.0);
  int same_ab = 0, same_ac = 0;
  for (TimeUs t = 0; t < 100 * 50'000; t += 50'000) {
    same_ab += a.delivers(SensorId::RangeFinder, t) == b.delivers(SensorId::RangeFinder, t);
    same_ac += a.delivers(SensorId::RangeFinder, t) == c.delivers(SensorId::RangeFinder, t);
  }
  EXPECT_EQ(same_ab, 100);
  EXPECT_LT(same_ac, 80);
}

TEST(EnvironmentStep, RejectsTimeGoingBackwardsAndNonFiniteInput) {
  Environment env;
  env.step(1000, kFar, 1.0, 1.0);
  EXPECT_THROW(env.step(999, kFar, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(env.step(2000, kFar, std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(env.step(2000, Eigen::Vector3d::Constant(INFINITY), 1.0, 1.0),
               std::invalid_argument);
  EXPECT_NO_THROW(env.step(2000, kFar, INFINITY, 1.0)) << "no floor below: no wash";
  const EnvironmentConditions c = env.at(kFar);
  EXPECT_EQ(c.dust_density, 0.0);
  EXPECT_EQ(c.light_scale, 1.0);
  EXPECT_EQ(c.texture_scale, 1.0);
}

TEST(EnvironmentSensors, AFaultNamingOneImuStopsThatImuOnlyAndAnUnnamedOneStopsEvery) {
  EnvironmentSpec spec;
  spec.seed = 5;
  SensorFault one{SensorId::Imu, {fromSeconds(10), fromSeconds(5)}, 0.0, {"hero_a"}};
  SensorFault half{SensorId::Imu, {fromSeconds(20), fromSeconds(5)}, 0.5, {"hero_b"}};
  SensorFault every{SensorId::Imu, {fromSeconds(30), fromSeconds(5)}, 0.0, {}};
  spec.sensor_faults = {one, half, every};
  Environment env(spec);
  env.step(fromSeconds(12), kFar, 5.0, 1.0);
  EXPECT_EQ(env.imuRateFactor("hero_a"), 0.0);
  EXPECT_EQ(env.imuRateFactor("hero_b"), 1.0);
  EXPECT_EQ(env.sensorRateFactor(SensorId::Imu), 1.0) << "the unnamed factor: every IMU's";
  EXPECT_FALSE(env.deliversImu("hero_a", 0, fromSeconds(12)));
  EXPECT_TRUE(env.deliversImu("hero_b", 1, fromSeconds(12)));
  // A rate drop on one IMU: about half of its samples, independently of the others'.
  int passed = 0;
  for (TimeUs t = fromSeconds(20); t < fromSeconds(25); t += 5'000) {
    env.step(t, kFar, 5.0, 1.0);
    const bool b = env.deliversImu("hero_b", 1, t);
    passed += b;
  }
  EXPECT_NEAR(passed, 500, 60);
  EXPECT_TRUE(env.deliversImu("hero_a", 0, fromSeconds(24)));
  env.step(fromSeconds(31), kFar, 5.0, 1.0);
  for (const char* name : {"hero_a", "hero_b", "fcu"}) {
    EXPECT_EQ(env.imuRateFactor(name), 0.0) << name;
    EXPECT_FALSE(env.deliversImu(name, 2, fromSeconds(31))) << name;
  }
  // Index 0 drops exactly the samples the single-IMU call drops.
  EnvironmentSpec flaky;
  flaky.seed = 9;
  flaky.sensor_faults = {{SensorId::Imu, {0, fromSeconds(10)}, 0.5, {}}};
  Environment e2(flaky);
  e2.step(fromSeconds(1), kFar, 5.0, 1.0);
  for (TimeUs t = fromSeconds(1); t < fromSeconds(2); t += 5'000)
    EXPECT_EQ(e2.deliversImu("imu", 0, t), e2.delivers(SensorId::Imu, t)) << t;
}
