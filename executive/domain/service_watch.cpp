#include "executive/domain/service_watch.hpp"

#include "executive/domain/choice_port.hpp"
#include "executive/domain/hero_entries.hpp"

namespace hero::bt::domain {

const std::array<std::string_view, mobility::kMobilityServiceCount>& serviceNames() {
  static const auto names = [] {
    std::array<std::string_view, mobility::kMobilityServiceCount> n{};
    for (std::size_t i = 0; i < n.size(); ++i) {
      n[i] = mobility::toString(static_cast<mobility::MobilityService>(i));
    }
    return n;
  }();
  return names;
}

PortInfo servicePort(const std::string& what) {
  return InputPort<std::string>("service", what + ": " + choiceList(serviceNames()));
}

ServiceWatch::ServiceWatch(const PortBinding* service_port, Blackboard& bb)
    : service_(static_cast<mobility::MobilityService>(
          choiceIndex(service_port, "service", serviceNames()))),
      available_(heroEntry(bb, serviceKey(service_), ValueType::Bool)),
      since_(heroEntry(bb, serviceSinceKey(service_), ValueType::Int)) {}

}  // namespace hero::bt::domain
