// The real ReinitRequester forwards the executive's selection to the resiliency logic, at the time
// the runtime set.
#include <gtest/gtest.h>

#include "mobility_services/logic_reinit_requester.hpp"

namespace hero::mobility {
namespace {

estimation::ResiliencyConfig twoStreams() {
  estimation::ResiliencyConfig c;
  for (const char* name : {"vio", "lio"}) {
    estimation::StreamConfig s;
    s.name = name;
    c.streams.push_back(s);
  }
  return c;
}

TEST(LogicReinitRequester, AsksTheLogicsStreamsAtTheRuntimesTime) {
  estimation::ResiliencyLogic logic(twoStreams());
  LogicReinitRequester requester(logic);
  requester.setNow(5'000'000);
  // No stream has published: none is Healthy, so 'failed' reaches both.
  EXPECT_EQ(requester.requestReinit({true, {}}), 2);
  logic.update(5'000'000);
  ASSERT_EQ(logic.reinitRequests().size(), 2u);
  EXPECT_EQ(logic.reinitRequests()[0].stamp_us, 5'000'000);
  EXPECT_EQ(logic.reinitRequests()[1].stream, "lio");
  logic.clearReinitRequests();
  EXPECT_EQ(requester.requestReinit({false, {"lio"}}), 1);
  EXPECT_THROW(requester.requestReinit({false, {"radar"}}), std::invalid_argument);
}

}  // namespace
}  // namespace hero::mobility
