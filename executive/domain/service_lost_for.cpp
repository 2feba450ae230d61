#include "executive/domain/service_lost_for.hpp"

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

ServiceLostFor::ServiceLostFor(NodeConfig config)
    : ConditionNode(std::move(config)),
      watch_(binding("service"), blackboard()),
      msec_(input<std::int64_t>("msec")) {}

PortList ServiceLostFor::ports() {
  return {servicePort("the mobility service whose loss is timed"),
          InputPort<std::int64_t>("msec", "milliseconds the service must have been unavailable")};
}

void ServiceLostFor::finishBuild() {
  detail::checkLiteral(msec_, *this, "msec", detail::kDurationRule);
}

bool ServiceLostFor::check() {
  return watch_.lostFor(nowUs(), detail::durationUs(msec_, *this, "msec"));
}

}  // namespace hero::bt::domain
