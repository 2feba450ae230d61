#include "runtime/executive_step.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "controllers/flight_controller.hpp"
#include "executive/bt/clock.hpp"
#include "executive/bt/node_registry.hpp"
#include "executive/bt/script/enum_registry.hpp"
#include "executive/bt/tick_error.hpp"
#include "executive/bt/tree.hpp"
#include "executive/bt/xml/default_registry.hpp"
#include "executive/bt/xml/loader.hpp"
#include "executive/domain/domain_nodes.hpp"
#include "executive/domain/hero_blackboard_writer.hpp"
#include "executive/domain/hero_entries.hpp"
#include "executive/domain/hero_enums.hpp"

namespace hero::runtime {
namespace {

const bt::script::EnumRegistry& heroEnums() {
  static const bt::script::EnumRegistry enums = [] {
    bt::script::EnumRegistry e;
    bt::domain::registerHeroEnums(e);
    return e;
  }();
  return enums;
}

// The tree's re-init requests, with the tick's time, counted on their way to the target.
class CountingReinitRequester final : public mobility::ReinitRequester {
 public:
  explicit CountingReinitRequester(ReinitTarget target) : target_(std::move(target)) {}
  void setNow(TimeUs now_us) { now_us_ = now_us; }
  int requestReinit(const mobility::ReinitSelection& selection) override {
    ++calls_;
    return target_(selection, now_us_);
  }
  int calls() const { return calls_; }

 private:
  ReinitTarget target_;
  TimeUs now_us_ = 0;
  int calls_ = 0;
};

// The tree, the mobility services its actions command, and the tick cadence.
struct Mission {
  Mission(const MissionConfig& config, ReinitTarget target)
      : stack(config.stack),
        reinit(std::move(target)),
        registry(bt::defaultRegistry()),
        tick_period_us(static_cast<TimeUs>(std::llround(1e6 / config.tick_rate_hz))) {
    bt::domain::registerDomainNodes(registry);
    bt::domain::registerServiceNodes(registry,
                                     {&stack.global(), &stack.local(), &stack.lander(), &reinit});
    bt::LoadOptions options;
    options.enums = &heroEnums();
    bt::domain::declareHeroEntries(options);
    tree = bt::loadTreeFromFile(config.tree_path, registry, clock, options);
    writer = std::make_unique<bt::domain::HeroBlackboardWriter>(tree->rootBlackboard());
    outside_writer = std::make_unique<bt::domain::OutsideInputsWriter>(tree->rootBlackboard());
  }

  // Ticks the tree when a tick is due and it has not finished; true when it was ticked.
  bool tickIfDue(const estimation::HeroState& state, const bt::domain::OutsideInputs& outside,
                 TimeUs t) {
    if (end_us || t < next_tick_us) return false;
    next_tick_us += tick_period_us;
    clock.set(t);
    reinit.setNow(t);
    writer->write(state, t);
    outside_writer->write(outside);
    try {
      status = tree->tickOnce();
    } catch (const bt::TickError& e) {
      // The tree cannot go on; the vehicle keeps the last command's setpoint.
      tick_failed = true;
      tick_error = e.what();
      end_us = t;
      return true;
    }
    ++ticks;
    if (bt::isCompleted(status)) end_us = t;
    return true;
  }

  planners::MobilityStack stack;
  CountingReinitRequester reinit;
  bt::ManualClock clock;
  bt::NodeRegistry registry;
  std::unique_ptr<bt::Tree> tree;
  std::unique_ptr<bt::domain::HeroBlackboardWriter> writer;
  std::unique_ptr<bt::domain::OutsideInputsWriter> outside_writer;
  TimeUs tick_period_us = 100'000, next_tick_us = 0;
  bt::NodeStatus status = bt::NodeStatus::Idle;
  std::optional<TimeUs> end_us;
  bool tick_failed = false;
  std::string tick_error;
  std::uint64_t ticks = 0;
};

}  // namespace

std::optional<controllers::AttitudeAid> attitudeAidOf(const estimation::HeroState& state,
                                                      double gravity_m_s2) {
  if (!state.valid || !state.quality.att) return std::nullopt;
  controllers::AttitudeAid aid;
  aid.q_world_body = state.q_world_body;
  aid.has_velocity = state.quality.vxy && state.quality.vz;
  aid.v_world = state.q_world_body * state.v_body;
  aid.has_specific_force = true;
  aid.specific_force_body =
      state.a_body + state.q_world_body.conjugate() * Eigen::Vector3d(0.0, 0.0, gravity_m_s2);
  return aid;
}

struct ExecutiveStep::Impl {
  Impl(const ExecutiveConfig& config, ReinitTarget reinit)
      : controller(config.controller), gravity_m_s2(config.controller.vehicle.gravity_m_s2) {
    if (config.mission) {
      if (!reinit) throw std::invalid_argument("ExecutiveStep: a mission needs a re-init target");
      mission = std::make_unique<Mission>(*config.mission, std::move(reinit));
    }
  }

  controllers::FlightController controller;
  double gravity_m_s2;
  std::unique_ptr<Mission> mission;
  const std::string no_error;
};

ExecutiveStep::ExecutiveStep(const ExecutiveConfig& config, ReinitTarget reinit)
    : impl_(std::make_unique<Impl>(config, std::move(reinit))) {}
ExecutiveStep::~ExecutiveStep() = default;

void ExecutiveStep::addScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                            const estimation::HeroState& state, TimeUs now_us) {
  if (!impl_->mission) return;
  // HeRO's pose of the LiDAR: the map is built where HeRO thinks the vehicle is.
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  if (state.valid) {
    T_world_body.linear() = state.q_world_body.normalized().toRotationMatrix();
    T_world_body.translation() = state.p_world;
  }
  planners::MobilityStack& stack = impl_->mission->stack;
  stack.onScan(cloud_sensor, T_world_body * stack.params().T_body_sensor, now_us,
               state.valid && state.quality.p);
}

Command ExecutiveStep::act(TimeUs now_us, const estimation::HeroState& state,
                           const ActInputs& inputs) {
  Impl& d = *impl_;
  Command command;
  if (inputs.scripted != nullptr) {
    command.setpoint = *inputs.scripted;
  } else if (d.mission) {
    command.ticked = d.mission->tickIfDue(state, inputs.outside, now_us);
    // The controller's status after its previous update.
    command.setpoint = d.mission->stack.step(now_us, state, d.controller.status());
  }
  command.aid = attitudeAidOf(state, d.gravity_m_s2);
  command.output =
      d.controller.update(state, command.setpoint, now_us, inputs.contact, inputs.autopilot);
  return command;
}

controllers::ControllerStatus ExecutiveStep::controllerStatus() const {
  return impl_->controller.status();
}
bool ExecutiveStep::hasMission() const {
  return impl_->mission != nullptr;
}
bt::Tree* ExecutiveStep::tree() {
  return impl_->mission ? impl_->mission->tree.get() : nullptr;
}
const bt::Tree* ExecutiveStep::tree() const {
  return impl_->mission ? impl_->mission->tree.get() : nullptr;
}
const bt::NodeRegistry* ExecutiveStep::registry() const {
  return impl_->mission ? &impl_->mission->registry : nullptr;
}
planners::MobilityStack* ExecutiveStep::mobility() {
  return impl_->mission ? &impl_->mission->stack : nullptr;
}
const planners::MobilityStack* ExecutiveStep::mobility() const {
  return impl_->mission ? &impl_->mission->stack : nullptr;
}
bt::NodeStatus ExecutiveStep::treeStatus() const {
  return impl_->mission ? impl_->mission->status : bt::NodeStatus::Idle;
}
std::optional<TimeUs> ExecutiveStep::treeEndUs() const {
  return impl_->mission ? impl_->mission->end_us : std::nullopt;
}
bool ExecutiveStep::tickFailed() const {
  return impl_->mission && impl_->mission->tick_failed;
}
const std::string& ExecutiveStep::tickError() const {
  return impl_->mission ? impl_->mission->tick_error : impl_->no_error;
}
std::uint64_t ExecutiveStep::ticks() const {
  return impl_->mission ? impl_->mission->ticks : 0;
}
int ExecutiveStep::treeReinitRequests() const {
  return impl_->mission ? impl_->mission->reinit.calls() : 0;
}

}  // namespace hero::runtime
