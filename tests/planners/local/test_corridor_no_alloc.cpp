// The Local behaviours' per-scan and per-tick work does not touch the heap once sized.
#include <gtest/gtest.h>

#include "planners/local/corridor_estimator.hpp"
#include "planners/local/wall_follower.hpp"
#include "tests/planners/local/scan_fixture.hpp"
#include "tests/support/allocation_counter.hpp"

namespace hero::planners {
namespace {

TEST(LocalNoAlloc, EstimatesAndFollowerUpdatesAfterReserveDoNotAllocate) {
  test::ScanRig rig(test::world("test_tunnel"));
  CorridorEstimator est;
  WallFollower follower;
  Eigen::Isometry3d T = test::bodyPose({10.0, 0.2, 1.5}, 0.1);
  est.reserve(rig.scan(T).size());
  const long before = hero::test::allocationCount();
  long in_scans = 0;
  for (int k = 1; k <= 5; ++k) {
    T.translation().x() += 0.5;
    const long scan_start = hero::test::allocationCount();
    const auto& cloud = rig.scan(T, 0.4, nullptr, k * 100'000);
    in_scans += hero::test::allocationCount() - scan_start;
    const CorridorEstimate c = est.estimate(cloud, rig.extrinsic(), test::stateAt(T));
    ASSERT_TRUE(c.valid);
    follower.update(c, test::stateAt(T), k * 100'000);
  }
  EXPECT_EQ(hero::test::allocationCount() - before - in_scans, 0);
}

}  // namespace
}  // namespace hero::planners
