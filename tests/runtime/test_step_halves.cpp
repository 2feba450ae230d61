// The two halves of the stack's control period, each alone as the onboard processes use them: the
// estimator's (what it reports and when) and the executive's (acting on a state it is handed,
// sending the tree's re-inits to its target with the tick's time).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "estimation/odometry_sample.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "runtime/estimator_step.hpp"
#include "runtime/executive_step.hpp"
#include "tests/runtime/tree_file.hpp"

using namespace hero;

namespace {

estimation::ResiliencyConfig twoStreams() {
  estimation::ResiliencyConfig c;
  for (int i = 0; i < 2; ++i) {
    estimation::StreamConfig s;
    s.name = "s" + std::to_string(i);
    s.rank = i;
    s.reinit.probation_s = 1.0;
    c.streams.push_back(s);
  }
  return c;
}

estimation::OdometrySample atRest(TimeUs t) {
  estimation::OdometrySample s;
  s.stamp_us = t;
  s.fields = estimation::kPosition | estimation::kAttitude;
  return s;
}

bool mentions(const runtime::Estimate& e, const std::string& stream) {
  for (const auto& ev : e.events) {
    if (ev.stream == stream) return true;
  }
  return false;
}

TEST(EstimatorStep, WhatTheLogicLogsBetweenTwoEstimatesIsReportedByTheNextOnce) {
  runtime::EstimatorStep step(twoStreams());
  step.estimate(5'000);
  estimation::OdometrySample bad = atRest(6'000);
  bad.p_world.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(step.addOdometry(step.streamIndex("s0"), bad));  // refused: an event says why
  const runtime::Estimate& next = step.estimate(10'000);
  EXPECT_TRUE(mentions(next, "s0")) << "the refusal logged between the two estimates";
  EXPECT_FALSE(mentions(step.estimate(15'000), "s0")) << "reported once";
}

TEST(EstimatorStep, AnExecutivesReinitRequestIsReportedByTheNextEstimate) {
  runtime::EstimatorStep step(twoStreams());
  step.estimate(5'000);
  mobility::ReinitSelection selection;
  selection.failed = false;
  selection.names = {"s1"};
  EXPECT_EQ(step.requestReinit(selection, 6'000), 1);
  const runtime::Estimate& next = step.estimate(10'000);
  ASSERT_EQ(next.reinit_requests.size(), 1u);
  EXPECT_EQ(next.reinit_requests[0].stream, "s1");
  EXPECT_TRUE(mentions(next, "s1"));
  selection.names = {"no_such_stream"};
  EXPECT_THROW(step.requestReinit(selection, 11'000), std::invalid_argument);
}

runtime::ExecutiveConfig withTree(const std::string& tree_path) {
  runtime::ExecutiveConfig c;
  c.controller.nominal_dt_s = 0.005;
  runtime::MissionConfig mission;
  mission.tree_path = tree_path;
  c.mission = mission;
  return c;
}

TEST(ExecutiveStep, TheTreesReinitGoesToItsTargetWithTheTicksTime) {
  std::vector<std::pair<std::vector<std::string>, TimeUs>> asked;
  runtime::ExecutiveStep step(
      withTree(hero::test::writeMainTree(
          "target", "<Sequence><RequestReinit streams=\"lio\"/><Hover/></Sequence>")),
      [&](const mobility::ReinitSelection& selection, TimeUs now_us) {
        asked.emplace_back(selection.names, now_us);
        return 1;
      });
  const estimation::HeroState state;  // not valid: the tree still ticks
  EXPECT_TRUE(step.act(5'000, state, {}).ticked);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0].first, std::vector<std::string>{"lio"});
  EXPECT_EQ(asked[0].second, 5'000);
  EXPECT_EQ(step.treeReinitRequests(), 1);
  EXPECT_FALSE(step.act(10'000, state, {}).ticked) << "the next tick is due at 100 ms";
}

TEST(ExecutiveStep, AMissionWithoutAReinitTargetIsRefused) {
  EXPECT_THROW(
      runtime::ExecutiveStep(withTree(hero::test::writeMainTree("no_target", "<Hover/>")), {}),
      std::invalid_argument);
  runtime::ExecutiveConfig scripted;
  scripted.controller.nominal_dt_s = 0.005;
  EXPECT_NO_THROW(runtime::ExecutiveStep(scripted, {}));
}

}  // namespace
