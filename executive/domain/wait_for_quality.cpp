#include "executive/domain/wait_for_quality.hpp"

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

WaitForQuality::WaitForQuality(NodeConfig config)
    : StatefulActionNode(std::move(config)),
      watch_(binding("service"), blackboard()),
      hold_msec_(input<std::int64_t>("hold_msec")),
      timeout_msec_(input<std::int64_t>("timeout_msec")) {}

PortList WaitForQuality::ports() {
  return {
      servicePort("the mobility service to wait for"),
      InputPort<std::int64_t>("hold_msec",
                              "milliseconds the service must have been available without a break"),
      InputPort<std::int64_t>("timeout_msec", "milliseconds to wait at most (0: no limit)", "0")};
}

void WaitForQuality::finishBuild() {
  detail::checkLiteral(hold_msec_, *this, "hold_msec", detail::kDurationRule);
  detail::checkLiteral(timeout_msec_, *this, "timeout_msec", detail::kDurationRule);
}

NodeStatus WaitForQuality::onStart() {
  limit_.start(nowUs(), detail::durationUs(timeout_msec_, *this, "timeout_msec"));
  return decide();
}

NodeStatus WaitForQuality::onRunning() {
  return decide();
}

NodeStatus WaitForQuality::decide() {
  const TimeUs now = nowUs();
  if (watch_.availableFor(now, detail::durationUs(hold_msec_, *this, "hold_msec"))) {
    return NodeStatus::Success;
  }
  if (limit_.expired(now)) return NodeStatus::Failure;
  return NodeStatus::Running;
}

}  // namespace hero::bt::domain
