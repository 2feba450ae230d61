#pragma once
// The estimator's half of the stack's control period: HeRO's resiliency logic with its inputs
// between periods and, once per period, estimate(). In one process StackStep pairs it with the
// ExecutiveStep; onboard it is the estimator process, fed from the bus.
//
// What estimate() reports (the events and re-init requests the logic produced since the previous
// report) is valid until the next call into the EstimatorStep, and each is reported once: the next
// call that can change the logic drops it first, so whatever that call logs (a refused sample, a
// tree's re-init request) is reported by the next estimate().
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "estimation/hero_state.hpp"
#include "estimation/stream_config.hpp"
#include "estimation/time.hpp"
#include "mobility_services/service_interfaces.hpp"

namespace hero::estimation {
struct OdometrySample;
struct ImuSample;
struct ResiliencyEvent;
struct ReinitRequest;
}  // namespace hero::estimation

namespace hero::runtime {

// What estimate() returns; valid until the next call into the step that made it.
struct Estimate {
  const estimation::HeroState* state = nullptr;
  // Produced since the previous estimate(), in order (a tree's re-init request of the previous
  // period shows up here, as the logic logged it then).
  std::span<const estimation::ResiliencyEvent> events;
  std::span<const estimation::ReinitRequest> reinit_requests;
};

class EstimatorStep {
 public:
  // Throws std::invalid_argument when the logic refuses its configuration.
  explicit EstimatorStep(const estimation::ResiliencyConfig& config);
  ~EstimatorStep();
  EstimatorStep(const EstimatorStep&) = delete;
  EstimatorStep& operator=(const EstimatorStep&) = delete;

  // Inputs, as they arrive. stream / source: streamIndex / imuSourceIndex. Returns what the logic
  // returns (false: the sample was refused, and an event says why).
  bool addOdometry(int stream, const estimation::OdometrySample& sample);
  void addImu(int source, const estimation::ImuSample& sample);
  // The vehicle stands still with its motors off (the controller disarms only once landed).
  void setAtRest(bool at_rest);
  // The executive's RequestReinit (docs/bt_domain_nodes.md): every stream not Healthy when
  // `selection.failed`, plus the named ones, at now_us. Returns how many streams were asked;
  // throws std::invalid_argument for a name no stream has.
  int requestReinit(const mobility::ReinitSelection& selection, TimeUs now_us);

  // Once per control period: the logic's update at now_us and what it reported.
  const Estimate& estimate(TimeUs now_us);

  // The latest estimate (before the first estimate(): not valid).
  const estimation::HeroState& state() const;
  int streamIndex(std::string_view name) const;
  int imuSourceIndex(std::string_view name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::runtime
