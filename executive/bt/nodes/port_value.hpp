#pragma once
// Reading ports on the tick path. A port the loader bound to a blackboard entry can still be
// without a value at tick time (the entry was never written); the node then throws, naming itself
// and the port, as BehaviorTree.CPP does. The message is built only on that error path.
#include <cstdint>
#include <stdexcept>

#include "executive/bt/tick_error.hpp"
#include "executive/bt/tree_node.hpp"

namespace hero::bt::detail {

// Both throw TickError.
[[noreturn]] void throwMissingPort(const TreeNode& node, const char* port);
[[noreturn]] void throwBadPort(const TreeNode& node, const char* port, const char* expected);

// What an integer port's value must be: `valid` (given the node's child count, for thresholds) and
// the words for it in messages. One rule serves the tick (checked) and the load (checkLiteral), so
// a literal is refused at load time exactly when the same value from the blackboard would be.
struct IntRule {
  bool (*valid)(std::int64_t value, std::size_t children);
  const char* expected;  // "at least 0"
};

// The port's value now; TickError when it has none or `rule` refuses it.
std::int64_t checked(const Input<std::int64_t>& in, const TreeNode& node, const char* port,
                     const IntRule& rule, std::size_t children = 0);
// At load time (from finishBuild): a literal that `rule` refuses throws std::invalid_argument
// naming the node, the port and the value, which the loader reports with the file and line.
void checkLiteral(const Input<std::int64_t>& in, const TreeNode& node, const char* port,
                  const IntRule& rule, std::size_t children = 0);

// The same for a floating-point port (the domain nodes' heights and speeds). Non-finite values are
// refused before `valid` is asked.
struct DoubleRule {
  bool (*valid)(double value);
  const char* expected;  // "above 0 m/s"
};
double checked(const Input<double>& in, const TreeNode& node, const char* port,
               const DoubleRule& rule);
void checkLiteral(const Input<double>& in, const TreeNode& node, const char* port,
                  const DoubleRule& rule);

// The longest duration a time port (msec, delay_msec) accepts: 1e12 ms, about 31.7 years, so that
// now + duration never overflows the microsecond clock.
inline constexpr std::int64_t kMaxDurationMsec = 1'000'000'000'000;
inline constexpr IntRule kDurationRule{
    [](std::int64_t msec, std::size_t) { return msec >= 0 && msec <= kMaxDurationMsec; },
    "between 0 and 1e12 milliseconds"};
// A duration port's value in microseconds (kDurationRule).
inline TimeUs durationUs(const Input<std::int64_t>& in, const TreeNode& node, const char* port) {
  return checked(in, node, port, kDurationRule) * 1000;
}
// A child returned IDLE from executeTick(), which a correct node never does.
[[noreturn]] void throwIdleChild(const TreeNode& parent);

template <typename T>
T required(const Input<T>& in, const TreeNode& node, const char* port) {
  if (auto v = in.get()) return *v;
  throwMissingPort(node, port);
}

// The value a port holds right now (its literal, or its entry's value) without copying it;
// nullptr when the port is unbound or its entry has no value yet.
inline const Value* currentValue(const PortBinding* b) {
  if (b == nullptr || !b->bound) return nullptr;
  if (b->entry == nullptr) return &b->literal;
  return b->entry->has_value ? &b->entry->value : nullptr;
}

}  // namespace hero::bt::detail
