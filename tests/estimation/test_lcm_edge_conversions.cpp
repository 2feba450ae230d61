// Conversions between the estimation records and hero_lcm: every field survives a round trip, the
// wire constants are the C++ enum values, and odd input is mapped, not rejected or crashed on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "estimation/lcm_edge/lcm_conversions.hpp"

namespace hero::estimation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LcmConstants, EqualTheCppEnums) {
  using O = hero_lcm::odometry_t;
  EXPECT_EQ(O::FIELD_POSITION, kPosition);
  EXPECT_EQ(O::FIELD_ATTITUDE, kAttitude);
  EXPECT_EQ(O::FIELD_BODY_VELOCITY, kBodyVelocity);
  EXPECT_EQ(O::FIELD_ANGULAR_RATE, kAngularRate);
  EXPECT_EQ(O::FIELD_HEIGHT, kHeight);
  EXPECT_EQ(O::FIELD_VERTICAL_VELOCITY, kVerticalVelocity);

  using S = hero_lcm::stream_status_t;
  EXPECT_EQ(S::STATE_PROBATION, static_cast<int>(StreamState::Probation));
  EXPECT_EQ(S::STATE_HEALTHY, static_cast<int>(StreamState::Healthy));
  EXPECT_EQ(S::STATE_FAILED, static_cast<int>(StreamState::Failed));
  EXPECT_EQ(S::STATE_REINITIALIZING, static_cast<int>(StreamState::Reinitializing));

  using E = hero_lcm::resiliency_event_t;
  EXPECT_EQ(E::KIND_CHECK_FAILED, static_cast<int>(EventKind::CheckFailed));
  EXPECT_EQ(E::KIND_TRANSITION, static_cast<int>(EventKind::Transition));
  EXPECT_EQ(E::KIND_REINIT_REQUEST, static_cast<int>(EventKind::ReinitRequest));
  EXPECT_EQ(E::KIND_GAVE_UP, static_cast<int>(EventKind::GaveUp));
  EXPECT_EQ(E::KIND_SWITCH, static_cast<int>(EventKind::Switch));
  EXPECT_EQ(E::KIND_RESET, static_cast<int>(EventKind::Reset));
  EXPECT_EQ(E::KIND_INCONSISTENT, static_cast<int>(EventKind::Inconsistent));
  EXPECT_EQ(E::KIND_REJECTED, static_cast<int>(EventKind::Rejected));
  EXPECT_EQ(E::KIND_IMU_HEALTH, static_cast<int>(EventKind::ImuHealth));
}

OdometrySample fullSample() {
  OdometrySample s;
  s.stamp_us = 1'234'567;
  s.fields = kPosition | kAttitude | kBodyVelocity | kAngularRate | kHeight | kVerticalVelocity;
  s.p_world = {1.0, -2.0, 3.5};
  s.q_world_body =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  s.v_body = {0.1, 0.2, -0.3};
  s.omega_body = {-0.01, 0.02, 0.5};
  s.height_m = 1.8;
  s.vz_m_s = -0.4;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) s.pose_cov(r, c) = 10.0 * r + c;  // asymmetric: catches transposes
  s.has_pose_cov = true;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.v_cov(r, c) = 0.1 * (3 * r + c);
  s.has_v_cov = true;
  s.reset_counter = 4'000'000'000u;
  s.metrics.tracked_features = 85;
  s.metrics.inliers = 60;
  s.metrics.fitness = kNaN;
  s.metrics.degeneracy = 0.2;
  return s;
}

TEST(LcmConversions, OdometryRoundTripsEveryField) {
  const OdometrySample in = fullSample();
  hero_lcm::odometry_t msg{};
  toLcm(in, msg);
  OdometrySample out;
  fromLcm(msg, out);

  EXPECT_EQ(out.stamp_us, in.stamp_us);
  EXPECT_EQ(out.fields, in.fields);
  EXPECT_EQ(out.p_world, in.p_world);
  EXPECT_EQ(out.q_world_body.coeffs(), in.q_world_body.coeffs());
  EXPECT_EQ(out.v_body, in.v_body);
  EXPECT_EQ(out.omega_body, in.omega_body);
  EXPECT_EQ(out.height_m, in.height_m);
  EXPECT_EQ(out.vz_m_s, in.vz_m_s);
  EXPECT_TRUE(out.has_pose_cov);
  EXPECT_EQ(out.pose_cov, in.pose_cov);
  EXPECT_TRUE(out.has_v_cov);
  EXPECT_EQ(out.v_cov, in.v_cov);
  EXPECT_EQ(out.reset_counter, in.reset_counter);
  EXPECT_EQ(out.metrics.tracked_features, 85);
  EXPECT_EQ(out.metrics.inliers, 60);
  EXPECT_TRUE(std::isnan(out.metrics.fitness));
  EXPECT_EQ(out.metrics.degeneracy, 0.2);
}

TEST(LcmConversions, OdometryWireLayoutIsWxyzAndRowMajor) {
  OdometrySample in = fullSample();
  in.q_world_body = Eigen::Quaterniond(0.1, 0.2, 0.3, 0.4);  // w x y z, deliberately not unit
  hero_lcm::odometry_t msg{};
  toLcm(in, msg);
  EXPECT_EQ(msg.orientation[0], 0.1);
  EXPECT_EQ(msg.orientation[1], 0.2);
  EXPECT_EQ(msg.orientation[2], 0.3);
  EXPECT_EQ(msg.orientation[3], 0.4);
  EXPECT_EQ(msg.pose_covariance[1], in.pose_cov(0, 1));
  EXPECT_EQ(msg.pose_covariance[6], in.pose_cov(1, 0));
  EXPECT_EQ(msg.velocity_covariance[5], in.v_cov(1, 2));
  EXPECT_EQ(msg.fields,
            hero_lcm::odometry_t::FIELD_POSITION | hero_lcm::odometry_t::FIELD_ATTITUDE |
                hero_lcm::odometry_t::FIELD_BODY_VELOCITY |
                hero_lcm::odometry_t::FIELD_ANGULAR_RATE | hero_lcm::odometry_t::FIELD_HEIGHT |
                hero_lcm::odometry_t::FIELD_VERTICAL_VELOCITY);
}

TEST(LcmConversions, OdometryWithBadValuesIsMappedNotJudged) {
  hero_lcm::odometry_t msg{};
  msg.fields = -1;  // every bit, including ones no stream defines
  for (double& v : msg.position) v = kNaN;
  for (double& v : msg.orientation) v = 0.0;
  msg.velocity_body[0] = std::numeric_limits<double>::infinity();
  msg.has_pose_covariance = true;
  for (double& v : msg.pose_covariance) v = kNaN;
  msg.has_velocity_covariance = false;
  for (double& v : msg.velocity_covariance) v = kNaN;  // unflagged garbage
  msg.reset_counter = -1;

  OdometrySample out;
  fromLcm(msg, out);
  EXPECT_EQ(out.fields, 0xFF);
  EXPECT_TRUE(std::isnan(out.p_world.x()));
  EXPECT_EQ(out.q_world_body.norm(), 0.0);
  EXPECT_TRUE(std::isinf(out.v_body.x()));
  EXPECT_TRUE(out.has_pose_cov);
  EXPECT_TRUE(std::isnan(out.pose_cov(2, 3)));
  EXPECT_FALSE(out.has_v_cov);
  EXPECT_TRUE(out.v_cov.isZero());
  EXPECT_EQ(out.reset_counter, 0xFFFFFFFFu);
}

TEST(LcmConversions, ImuRoundTrips) {
  ImuSample in;
  in.stamp_us = 99;
  in.gyro_rad_s = {0.1, -0.2, 0.3};
  in.accel_m_s2 = {0.0, 0.5, 9.81};
  hero_lcm::imu_t msg{};
  toLcm(in, msg);
  ImuSample out;
  fromLcm(msg, out);
  EXPECT_EQ(out.stamp_us, 99);
  EXPECT_EQ(out.gyro_rad_s, in.gyro_rad_s);
  EXPECT_EQ(out.accel_m_s2, in.accel_m_s2);
}

HeroState twoStreamState() {
  HeroState s;
  s.stamp_us = 5'000'000;
  s.valid = true;
  s.p_world = {4.0, 5.0, 1.5};
  s.q_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()));
  s.v_body = {0.5, 0.0, 0.1};
  s.omega_body = {0.0, 0.0, 0.2};
  s.a_body = {0.3, -0.1, 0.0};
  s.alpha_body = {0.0, 0.05, 0.0};
  s.height_m = 1.4;
  s.quality = {true, true, false, true, true};
  s.selected = 1;
  s.frame_breaks = 3;
  s.streams.resize(2);
  s.streams[0] = {StreamState::Reinitializing, 2, false, 7};
  s.streams[1] = {StreamState::Healthy, 0, false, 0};
  return s;
}

TEST(LcmConversions, HeroStateRoundTripsWithStreamNames) {
  const HeroState in = twoStreamState();
  const std::vector<std::string> names = {"lio", "vio"};
  hero_lcm::hero_state_t msg{};
  toLcm(in, names, msg);
  EXPECT_EQ(msg.selected, "vio");
  ASSERT_EQ(msg.num_streams, 2);
  EXPECT_EQ(msg.streams[0].name, "lio");
  EXPECT_EQ(msg.streams[0].state, hero_lcm::stream_status_t::STATE_REINITIALIZING);

  HeroState out;
  std::vector<std::string> out_names;
  fromLcm(msg, out, out_names);
  EXPECT_EQ(out_names, names);
  EXPECT_EQ(out.stamp_us, in.stamp_us);
  EXPECT_TRUE(out.valid);
  EXPECT_EQ(out.p_world, in.p_world);
  EXPECT_EQ(out.q_world_body.coeffs(), in.q_world_body.coeffs());
  EXPECT_EQ(out.v_body, in.v_body);
  EXPECT_EQ(out.omega_body, in.omega_body);
  EXPECT_EQ(out.a_body, in.a_body);
  EXPECT_EQ(out.alpha_body, in.alpha_body);
  EXPECT_EQ(out.height_m, in.height_m);
  EXPECT_EQ(out.quality, in.quality);
  EXPECT_EQ(out.selected, 1);
  EXPECT_EQ(out.frame_breaks, 3u);
  ASSERT_EQ(out.streams.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out.streams[i].state, in.streams[i].state);
    EXPECT_EQ(out.streams[i].reinit_attempts, in.streams[i].reinit_attempts);
    EXPECT_EQ(out.streams[i].gave_up, in.streams[i].gave_up);
    EXPECT_EQ(out.streams[i].last_reset_counter, in.streams[i].last_reset_counter);
  }
}

TEST(LcmConversions, HeroStateWithoutSelectionNamesNone) {
  HeroState in = twoStreamState();
  in.selected = -1;
  in.valid = false;
  hero_lcm::hero_state_t msg{};
  toLcm(in, std::vector<std::string>{"lio", "vio"}, msg);
  EXPECT_EQ(msg.selected, "");

  HeroState out;
  std::vector<std::string> names;
  fromLcm(msg, out, names);
  EXPECT_EQ(out.selected, -1);
  EXPECT_FALSE(out.valid);
}

TEST(LcmConversions, HeroStateReusesItsMessage) {
  const std::vector<std::string> names = {"lio", "vio"};
  hero_lcm::hero_state_t msg{};
  toLcm(twoStreamState(), names, msg);
  HeroState fewer = twoStreamState();
  fewer.streams.resize(1);
  fewer.selected = 0;
  toLcm(fewer, names, msg);
  EXPECT_EQ(msg.num_streams, 1);
  EXPECT_EQ(msg.streams.size(), 1u);
  EXPECT_EQ(msg.selected, "lio");
}

TEST(LcmConversions, HeroStateWithInconsistentCountIsClamped) {
  hero_lcm::hero_state_t msg{};
  toLcm(twoStreamState(), std::vector<std::string>{"lio", "vio"}, msg);
  HeroState out;
  std::vector<std::string> names;

  msg.num_streams = 5;
  fromLcm(msg, out, names);
  EXPECT_EQ(out.streams.size(), 2u);
  EXPECT_EQ(names.size(), 2u);

  msg.num_streams = -3;
  fromLcm(msg, out, names);
  EXPECT_TRUE(out.streams.empty());
  EXPECT_EQ(out.selected, -1);

  msg.num_streams = 2;
  msg.selected = "nobody";
  fromLcm(msg, out, names);
  EXPECT_EQ(out.selected, -1);
}

TEST(LcmConversions, ReinitRequestRoundTrips) {
  const ReinitRequest in{123, "vio", 2, "rate: 3 periods without a sample"};
  hero_lcm::reinit_request_t msg{};
  toLcm(in, msg);
  ReinitRequest out;
  fromLcm(msg, out);
  EXPECT_EQ(out.stamp_us, 123);
  EXPECT_EQ(out.stream, "vio");
  EXPECT_EQ(out.attempt, 2u);
  EXPECT_EQ(out.reason, in.reason);
}

TEST(LcmConversions, ResiliencyEventRoundTrips) {
  const ResiliencyEvent in{456,
                           EventKind::Transition,
                           "lio",
                           StreamState::Healthy,
                           StreamState::Failed,
                           "jump: 2.1 m in 0.05 s"};
  hero_lcm::resiliency_event_t msg{};
  toLcm(in, msg);
  EXPECT_EQ(msg.kind, hero_lcm::resiliency_event_t::KIND_TRANSITION);
  ResiliencyEvent out;
  fromLcm(msg, out);
  EXPECT_EQ(out.stamp_us, 456);
  EXPECT_EQ(out.kind, EventKind::Transition);
  EXPECT_EQ(out.stream, "lio");
  EXPECT_EQ(out.from, StreamState::Healthy);
  EXPECT_EQ(out.to, StreamState::Failed);
  EXPECT_EQ(out.reason, in.reason);
}

}  // namespace
}  // namespace hero::estimation
