#include <gtest/gtest.h>

#include "estimation/stream_supervisor.hpp"

using namespace hero::estimation;
using hero::TimeUs;

namespace {
StreamConfig config() {
  StreamConfig c;
  c.name = "vio";
  c.reinit.max_attempts = 2;
  c.reinit.backoff_s = 0.5;
  c.reinit.backoff_factor = 2.0;
  c.reinit.timeout_s = 1.0;
  c.reinit.probation_s = 2.0;
  return c;
}
const CheckResult kBad =
    CheckResult::fail("jump", 0.5, 0.25, "position jump beyond kinematic limit (m)");
}  // namespace

TEST(StreamSupervisor, FullCycleWithEventsAndTimestamps) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  EXPECT_EQ(s.state(), StreamState::Probation);
  s.sampleArrived(0);
  s.step(1'999'999, true, log);
  EXPECT_EQ(s.state(), StreamState::Probation);
  s.step(2'000'000, true, log);
  EXPECT_EQ(s.state(), StreamState::Healthy);

  s.fail(3'000'000, kBad, log);
  EXPECT_EQ(s.state(), StreamState::Failed);
  s.step(3'499'999, true, log);  // back-off of 0.5 s before the first request
  EXPECT_TRUE(log.requests.empty());
  s.step(3'500'000, true, log);
  EXPECT_EQ(s.state(), StreamState::Reinitializing);
  ASSERT_EQ(log.requests.size(), 1u);
  EXPECT_EQ(log.requests[0].stream, "vio");
  EXPECT_EQ(log.requests[0].attempt, 1u);
  EXPECT_EQ(log.requests[0].stamp_us, 3'500'000);

  s.restarted(3'800'000, 1, log);
  EXPECT_EQ(s.state(), StreamState::Probation);
  s.step(5'800'000, true, log);
  EXPECT_EQ(s.state(), StreamState::Healthy);
  EXPECT_EQ(s.status().reinit_attempts, 0u);

  // Every transition left an event naming the stream, with a reason.
  int transitions = 0;
  for (const auto& e : log.events) {
    EXPECT_EQ(e.stream, "vio");
    EXPECT_FALSE(e.reason.empty());
    if (e.kind == EventKind::Transition) ++transitions;
  }
  EXPECT_EQ(transitions, 5);  // P->H, H->F, F->R, R->P, P->H
  EXPECT_EQ(log.events[1].kind, EventKind::CheckFailed);
  EXPECT_NE(log.events[1].reason.find("jump"), std::string::npos);
}

TEST(StreamSupervisor, BacksOffAndGivesUp) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.step(2'000'000, true, log);
  s.fail(2'000'000, kBad, log);
  s.step(2'500'000, true, log);  // attempt 1 after 0.5 s
  ASSERT_EQ(log.requests.size(), 1u);
  s.step(3'500'000, true, log);  // no restart within 1 s: Failed again, next wait 1.0 s
  EXPECT_EQ(s.state(), StreamState::Failed);
  s.step(4'499'999, true, log);
  EXPECT_EQ(log.requests.size(), 1u);
  s.step(4'500'000, true, log);
  ASSERT_EQ(log.requests.size(), 2u);
  EXPECT_EQ(log.requests[1].attempt, 2u);
  s.step(5'500'000, true, log);  // timeout again: attempts spent
  EXPECT_EQ(s.state(), StreamState::Failed);
  EXPECT_TRUE(s.status().gave_up);
  EXPECT_EQ(log.events.back().kind, EventKind::GaveUp);
  s.step(100'000'000, true, log);
  EXPECT_EQ(log.requests.size(), 2u);
}

TEST(StreamSupervisor, FailureDuringProbationGoesBackToFailed) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.fail(1'000'000, kBad, log);
  EXPECT_EQ(s.state(), StreamState::Failed);
  s.fail(1'100'000, kBad, log);  // already failed: no second event
  int failed_checks = 0;
  for (const auto& e : log.events) failed_checks += e.kind == EventKind::CheckFailed;
  EXPECT_EQ(failed_checks, 1);
}

TEST(StreamSupervisor, StreamWithoutResetCounterEndsReinitByPublishing) {
  StreamConfig c = config();
  c.reinit.expect_reset = false;
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.step(2'000'000, true, log);
  s.fail(2'000'000, kBad, log);
  s.step(2'500'000, true, log);
  EXPECT_EQ(s.state(), StreamState::Reinitializing);
  EXPECT_FALSE(s.restartsByPublishing(2'500'000));  // not newer than the request
  ASSERT_TRUE(s.restartsByPublishing(2'600'000));
  s.restarted(2'600'000, 0, log);
  EXPECT_EQ(s.state(), StreamState::Probation);
}

TEST(StreamSupervisor, ProbationWaitsUntilPeersVouchForTheStream) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.step(5'000'000, false, log);
  EXPECT_EQ(s.state(), StreamState::Probation);
  s.step(5'100'000, true, log);
  EXPECT_EQ(s.state(), StreamState::Healthy);
}

TEST(StreamSupervisor, AnOutsideRequestRevivesAStreamThatGaveUpAndSkipsTheBackOff) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.step(2'000'000, true, log);
  s.fail(2'000'000, kBad, log);
  s.step(2'500'000, true, log);
  s.step(3'500'000, true, log);
  s.step(4'500'000, true, log);
  s.step(5'500'000, true, log);
  ASSERT_TRUE(s.status().gave_up);
  ASSERT_EQ(log.requests.size(), 2u);
  s.requestReinit(60'000'000, "landed, dust settled", log);
  EXPECT_FALSE(s.status().gave_up);
  EXPECT_EQ(s.state(), StreamState::Failed);
  s.step(60'000'000, true, log);  // no back-off: the request goes out at once
  ASSERT_EQ(log.requests.size(), 3u);
  EXPECT_EQ(log.requests[2].attempt, 1u);  // a fresh budget
  EXPECT_EQ(s.state(), StreamState::Reinitializing);
}

TEST(StreamSupervisor, AnOutsideRequestTakesAHealthyStreamThroughReinit) {
  const StreamConfig c = config();
  StreamSupervisor s(c);
  EventLog log;
  s.sampleArrived(0);
  s.step(2'000'000, true, log);
  ASSERT_EQ(s.state(), StreamState::Healthy);
  s.requestReinit(3'000'000, "asked by name", log);
  EXPECT_EQ(s.state(), StreamState::Failed);
  EXPECT_NE(log.events.back().reason.find("asked by name"), std::string::npos);
  s.step(3'000'000, true, log);
  ASSERT_EQ(log.requests.size(), 1u);
  s.restarted(3'200'000, 1, log);
  EXPECT_EQ(s.state(), StreamState::Probation);
}
