#pragma once
// The mobility service names as script enums, so a tree can say `best_service == Global` or
// `best_service <= Local` (the values are MobilityService's: a smaller value is more capable), and
// the operator's commands, so it can say `operator_command == OperatorReturnHome`
// (outside_inputs.hpp).
#include "executive/bt/script/enum_registry.hpp"

namespace hero::bt::domain {

// Registers Global, Local, ZHold, Attitude, OpenLoopLand, and OperatorNone, OperatorAbort,
// OperatorReturnHome, OperatorResume. Throws std::invalid_argument when one of these names is
// already registered with another value.
void registerHeroEnums(script::EnumRegistry& enums);

}  // namespace hero::bt::domain
