#include <gtest/gtest.h>

#include <cmath>

#include "estimation/checks/divergence_check.hpp"
#include "estimation/checks/jump_check.hpp"
#include "estimation/checks/metrics_check.hpp"

using namespace hero::estimation;

namespace {
OdometrySample at(hero::TimeUs t, double x) {
  OdometrySample s;
  s.stamp_us = t;
  s.fields = kPosition | kAttitude;
  s.p_world = {x, 0, 0};
  return s;
}
}  // namespace

TEST(JumpCheck, SmoothMotionPassesAndAJumpFailsAtThatSample) {
  JumpCheck jc(JumpThresholds{});
  double x = 0;
  for (int k = 0; k < 40; ++k, x += 0.05)
    EXPECT_TRUE(jc.evaluate(at(k * 50'000, x)).pass);  // 1 m/s
  const CheckResult r = jc.evaluate(at(40 * 50'000, x + 0.5));
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.value, 0.55, 1e-9);  // the jump plus the step's own motion
  EXPECT_NEAR(r.threshold, 4.0 * 0.05 + 0.05, 1e-9);
  // The next sample continues from the jumped position: no further failure.
  EXPECT_TRUE(jc.evaluate(at(41 * 50'000, x + 0.55)).pass);
}

TEST(JumpCheck, UsesVelocityWhenProvided) {
  JumpCheck jc(JumpThresholds{});
  OdometrySample a = at(0, 0);
  a.fields |= kBodyVelocity;
  a.v_body = {2, 0, 0};
  OdometrySample b = at(50'000, 0.1);
  b.fields |= kBodyVelocity;
  b.v_body = {2, 0, 0};
  EXPECT_TRUE(jc.evaluate(a).pass);
  EXPECT_TRUE(jc.evaluate(b).pass);
  OdometrySample c = at(100'000, 0.25);  // predicted 0.2; 0.05 off is inside accel*dt^2/2 + margin
  c.fields |= kBodyVelocity;
  c.v_body = {2, 0, 0};
  EXPECT_TRUE(jc.evaluate(c).pass);
  OdometrySample d = at(150'000, 0.25);  // stopped dead in 50 ms: 0.1 off prediction, and dv = 2
  d.fields |= kBodyVelocity;
  d.v_body = {0, 0, 0};
  EXPECT_FALSE(jc.evaluate(d).pass);
}

TEST(JumpCheck, AStreamIsAllowedTheVelocityNoiseItReports) {
  // A velocity-only stream (optical flow) whose velocity steps by 1.3 m/s in 50 ms: beyond the
  // kinematic limit (15 m/s^2 x 0.05 s + 0.2 m/s = 0.95 m/s) for a stream that claims 0.02 m/s,
  // within it for one that reports 0.2 m/s per axis (+ 4 x sqrt(2 x 3 x 0.04) = 1.96 m/s; 0.02 m/s
  // adds 0.2).
  const auto flow = [](hero::TimeUs t, double vx, double sigma) {
    OdometrySample s;
    s.stamp_us = t;
    s.fields = kBodyVelocity;
    s.v_body = {vx, 0, 0};
    s.has_v_cov = true;
    s.v_cov = Eigen::Matrix3d::Identity() * sigma * sigma;
    return s;
  };
  for (const double sigma : {0.02, 0.2}) {
    JumpCheck jc(JumpThresholds{});
    EXPECT_TRUE(jc.evaluate(flow(0, 0.5, sigma)).pass);
    const CheckResult r = jc.evaluate(flow(50'000, 1.8, sigma));
    EXPECT_EQ(r.pass, sigma > 0.1) << "sigma " << sigma;
    if (!r.pass) {
      EXPECT_NEAR(r.threshold, 0.95 + 4.0 * std::sqrt(6.0 * sigma * sigma), 1e-9);
    }
  }
  // Without the allowance (velocity_sigmas 0) the noisy stream fails too.
  JumpThresholds strict;
  strict.velocity_sigmas = 0.0;
  JumpCheck jc(strict);
  EXPECT_TRUE(jc.evaluate(flow(0, 0.5, 0.2)).pass);
  EXPECT_FALSE(jc.evaluate(flow(50'000, 1.8, 0.2)).pass);
}

TEST(JumpCheck, AttitudeJumpFails) {
  JumpCheck jc(JumpThresholds{});
  EXPECT_TRUE(jc.evaluate(at(0, 0)).pass);
  OdometrySample s = at(50'000, 0);
  s.q_world_body = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  const CheckResult r = jc.evaluate(s);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.value, 0.5, 1e-9);
}

TEST(JumpCheck, ResetCounterBumpIsNotAJump) {
  JumpCheck jc(JumpThresholds{});
  EXPECT_TRUE(jc.evaluate(at(0, 5.0)).pass);
  OdometrySample s = at(50'000, 0.0);
  s.reset_counter = 1;
  EXPECT_TRUE(jc.evaluate(s).pass);
}

TEST(DivergenceCheck, TraceCeilingAndGrowthRate) {
  DivergenceThresholds th;
  th.max_position_cov_trace_m2 = 1.0;
  th.max_trace_growth_m2_s = 0.5;
  DivergenceCheck dc(th);
  auto withTrace = [](hero::TimeUs t, double trace) {
    OdometrySample s = at(t, 0);
    s.has_pose_cov = true;
    s.pose_cov.setIdentity();
    s.pose_cov.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() * trace / 3.0;
    return s;
  };
  for (int k = 0; k < 20; ++k)
    EXPECT_TRUE(dc.evaluate(withTrace(k * 50'000, 0.01 + 0.001 * k)).pass);
  // Growth of 2 m^2/s: fails on the rate long before the ceiling.
  bool failed_on_growth = false;
  for (int k = 20; k < 40 && !failed_on_growth; ++k) {
    const CheckResult r = dc.evaluate(withTrace(k * 50'000, 0.03 + 0.1 * (k - 20)));
    if (!r.pass) {
      failed_on_growth = std::string(r.reason).find("growing") != std::string::npos;
      EXPECT_LT(r.value, 2.01);
    }
  }
  EXPECT_TRUE(failed_on_growth);
  DivergenceCheck fresh(th);
  EXPECT_FALSE(fresh.evaluate(withTrace(0, 1.5)).pass);
  EXPECT_TRUE(fresh.evaluate(at(50'000, 0)).pass);  // no covariance: nothing to judge
}

TEST(MetricsCheck, ThresholdsFromConfigurationAndUnreportedFigures) {
  MetricThresholds th;
  th.min_tracked_features = 30;
  th.max_fitness = 0.2;
  StreamMetrics m;
  EXPECT_TRUE(checkMetrics(m, th).pass);  // nothing reported
  m.tracked_features = 25;
  CheckResult r = checkMetrics(m, th);
  EXPECT_FALSE(r.pass);
  EXPECT_STREQ(r.reason, "too few tracked features");
  EXPECT_DOUBLE_EQ(r.value, 25);
  m.tracked_features = 80;
  m.fitness = 0.5;
  r = checkMetrics(m, th);
  EXPECT_FALSE(r.pass);
  EXPECT_STREQ(r.reason, "scan-match fitness too poor");
  m.fitness = 0.1;
  m.inliers = 1;  // no inlier threshold configured
  EXPECT_TRUE(checkMetrics(m, th).pass);
}
