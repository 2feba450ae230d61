#pragma once
// The real ReinitRequester: the executive's RequestReinit reaches the resiliency logic's streams
// (ResiliencyLogic::requestReinit), which send their re-init requests at the next update. The
// runtime sets the time before each tick (the interface's call carries none).
#include <string_view>

#include "estimation/resiliency_logic.hpp"
#include "estimation/time.hpp"
#include "mobility_services/service_interfaces.hpp"

namespace hero::mobility {

class LogicReinitRequester final : public ReinitRequester {
 public:
  // The logic must outlive the requester.
  explicit LogicReinitRequester(estimation::ResiliencyLogic& logic) : logic_(logic) {}

  // The executive's clock at the coming tick.
  void setNow(TimeUs now_us) { now_us_ = now_us; }

  int requestReinit(const ReinitSelection& selection) override {
    return logic_.requestReinit(selection.failed, selection.names, now_us_,
                                "requested by the mission (behavior tree)");
  }

 private:
  estimation::ResiliencyLogic& logic_;
  TimeUs now_us_ = 0;
};

}  // namespace hero::mobility
