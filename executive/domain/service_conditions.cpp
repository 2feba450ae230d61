#include "executive/domain/service_conditions.hpp"

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

WaitLanded::WaitLanded(NodeConfig config, const mobility::Lander* lander)
    : StatefulActionNode(std::move(config)),
      lander_(lander),
      timeout_msec_(input<std::int64_t>("timeout_msec")) {}

PortList WaitLanded::ports() {
  return {InputPort<std::int64_t>(
      "timeout_msec", "milliseconds to wait at most for the touchdown (0: no limit)", "0")};
}

void WaitLanded::finishBuild() {
  detail::checkLiteral(timeout_msec_, *this, "timeout_msec", detail::kDurationRule);
}

NodeStatus WaitLanded::onStart() {
  limit_.start(nowUs(), detail::durationUs(timeout_msec_, *this, "timeout_msec"));
  return decide();
}

NodeStatus WaitLanded::onRunning() {
  return decide();
}

NodeStatus WaitLanded::decide() const {
  if (lander_->landed()) return NodeStatus::Success;
  if (limit_.expired(nowUs())) return NodeStatus::Failure;
  return NodeStatus::Running;
}

}  // namespace hero::bt::domain
