#include "executive/domain/reinit_attempts_left.hpp"

#include "executive/bt/nodes/port_value.hpp"

namespace hero::bt::domain {

namespace {

constexpr detail::IntRule kCountRule{[](std::int64_t n, std::size_t) { return n >= 0; },
                                     "at least 0"};

}  // namespace

ReinitAttemptsLeft::ReinitAttemptsLeft(NodeConfig config)
    : ConditionNode(std::move(config)),
      used_(input<std::int64_t>("used")),
      max_(input<std::int64_t>("max")) {}

PortList ReinitAttemptsLeft::ports() {
  return {InputPort<std::int64_t>("used", "recovery attempts used so far (a blackboard counter)"),
          InputPort<std::int64_t>("max", "recovery attempts allowed")};
}

void ReinitAttemptsLeft::finishBuild() {
  detail::checkLiteral(used_, *this, "used", kCountRule);
  detail::checkLiteral(max_, *this, "max", kCountRule);
}

bool ReinitAttemptsLeft::check() {
  return detail::checked(used_, *this, "used", kCountRule) <
         detail::checked(max_, *this, "max", kCountRule);
}

}  // namespace hero::bt::domain
