#pragma once
// What the nodes that take a `service` port (ServiceAvailable, ServiceLostFor, WaitForQuality)
// share: the port itself (a literal service name, checked at load time) and read access to the
// entries HeroBlackboardWriter keeps for that service — whether it is available and since when.
#include <array>
#include <string>
#include <string_view>

#include "estimation/time.hpp"
#include "executive/bt/ports.hpp"
#include "executive/bt/tree_node.hpp"
#include "mobility_services/mobility_service.hpp"

namespace hero::bt::domain {

// The services' names in enum order (mobility::toString is their one spelling).
const std::array<std::string_view, mobility::kMobilityServiceCount>& serviceNames();

// The `service` input port, described with the allowed names after `what`.
PortInfo servicePort(const std::string& what);

class ServiceWatch {
 public:
  // At load time: the service the node's `service` port names (std::invalid_argument, reported
  // with file:line, for anything else) and its root entries.
  explicit ServiceWatch(const PortBinding* service_port, Blackboard& bb);

  mobility::MobilityService service() const { return service_; }
  // Available now (false before the executive's first write).
  bool available() const { return available_->has_value && available_->value.b; }
  // Available, continuously for at least hold_us up to now_us.
  bool availableFor(TimeUs now_us, TimeUs hold_us) const {
    return available() && since_->has_value && now_us - since_->value.i >= hold_us;
  }
  // Written and unavailable, continuously for at least lost_us up to now_us.
  bool lostFor(TimeUs now_us, TimeUs lost_us) const {
    return available_->has_value && !available_->value.b && since_->has_value &&
           now_us - since_->value.i >= lost_us;
  }

 private:
  mobility::MobilityService service_;
  const Entry* available_;
  const Entry* since_;
};

}  // namespace hero::bt::domain
