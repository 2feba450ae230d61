#include "executive/domain/hero_enums.hpp"

#include <cstdint>

#include "executive/domain/outside_inputs.hpp"
#include "mobility_services/mobility_service.hpp"

namespace hero::bt::domain {

void registerHeroEnums(script::EnumRegistry& enums) {
  for (std::size_t i = 0; i < mobility::kMobilityServiceCount; ++i) {
    const auto s = static_cast<mobility::MobilityService>(i);
    enums.registerEnum(mobility::toString(s), static_cast<std::int64_t>(i));
  }
  for (std::size_t i = 0; i < kOperatorCommandCount; ++i) {
    enums.registerEnum(toString(static_cast<OperatorCommand>(i)), static_cast<std::int64_t>(i));
  }
}

}  // namespace hero::bt::domain
