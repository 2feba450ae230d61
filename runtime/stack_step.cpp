#include "runtime/stack_step.hpp"

namespace hero::runtime {
namespace {

ExecutiveConfig executiveConfigOf(const StackConfig& config) {
  ExecutiveConfig e;
  e.controller = config.controller;
  e.mission = config.mission;
  return e;
}

}  // namespace

struct StackStep::Impl {
  explicit Impl(const StackConfig& config)
      : estimator(config.resiliency),
        executive(executiveConfigOf(config),
                  [this](const mobility::ReinitSelection& selection, TimeUs now_us) {
                    return estimator.requestReinit(selection, now_us);
                  }) {}

  EstimatorStep estimator;
  ExecutiveStep executive;
};

StackStep::StackStep(const StackConfig& config) : impl_(std::make_unique<Impl>(config)) {}
StackStep::~StackStep() = default;

bool StackStep::addOdometry(int stream, const estimation::OdometrySample& sample) {
  return impl_->estimator.addOdometry(stream, sample);
}

void StackStep::addImu(int source, const estimation::ImuSample& sample) {
  impl_->estimator.addImu(source, sample);
}

void StackStep::addScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                        TimeUs now_us) {
  impl_->executive.addScan(cloud_sensor, impl_->estimator.state(), now_us);
}

const Estimate& StackStep::estimate(TimeUs now_us) {
  return impl_->estimator.estimate(now_us);
}

Command StackStep::act(TimeUs now_us, const ActInputs& inputs) {
  Impl& d = *impl_;
  const Command command = d.executive.act(now_us, d.estimator.state(), inputs);
  // Motors stopped: the vehicle stands on the ground (the controller disarms only once landed),
  // as an autopilot's landed state tells the estimator onboard.
  d.estimator.setAtRest(!command.output.motors_armed);
  return command;
}

const estimation::HeroState& StackStep::state() const {
  return impl_->estimator.state();
}
controllers::ControllerStatus StackStep::controllerStatus() const {
  return impl_->executive.controllerStatus();
}
int StackStep::streamIndex(std::string_view name) const {
  return impl_->estimator.streamIndex(name);
}
int StackStep::imuSourceIndex(std::string_view name) const {
  return impl_->estimator.imuSourceIndex(name);
}
EstimatorStep& StackStep::estimator() {
  return impl_->estimator;
}
const EstimatorStep& StackStep::estimator() const {
  return impl_->estimator;
}
ExecutiveStep& StackStep::executive() {
  return impl_->executive;
}
const ExecutiveStep& StackStep::executive() const {
  return impl_->executive;
}

}  // namespace hero::runtime
