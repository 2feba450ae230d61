#include "runtime/estimator_step.hpp"

#include "estimation/resiliency_logic.hpp"
#include "mobility_services/logic_reinit_requester.hpp"

namespace hero::runtime {

struct EstimatorStep::Impl {
  explicit Impl(const estimation::ResiliencyConfig& config) : logic(config), requester(logic) {}

  // The events and requests the caller has had (from the last estimate()) leave the logic's logs;
  // what the logic logs after this is reported by the next estimate().
  void discardReported() {
    if (!reported) return;
    logic.clearEvents();
    logic.clearReinitRequests();
    reported = false;
  }

  estimation::ResiliencyLogic logic;
  mobility::LogicReinitRequester requester;  // the tree's requests, with their reason
  Estimate estimate;
  bool reported = false;
};

EstimatorStep::EstimatorStep(const estimation::ResiliencyConfig& config)
    : impl_(std::make_unique<Impl>(config)) {}
EstimatorStep::~EstimatorStep() = default;

bool EstimatorStep::addOdometry(int stream, const estimation::OdometrySample& sample) {
  impl_->discardReported();
  return impl_->logic.addOdometry(stream, sample);
}

void EstimatorStep::addImu(int source, const estimation::ImuSample& sample) {
  impl_->discardReported();
  impl_->logic.addImu(source, sample);
}

void EstimatorStep::setAtRest(bool at_rest) {
  impl_->discardReported();
  impl_->logic.setAtRest(at_rest);
}

int EstimatorStep::requestReinit(const mobility::ReinitSelection& selection, TimeUs now_us) {
  impl_->discardReported();
  impl_->requester.setNow(now_us);
  return impl_->requester.requestReinit(selection);
}

const Estimate& EstimatorStep::estimate(TimeUs now_us) {
  Impl& d = *impl_;
  d.discardReported();
  d.estimate.state = &d.logic.update(now_us);
  d.estimate.events = d.logic.events();
  d.estimate.reinit_requests = d.logic.reinitRequests();
  d.reported = true;
  return d.estimate;
}

const estimation::HeroState& EstimatorStep::state() const {
  return impl_->logic.state();
}
int EstimatorStep::streamIndex(std::string_view name) const {
  return impl_->logic.streamIndex(name);
}
int EstimatorStep::imuSourceIndex(std::string_view name) const {
  return impl_->logic.imuSourceIndex(name);
}

}  // namespace hero::runtime
