#include <gtest/gtest.h>

#include "sim/environment/environment.hpp"
#include "tests/support/allocation_counter.hpp"

using namespace hero::sim;

TEST(EnvironmentNoAlloc, StepAndQueriesDoNotAllocate) {
  EnvironmentSpec spec;
  spec.rotor_wash.floor_dust = 0.5;
  DustCloud c;
  c.region = Region::sphere(Eigen::Vector3d::Zero(), 5.0);
  spec.dust_clouds.push_back(c);
  spec.darkness.push_back({"d", {}, {}, 0.2});
  spec.featureless.push_back({"f", {}, {}, 0.2});
  spec.sensor_faults.push_back({SensorId::Lidar, {}, 0.5, {}});
  Environment env(spec);
  double sum = 0.0;
  const long before = hero::test::allocationCount();
  for (hero::TimeUs t = 0; t < 2'000'000; t += 1000) {
    env.step(t, {0, 0, 0.5}, 0.5, 1.0);
    const EnvironmentConditions k = env.at({1, 0, 0.5});
    sum += k.dust_density + k.light_scale + k.texture_scale + env.sensorRateFactor(SensorId::Lidar);
    sum += env.delivers(SensorId::Lidar, t) ? 1.0 : 0.0;
  }
  EXPECT_EQ(hero::test::allocationCount(), before);
  EXPECT_GT(sum, 0.0);
}
