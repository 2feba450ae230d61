#include "runtime/stack_step.hpp"

#include <cmath>
#include <utility>

#include "controllers/flight_controller.hpp"
#include "estimation/resiliency_logic.hpp"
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
#include "mobility_services/logic_reinit_requester.hpp"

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

// The tree's re-init requests, counted on their way to the resiliency logic.
class CountingReinitRequester final : public mobility::ReinitRequester {
 public:
  explicit CountingReinitRequester(estimation::ResiliencyLogic& logic) : inner_(logic) {}
  void setNow(TimeUs now_us) { inner_.setNow(now_us); }
  int requestReinit(const mobility::ReinitSelection& selection) override {
    ++calls_;
    return inner_.requestReinit(selection);
  }
  int calls() const { return calls_; }

 private:
  mobility::LogicReinitRequester inner_;
  int calls_ = 0;
};

// The tree, the mobility services its actions command, and the tick cadence.
struct Mission {
  Mission(const MissionConfig& config, estimation::ResiliencyLogic& logic)
      : stack(config.stack),
        reinit(logic),
        registry(bt::defaultRegistry()),
        T_body_sensor(config.stack.T_body_sensor),
        tick_period_us(static_cast<TimeUs>(std::llround(1e6 / config.tick_rate_hz))) {
    bt::domain::registerDomainNodes(registry);
    bt::domain::registerServiceNodes(registry,
                                     {&stack.global(), &stack.local(), &stack.lander(), &reinit});
    bt::LoadOptions options;
    options.enums = &heroEnums();
    bt::domain::declareHeroEntries(options);
    tree = bt::loadTreeFromFile(config.tree_path, registry, clock, options);
    writer = std::make_unique<bt::domain::HeroBlackboardWriter>(tree->rootBlackboard());
  }

  // Ticks the tree when a tick is due and it has not finished; true when it was ticked.
  bool tickIfDue(const estimation::HeroState& state, TimeUs t) {
    if (end_us || t < next_tick_us) return false;
    next_tick_us += tick_period_us;
    clock.set(t);
    reinit.setNow(t);
    writer->write(state, t);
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
  Eigen::Isometry3d T_body_sensor;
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

struct StackStep::Impl {
  explicit Impl(const StackConfig& config)
      : logic(config.resiliency),
        controller(config.controller),
        gravity_m_s2(config.controller.vehicle.gravity_m_s2) {
    if (config.mission) mission = std::make_unique<Mission>(*config.mission, logic);
  }

  // The events and requests the caller has had (from the last estimate()) leave the logic's logs;
  // what the logic logs after this (a tree's re-init request) is reported by the next estimate().
  void discardReported() {
    if (!reported) return;
    logic.clearEvents();
    logic.clearReinitRequests();
    reported = false;
  }

  estimation::ResiliencyLogic logic;
  controllers::FlightController controller;
  double gravity_m_s2;
  std::unique_ptr<Mission> mission;
  Estimate estimate;
  bool reported = false;
  const std::string no_error;
};

StackStep::StackStep(const StackConfig& config) : impl_(std::make_unique<Impl>(config)) {}
StackStep::~StackStep() = default;

bool StackStep::addOdometry(int stream, const estimation::OdometrySample& sample) {
  return impl_->logic.addOdometry(stream, sample);
}

void StackStep::addImu(int source, const estimation::ImuSample& sample) {
  impl_->logic.addImu(source, sample);
}

void StackStep::addScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                        TimeUs now_us) {
  if (!impl_->mission) return;
  // HeRO's pose of the LiDAR: the map is built where HeRO thinks the vehicle is.
  const estimation::HeroState& hero = impl_->logic.state();
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  if (hero.valid) {
    T_world_body.linear() = hero.q_world_body.normalized().toRotationMatrix();
    T_world_body.translation() = hero.p_world;
  }
  impl_->mission->stack.onScan(cloud_sensor, T_world_body * impl_->mission->T_body_sensor, now_us,
                               hero.valid && hero.quality.p);
}

const Estimate& StackStep::estimate(TimeUs now_us) {
  Impl& d = *impl_;
  d.discardReported();
  d.estimate.state = &d.logic.update(now_us);
  d.estimate.events = d.logic.events();
  d.estimate.reinit_requests = d.logic.reinitRequests();
  d.reported = true;
  return d.estimate;
}

Command StackStep::act(TimeUs now_us, const ActInputs& inputs) {
  Impl& d = *impl_;
  d.discardReported();
  const estimation::HeroState& hero = d.logic.state();
  Command command;
  if (inputs.scripted != nullptr) {
    command.setpoint = *inputs.scripted;
  } else if (d.mission) {
    command.ticked = d.mission->tickIfDue(hero, now_us);
    // The controller's status after its previous update.
    command.setpoint = d.mission->stack.step(now_us, hero, d.controller.status());
  }
  command.aid = attitudeAidOf(hero, d.gravity_m_s2);
  command.output =
      d.controller.update(hero, command.setpoint, now_us, inputs.contact, inputs.autopilot);
  // Motors stopped: the vehicle stands on the ground (the controller disarms only once landed),
  // as an autopilot's landed state tells the estimator onboard.
  d.logic.setAtRest(!command.output.motors_armed);
  return command;
}

const estimation::HeroState& StackStep::state() const {
  return impl_->logic.state();
}
controllers::ControllerStatus StackStep::controllerStatus() const {
  return impl_->controller.status();
}
int StackStep::streamIndex(std::string_view name) const {
  return impl_->logic.streamIndex(name);
}
int StackStep::imuSourceIndex(std::string_view name) const {
  return impl_->logic.imuSourceIndex(name);
}

bool StackStep::hasMission() const {
  return impl_->mission != nullptr;
}
bt::Tree* StackStep::tree() {
  return impl_->mission ? impl_->mission->tree.get() : nullptr;
}
const bt::Tree* StackStep::tree() const {
  return impl_->mission ? impl_->mission->tree.get() : nullptr;
}
const bt::NodeRegistry* StackStep::registry() const {
  return impl_->mission ? &impl_->mission->registry : nullptr;
}
planners::MobilityStack* StackStep::mobility() {
  return impl_->mission ? &impl_->mission->stack : nullptr;
}
const planners::MobilityStack* StackStep::mobility() const {
  return impl_->mission ? &impl_->mission->stack : nullptr;
}
bt::NodeStatus StackStep::treeStatus() const {
  return impl_->mission ? impl_->mission->status : bt::NodeStatus::Idle;
}
std::optional<TimeUs> StackStep::treeEndUs() const {
  return impl_->mission ? impl_->mission->end_us : std::nullopt;
}
bool StackStep::tickFailed() const {
  return impl_->mission && impl_->mission->tick_failed;
}
const std::string& StackStep::tickError() const {
  return impl_->mission ? impl_->mission->tick_error : impl_->no_error;
}
std::uint64_t StackStep::ticks() const {
  return impl_->mission ? impl_->mission->ticks : 0;
}
int StackStep::treeReinitRequests() const {
  return impl_->mission ? impl_->mission->reinit.calls() : 0;
}

}  // namespace hero::runtime
