#include "executive/domain/service_available.hpp"

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

ServiceAvailable::ServiceAvailable(NodeConfig config)
    : ConditionNode(std::move(config)),
      watch_(binding("service"), blackboard()),
      hold_msec_(input<std::int64_t>("hold_msec")) {}

PortList ServiceAvailable::ports() {
  return {
      servicePort("the mobility service that must be available"),
      InputPort<std::int64_t>(
          "hold_msec", "milliseconds the service must have been available without a break", "0")};
}

void ServiceAvailable::finishBuild() {
  detail::checkLiteral(hold_msec_, *this, "hold_msec", detail::kDurationRule);
}

bool ServiceAvailable::check() {
  return watch_.availableFor(nowUs(), detail::durationUs(hold_msec_, *this, "hold_msec"));
}

}  // namespace hero::bt::domain
