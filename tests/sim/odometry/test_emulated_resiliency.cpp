// The emulated streams fed into the real resiliency logic: their samples must pass its validity,
// jump, divergence and consistency checks while healthy, and their failures must be caught by it.
#include <gtest/gtest.h>

#include "estimation/resiliency_logic.hpp"
#include "tests/sim/odometry/flight.hpp"

using namespace hero::sim;
using namespace hero::estimation;
using hero::fromSeconds;
using hero::TimeUs;

namespace {

ResiliencyConfig resiliencyConfig() {
  ResiliencyConfig c;
  const FieldMask pose = kPosition | kAttitude | kBodyVelocity | kAngularRate;
  StreamConfig vio;
  vio.name = "vio";
  vio.rank = 0;
  vio.nominal_rate_hz = 20.0;
  vio.provides = pose;
  vio.metrics.min_tracked_features = 30.0;
  // The rate check counts the stamps up to `now`, so the samples still in flight (latency L) are
  // missing from the count. Just after a (re)start, when it judges spans as short as two periods P,
  // a stream on time shows as little as 1 / (2 + L / P) of its rate: 0.36 for the VIO, 0.38 for
  // the LIO. The default 0.5 fails every stream with a latency at its first samples.
  vio.rate.min_fraction = 0.3;
  vio.reinit.timeout_s = 10.0;
  vio.reinit.max_attempts = 5;
  StreamConfig lio = vio;
  lio.name = "lio";
  lio.rank = 1;
  lio.nominal_rate_hz = 10.0;
  lio.metrics = {};
  lio.metrics.max_fitness = 0.15;
  lio.metrics.max_degeneracy = 0.7;
  StreamConfig flow = vio;
  flow.name = "flow";
  flow.rank = 2;
  flow.provides = kBodyVelocity | kHeight | kVerticalVelocity;
  flow.metrics = {};
  flow.metrics.min_tracked_features = 20.0;
  c.streams = {vio, lio, flow};
  return c;
}

bool hasEvent(const std::vector<ResiliencyEvent>& events, EventKind kind, const std::string& stream,
              double after_s = 0.0) {
  for (const auto& e : events) {
    if (e.kind == kind && e.stream == stream && e.stamp_us >= fromSeconds(after_s)) return true;
  }
  return false;
}

}  // namespace

TEST(EmulatedResiliency, VioFailureInDustIsDetectedAndLioSelected) {
  // Take off, fly into a dust cloud of 0.7 (until 30 s, then settling), land in it. Dust 0.7 blinds
  // the cameras but leaves the LiDAR tracking.
  test::Flight f(test::cloudAhead(0.7),
                 {defaultSpec(EmulatedKind::Vio, "vio"), defaultSpec(EmulatedKind::Lio, "lio"),
                  defaultSpec(EmulatedKind::Flow, "flow")},
                 21, test::intoTheCloudAndLand());
  ResiliencyLogic logic(resiliencyConfig());
  std::vector<ResiliencyEvent> events;
  int requests = 0;
  std::size_t fed = 0;
  int rejected = 0;
  const auto drive = [&](TimeUs now) {
    for (; fed < f.published.size(); ++fed) {
      const test::Published& p = f.published[fed];
      if (!logic.addOdometry(static_cast<int>(p.stream), p.sample)) ++rejected;
    }
    logic.update(now);
    for (const auto& r : logic.reinitRequests()) {
      f.streams[static_cast<std::size_t>(logic.streamIndex(r.stream))].requestReinit(now);
      ++requests;
    }
    logic.clearReinitRequests();
    events.insert(events.end(), logic.events().begin(), logic.events().end());
    logic.clearEvents();
  };

  f.runUntil(13.5, drive);
  EXPECT_EQ(logic.state().selected, 0) << "the VIO is preferred while the air is clear";
  EXPECT_EQ(logic.state().streams[0].state, StreamState::Healthy);
  EXPECT_EQ(logic.state().streams[1].state, StreamState::Healthy);
  EXPECT_EQ(logic.state().streams[2].state, StreamState::Healthy);
  EXPECT_TRUE(logic.state().quality.p);
  EXPECT_FALSE(hasEvent(events, EventKind::CheckFailed, "vio"));
  EXPECT_FALSE(hasEvent(events, EventKind::CheckFailed, "lio"));

  f.runUntil(16.0, drive);
  EXPECT_TRUE(hasEvent(events, EventKind::CheckFailed, "vio", 13.5)) << "the VIO's failure is seen";
  EXPECT_TRUE(hasEvent(events, EventKind::Switch, "lio", 13.5));
  EXPECT_EQ(logic.state().selected, 1) << "the LIO carries the output through the dust";
  EXPECT_TRUE(logic.state().quality.p);

  f.runUntil(50.0, drive);
  EXPECT_GE(requests, 1);
  EXPECT_FALSE(hasEvent(events, EventKind::CheckFailed, "lio"))
      << "dust 0.7 leaves the LIO healthy";
  EXPECT_EQ(logic.state().selected, 0)
      << "the VIO, preferred, takes the output back once Healthy for return_hold_s (5 s)";
  EXPECT_TRUE(hasEvent(events, EventKind::Switch, "vio", 40.0));
  // The VIO came back once the dust settled, at a new origin, and passed probation again.
  EXPECT_EQ(f.streams[0].resetCounter(), 1u);
  EXPECT_TRUE(hasEvent(events, EventKind::Reset, "vio", 30.0));
  EXPECT_EQ(logic.state().streams[0].state, StreamState::Healthy);
  EXPECT_EQ(rejected, 0) << "no sample is invalid";
  for (const auto& e : events) {
    if (e.kind == EventKind::CheckFailed || e.kind == EventKind::Switch ||
        e.kind == EventKind::Reset) {
      std::printf("%8.3f %-12s %-5s %s\n", hero::toSeconds(e.stamp_us), toString(e.kind),
                  e.stream.c_str(), e.reason.c_str());
    }
  }
}
