// Synthetic unit tests of the pose + IMU filter: exact kinematics, seeded sensor noise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

#include "estimation/imu/pose_imu_filter.hpp"
#include "estimation/imu/so3.hpp"
#include "tests/support/allocation_counter.hpp"

// Heap allocations made by this test program, to check the filter's hot path makes none.
#pragma GCC diagnostic pop

namespace hero::estimation {
namespace {

constexpr double kG = 9.81;
constexpr TimeUs kImuPeriodUs = 5'000;  // 200 Hz
constexpr double kDeg = M_PI / 180.0;

PoseImuFilter::Matrix6d poseCov(double sigma_m = 0.01, double sigma_rad = 0.5 * kDeg) {
  PoseImuFilter::Matrix6d cov = PoseImuFilter::Matrix6d::Zero();
  cov.diagonal().head<3>().setConstant(sigma_m * sigma_m);
  cov.diagonal().tail<3>().setConstant(sigma_rad * sigma_rad);
  return cov;
}

// A rigid body whose pose and rates are given as functions of time (s), seen by an IMU with
// constant biases and the white noise of ImuNoise's defaults, and by a 20 Hz pose odometry.
struct Scenario {
  std::function<Eigen::Vector3d(double)> p = [](double) { return Eigen::Vector3d::Zero(); };
  std::function<Eigen::Vector3d(double)> a_world = [](double) { return Eigen::Vector3d::Zero(); };
  std::function<Eigen::Quaterniond(double)> q = [](double) {
    return Eigen::Quaterniond::Identity();
  };
  std::function<Eigen::Vector3d(double)> omega_body = [](double) {
    return Eigen::Vector3d::Zero();
  };
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  double pose_sigma_m = 0.0;
  double pose_sigma_rad = 0.0;
  std::mt19937 rng{7};

  ImuSample imu(TimeUs t_us) {
    const ImuNoise noise;
    std::normal_distribution<double> unit(0.0, 1.0);
    const auto white = [&](double density) -> Eigen::Vector3d {
      return density * std::sqrt(noise.rate_hz) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    };
    const double t = toSeconds(t_us);
    const Eigen::Vector3d f_body = q(t).conjugate() * (a_world(t) + Eigen::Vector3d(0.0, 0.0, kG));
    return ImuSample{t_us, omega_body(t) + gyro_bias + white(noise.gyro_noise_density),
                     f_body + accel_bias + white(noise.accel_noise_density)};
  }

  // Noisy pose at t, in a frame rotated by -yaw and shifted (the odometry's own world frame).
  void pose(TimeUs t_us, Eigen::Vector3d& p_odom, Eigen::Quaterniond& q_odom,
            double frame_yaw_rad = 0.0, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
    std::normal_distribution<double> unit(0.0, 1.0);
    const double t = toSeconds(t_us);
    const Eigen::Quaterniond q_odom_world = so3::yawRotation(-frame_yaw_rad);
    p_odom = q_odom_world * (p(t) - origin) +
             pose_sigma_m * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    q_odom = q_odom_world * q(t) *
             so3::exp(pose_sigma_rad * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
  }
};

// Feeds `s` from t = 0 to end_s: IMU at 200 Hz, poses at 20 Hz while `poses_until_s` (first pose
// at 0.5 s, after the accelerometer average has settled).
void drive(PoseImuFilter& filter, Scenario& s, double end_s, double poses_until_s) {
  const PoseImuFilter::Matrix6d cov =
      poseCov(std::max(s.pose_sigma_m, 1e-3), std::max(s.pose_sigma_rad, 0.05 * kDeg));
  for (TimeUs t = 0; t <= static_cast<TimeUs>(end_s * 1e6); t += kImuPeriodUs) {
    if (t >= 500'000 && t % 50'000 == 0 && toSeconds(t) <= poses_until_s) {
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      s.pose(t, p, q);
      ASSERT_TRUE(filter.updatePose(t, p, q, cov, 0)) << filter.rejectionReason();
    }
    ASSERT_TRUE(filter.addImu(s.imu(t))) << filter.rejectionReason();
  }
}

Eigen::Quaterniond tilted() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
}

TEST(PoseImuFilter, StartsUninitialisedAndNeedsImuBeforeThePose) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  EXPECT_FALSE(filter.initialized());
  EXPECT_FALSE(
      filter.updatePose(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), poseCov(), 0));
  EXPECT_THAT(std::string(filter.rejectionReason()), ::testing::HasSubstr("IMU"));
  EXPECT_FALSE(filter.initialized());
}

TEST(PoseImuFilter, InitialisesTiltFromAccelerometerAndHeadingFromPose) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  s.q = [](double) { return tilted(); };
  drive(filter, s, 0.5, 0.5);
  ASSERT_TRUE(filter.initialized());
  EXPECT_LT(filter.output().q_world_body.angularDistance(tilted()), 0.1 * kDeg);
  EXPECT_LT(filter.output().p_world.norm(), 1e-9);
}

TEST(PoseImuFilter, StaticImuDoesNotDriftInAttitude) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  s.q = [](double) { return tilted(); };
  drive(filter, s, 60.0, 0.5);  // one pose, then a minute of IMU only
  const PoseImuFilter::Output& out = filter.output();
  EXPECT_LT(out.q_world_body.angularDistance(tilted()), 0.2 * kDeg);
  EXPECT_LT(out.omega_body.norm(), 0.01);
  EXPECT_LT(out.a_body.norm(), 0.05);
  EXPECT_LT(out.alpha_body.norm(), 0.5);
}

TEST(PoseImuFilter, LearnsConstantBiasesFromPoses) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  s.q = [](double) { return tilted(); };
  s.gyro_bias = Eigen::Vector3d(0.01, -0.02, 0.03);
  s.accel_bias = Eigen::Vector3d(0.1, -0.05, 0.08);
  s.pose_sigma_m = 0.01;
  s.pose_sigma_rad = 0.5 * kDeg;
  drive(filter, s, 60.0, 60.0);
  EXPECT_LT((filter.output().gyro_bias - s.gyro_bias).norm(), 1e-3)
      << filter.output().gyro_bias.transpose();
  EXPECT_LT((filter.output().accel_bias - s.accel_bias).norm(), 0.03)
      << filter.output().accel_bias.transpose();
  EXPECT_LT(filter.output().q_world_body.angularDistance(tilted()), 0.3 * kDeg);
}

TEST(PoseImuFilter, TracksAcceleratingTurningBodyWithRatesAndAccelerations) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  // Accelerates at 0.4 m/s^2 along x while its yaw rate ramps at 0.2 rad/s^2.
  s.p = [](double t) { return Eigen::Vector3d(0.2 * t * t, 0.0, 1.0); };
  s.a_world = [](double) { return Eigen::Vector3d(0.4, 0.0, 0.0); };
  s.q = [](double t) { return so3::yawRotation(0.1 * t * t); };
  s.omega_body = [](double t) { return Eigen::Vector3d(0.0, 0.0, 0.2 * t); };
  drive(filter, s, 7.75, 7.75);
  // a_body comes from one raw accelerometer sample: its error is averaged over the last 0.25 s.
  Eigen::Vector3d a_body_error = Eigen::Vector3d::Zero();
  int samples = 0;
  for (TimeUs t_us = 7'755'000; t_us <= 8'000'000; t_us += kImuPeriodUs, ++samples) {
    if (t_us % 50'000 == 0) {
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      s.pose(t_us, p, q);
      ASSERT_TRUE(filter.updatePose(t_us, p, q, poseCov(1e-3, 0.05 * kDeg), 0));
    }
    ASSERT_TRUE(filter.addImu(s.imu(t_us)));
    const double t = toSeconds(t_us);
    a_body_error += filter.output().a_body - s.q(t).conjugate() * s.a_world(t);
  }
  const PoseImuFilter::Output& out = filter.output();
  const double t = 8.0;
  EXPECT_LT((out.v_world - Eigen::Vector3d(0.4 * t, 0.0, 0.0)).norm(), 0.02);
  EXPECT_LT((out.omega_body - Eigen::Vector3d(0.0, 0.0, 0.2 * t)).norm(), 0.01);
  EXPECT_NEAR(out.alpha_body.z(), 0.2, 0.05);
  EXPECT_LT(a_body_error.norm() / samples, 0.02);
  EXPECT_LT((out.v_body - out.q_world_body.conjugate() * out.v_world).norm(), 1e-12);
}

TEST(PoseImuFilter, OdometryRestartMovesTheAnchorNotTheOutput) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  s.p = [](double t) { return Eigen::Vector3d(0.5 * t, 0.0, 1.0); };
  drive(filter, s, 5.0, 5.0);
  const PoseImuFilter::Output before = filter.output();
  // The odometry restarts, its new world frame turned by 1.2 rad and 3 m away.
  const TimeUs t_us = 5'000'000;
  Eigen::Vector3d p_odom;
  Eigen::Quaterniond q_odom;
  s.pose(t_us, p_odom, q_odom, 1.2, Eigen::Vector3d(3.0, 1.0, 0.0));
  ASSERT_TRUE(filter.updatePose(t_us, p_odom, q_odom, poseCov(1e-3, 0.05 * kDeg), 1));
  const PoseImuFilter::Output& after = filter.output();
  EXPECT_EQ(after.reanchor_count, 1u);
  EXPECT_LT((after.p_world - before.p_world).norm(), 1e-3);
  EXPECT_LT((after.v_world - before.v_world).norm(), 1e-3);
  EXPECT_NEAR(so3::closestYaw(after.q_filter_odom.toRotationMatrix()), 1.2, 1e-3);
  // Later poses in the new frame keep the output on the true trajectory.
  for (TimeUs t = t_us + kImuPeriodUs; t <= 8'000'000; t += kImuPeriodUs) {
    ASSERT_TRUE(filter.addImu(s.imu(t)));
    if (t % 50'000 == 0) {
      s.pose(t, p_odom, q_odom, 1.2, Eigen::Vector3d(3.0, 1.0, 0.0));
      ASSERT_TRUE(filter.updatePose(t, p_odom, q_odom, poseCov(1e-3, 0.05 * kDeg), 1));
    }
  }
  EXPECT_LT((filter.output().p_world - s.p(8.0)).norm(), 0.01);
  EXPECT_EQ(filter.output().reanchor_count, 1u);
}

// The IMU stops for 3 s right after a hard acceleration while the odometry goes on: holding that
// last reading over the gap would integrate it into metres per second. The filter refuses the
// poses while the IMU is away and starts again once it is back.
TEST(PoseImuFilter, AnImuGapRestartsTheFilterInsteadOfIntegratingTheLastReading) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  drive(filter, s, 2.0, 2.0);
  ASSERT_TRUE(filter.initialized());
  ImuSample jolt = s.imu(2'005'000);
  jolt.accel_m_s2.x() += 3.0;
  ASSERT_TRUE(filter.addImu(jolt));
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
  int refused = 0;
  for (TimeUs t = 2'050'000; t < 5'000'000; t += 50'000) {
    s.pose(t, p, q);
    if (t > 2'505'000) {
      EXPECT_FALSE(filter.updatePose(t, p, q, poseCov(), 0)) << "at " << toSeconds(t) << " s";
      ++refused;
    } else {
      filter.updatePose(t, p, q, poseCov(), 0);
    }
  }
  EXPECT_GT(refused, 40);
  EXPECT_FALSE(filter.initialized());
  EXPECT_THAT(std::string(filter.rejectionReason()), ::testing::HasSubstr("IMU"));
  // The IMU is back: the next pose initialises the filter where the odometry says.
  for (TimeUs t = 5'000'000; t < 5'500'000; t += kImuPeriodUs) ASSERT_TRUE(filter.addImu(s.imu(t)));
  EXPECT_FALSE(filter.initialized());
  s.pose(5'500'000, p, q);
  ASSERT_TRUE(filter.updatePose(5'500'000, p, q, poseCov(), 0)) << filter.rejectionReason();
  for (TimeUs t = 5'500'000; t <= 6'000'000; t += kImuPeriodUs) {
    ASSERT_TRUE(filter.addImu(s.imu(t)));
    if (t % 50'000 == 0 && t > 5'500'000) {
      s.pose(t, p, q);
      ASSERT_TRUE(filter.updatePose(t, p, q, poseCov(), 0)) << filter.rejectionReason();
    }
  }
  EXPECT_TRUE(filter.initialized());
  EXPECT_LT(filter.output().p_world.norm(), 0.05);
  EXPECT_LT(filter.output().v_world.norm(), 0.1);
}

TEST(PoseImuFilter, RejectsBadInputWithoutChangingState) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  drive(filter, s, 1.0, 1.0);
  const PoseImuFilter::Output before = filter.output();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const TimeUs t = before.stamp_us + kImuPeriodUs;
  const auto unchanged = [&] {
    EXPECT_FALSE(filter.rejectionReason().empty());
    EXPECT_EQ(filter.output().stamp_us, before.stamp_us);
    EXPECT_EQ(filter.output().p_world, before.p_world);
    EXPECT_EQ(filter.output().P, before.P);
  };
  ImuSample bad = s.imu(t);
  bad.accel_m_s2.y() = nan;
  EXPECT_FALSE(filter.addImu(bad));
  unchanged();
  EXPECT_FALSE(filter.addImu(s.imu(before.stamp_us)));  // not newer than the state
  unchanged();
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  EXPECT_FALSE(filter.updatePose(t, Eigen::Vector3d(nan, 0, 0), q, poseCov(), 0));
  unchanged();
  EXPECT_FALSE(filter.updatePose(t, Eigen::Vector3d::Zero(), Eigen::Quaterniond(1.1, 0, 0, 0),
                                 poseCov(), 0));
  unchanged();
  PoseImuFilter::Matrix6d not_pd = poseCov();
  not_pd(2, 2) = -1e-4;
  EXPECT_FALSE(filter.updatePose(t, Eigen::Vector3d::Zero(), q, not_pd, 0));
  unchanged();
  EXPECT_FALSE(
      filter.updatePose(t, Eigen::Vector3d::Zero(), q, PoseImuFilter::Matrix6d::Zero(), 0));
  unchanged();
  // Older than the history (max_pose_delay_s, 0.3 s by default) reaches back.
  EXPECT_FALSE(
      filter.updatePose(before.stamp_us - 400'000, Eigen::Vector3d::Zero(), q, poseCov(), 0));
  unchanged();
  // Good input is taken again afterwards.
  EXPECT_TRUE(filter.addImu(s.imu(t)));
  EXPECT_TRUE(filter.rejectionReason().empty());
}

// A pose that arrives late (its stream's latency) is fused at its own time: the result is the one
// of fusing it in time order, up to rounding.
TEST(PoseImuFilter, LatePoseGivesTheSameStateAsInOrderFusion) {
  Scenario accelerating;
  accelerating.a_world = [](double t) { return Eigen::Vector3d(0.5 * std::sin(t), 0.3, 0.1); };
  accelerating.p = [](double t) {
    return Eigen::Vector3d(0.5 * (t - std::sin(t)), 0.15 * t * t, 0.05 * t * t);
  };
  accelerating.omega_body = [](double) { return Eigen::Vector3d(0.0, 0.0, 0.2); };
  accelerating.q = [](double t) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * t, Eigen::Vector3d::UnitZ()));
  };
  PoseImuFilter in_order{PoseImuFilterConfig{}};
  PoseImuFilter late{PoseImuFilterConfig{}};
  Scenario a = accelerating, b = accelerating;  // same noise sequence for both
  drive(in_order, a, 1.0, 1.0);
  drive(late, b, 1.0, 1.0);
  // Poses every 50 ms from t = 1.05 s, each delivered 40 ms (8 IMU samples) late to `late`.
  const TimeUs latency_us = 40'000;
  std::vector<std::pair<TimeUs, std::pair<Eigen::Vector3d, Eigen::Quaterniond>>> queue;
  for (TimeUs t = 1'000'000 + kImuPeriodUs; t <= 2'000'000; t += kImuPeriodUs) {
    const ImuSample imu_a = a.imu(t);
    const ImuSample imu_b = b.imu(t);
    ASSERT_TRUE(in_order.addImu(imu_a));
    ASSERT_TRUE(late.addImu(imu_b));
    if (t % 50'000 == 0 && t <= 1'950'000) {
      Eigen::Vector3d p;
      Eigen::Quaterniond q;
      a.pose(t, p, q);
      b.pose(t, p, q);
      ASSERT_TRUE(in_order.updatePose(t, p, q, poseCov(), 0));
      queue.push_back({t, {p, q}});
    }
    while (!queue.empty() && queue.front().first + latency_us <= t) {
      const auto& [stamp, pose] = queue.front();
      ASSERT_TRUE(late.updatePose(stamp, pose.first, pose.second, poseCov(), 0))
          << late.rejectionReason();
      queue.erase(queue.begin());
    }
  }
  // Both have now fused every pose up to 1.95 s and every IMU sample up to 2 s.
  ASSERT_EQ(in_order.output().stamp_us, late.output().stamp_us);
  EXPECT_LT((in_order.output().p_world - late.output().p_world).norm(), 1e-9);
  EXPECT_LT((in_order.output().v_world - late.output().v_world).norm(), 1e-9);
  EXPECT_LT(in_order.output().q_world_body.angularDistance(late.output().q_world_body), 1e-9);
  EXPECT_LT((in_order.output().P - late.output().P).norm(), 1e-9);
}

TEST(PoseImuFilter, HotPathDoesNotAllocate) {
  PoseImuFilter filter{PoseImuFilterConfig{}};
  Scenario s;
  s.q = [](double) { return tilted(); };
  drive(filter, s, 1.0, 1.0);
  std::vector<ImuSample> imu;
  for (TimeUs t = 1'005'000; t <= 3'000'000; t += kImuPeriodUs) imu.push_back(s.imu(t));
  const PoseImuFilter::Matrix6d cov = poseCov();
  const Eigen::Quaterniond q = tilted();
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const long before = hero::test::allocationCount();
  for (const ImuSample& sample : imu) {
    filter.addImu(sample);  // after 2.5 s without poses these include gravity updates
    if (sample.stamp_us % 50'000 == 0 && sample.stamp_us < 1'500'000) {
      filter.updatePose(sample.stamp_us, p, q, cov, 0);
    }
  }
  filter.updatePose(3'000'000, p + Eigen::Vector3d(5.0, 0.0, 0.0), q, cov, 3);  // a re-anchor
  EXPECT_EQ(hero::test::allocationCount() - before, 0);
  EXPECT_EQ(filter.output().reanchor_count, 1u);
}

TEST(PoseImuFilter, ConfigErrorsNameTheField) {
  PoseImuFilterConfig config;
  config.gravity_update_sigma_m_s2 = 0.0;
  try {
    PoseImuFilter filter(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("gravity_update_sigma_m_s2"));
  }
  config = PoseImuFilterConfig{};
  config.noise.gyro_random_walk = std::numeric_limits<double>::infinity();
  EXPECT_THROW(PoseImuFilter{config}, std::invalid_argument);
  config = PoseImuFilterConfig{};
  config.max_imu_gap_s = 0.0;
  try {
    PoseImuFilter filter(config);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("max_imu_gap_s"));
  }
}

}  // namespace

TEST(PoseImuFilter, AtRestZeroVelocityUpdatesStopTheImuOnlyDrift) {
  // One pose, then 18 s of IMU alone with an accelerometer bias the poses never revealed: alone
  // the filter's position runs away; at rest (landed, motors stopped) it stays put and the
  // horizontal bias shows up in the estimate instead.
  for (const bool at_rest : {false, true}) {
    PoseImuFilter filter{PoseImuFilterConfig{}};
    Scenario s;
    s.accel_bias = Eigen::Vector3d(0.2, -0.1, 0.0);
    filter.setAtRest(at_rest);
    drive(filter, s, 18.5, 0.5);
    const double moved = filter.output().p_world.norm();
    RecordProperty(at_rest ? "moved_at_rest_m" : "moved_m", std::to_string(moved));
    if (at_rest) {
      EXPECT_LT(moved, 0.05);
      EXPECT_LT(filter.output().v_world.norm(), 0.02);
    } else {
      EXPECT_GT(moved, 1.0);
    }
  }
}

}  // namespace hero::estimation
