// Steady-state updates of the resiliency logic must not touch the heap (architecture rule 5).
#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>

#include "estimation/resiliency_logic.hpp"
#include "tests/support/allocation_counter.hpp"

using namespace hero::estimation;

TEST(ResiliencyLogicNoAlloc, SteadyStateUpdateDoesNotAllocate) {
  // n streams; with three IMUs at their nominal rate, so that HeRO's IMU vote, its pair offsets
  // and the IMU filter all run every step.
  for (const auto& [n, imus] : {std::pair{3, 1}, std::pair{8, 1}, std::pair{3, 3}}) {
    ResiliencyConfig c;
    c.imu.enabled = true;
    if (imus > 1) {
      c.imu.sources = {"a", "b", "c"};
      c.imu.nominal_rate_hz = 20.0;
    }
    for (int i = 0; i < n; ++i) {
      StreamConfig s;
      s.name = "s" + std::to_string(i);
      s.rank = i;
      s.reinit.probation_s = 0.5;
      c.streams.push_back(s);
    }
    ResiliencyLogic logic(c);
    auto step = [&](hero::TimeUs t) {
      ImuSample imu;
      imu.stamp_us = t;
      imu.accel_m_s2 = {0, 0, 9.81};
      for (int k = 0; k < imus; ++k) logic.addImu(k, imu);
      for (int i = 0; i < n; ++i) {
        OdometrySample s;
        s.stamp_us = t + i;
        s.fields = kPosition | kAttitude;
        s.p_world = {hero::toSeconds(t), 0.5 * i, 1.0};
        logic.addOdometry(i, s);
        logic.update(t + i);
      }
    };
    hero::TimeUs t = 1'000'000;
    for (; t < 5'000'000; t += 50'000) step(t);
    ASSERT_EQ(logic.state().selected, 0);
    logic.clearEvents();
    logic.clearReinitRequests();
    const long before = hero::test::allocationCount();
    for (; t < 15'000'000; t += 50'000) step(t);
    EXPECT_EQ(hero::test::allocationCount() - before, 0) << n << " streams, " << imus << " IMUs";
    if (imus > 1) {
      EXPECT_TRUE(logic.state().quality.att) << "the IMUs are good";
    }
    EXPECT_TRUE(logic.events().empty());
  }
}
