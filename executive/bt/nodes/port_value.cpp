#include "executive/bt/nodes/port_value.hpp"

#include <cmath>
#include <sstream>

#include <stdexcept>
#include <string>

namespace hero::bt::detail {

void throwMissingPort(const TreeNode& node, const char* port) {
  throw TickError("node '" + node.path() + "' (" + node.id() + "): port '" + port +
                  "' has no value at this tick (its blackboard entry was never written)");
}

void throwBadPort(const TreeNode& node, const char* port, const char* expected) {
  throw TickError("node '" + node.path() + "' (" + node.id() + "): port '" + port + "' must be " +
                  expected);
}

std::int64_t checked(const Input<std::int64_t>& in, const TreeNode& node, const char* port,
                     const IntRule& rule, std::size_t children) {
  const std::int64_t v = required(in, node, port);
  if (!rule.valid(v, children)) throwBadPort(node, port, rule.expected);
  return v;
}

void checkLiteral(const Input<std::int64_t>& in, const TreeNode& node, const char* port,
                  const IntRule& rule, std::size_t children) {
  if (!in.isLiteral() || rule.valid(*in.get(), children)) return;
  throw std::invalid_argument("node '" + node.path() + "' (" + node.id() + "): port '" + port +
                              "' = " + std::to_string(*in.get()) + " must be " + rule.expected);
}

double checked(const Input<double>& in, const TreeNode& node, const char* port,
               const DoubleRule& rule) {
  const double v = required(in, node, port);
  if (!std::isfinite(v) || !rule.valid(v)) throwBadPort(node, port, rule.expected);
  return v;
}

void checkLiteral(const Input<double>& in, const TreeNode& node, const char* port,
                  const DoubleRule& rule) {
  if (!in.isLiteral()) return;
  const double v = *in.get();
  if (std::isfinite(v) && rule.valid(v)) return;
  std::ostringstream text;
  text << v;
  throw std::invalid_argument("node '" + node.path() + "' (" + node.id() + "): port '" + port +
                              "' = " + text.str() + " must be " + rule.expected);
}

void throwIdleChild(const TreeNode& parent) {
  throw std::logic_error("node '" + parent.path() + "' (" + parent.id() +
                         "): a child returned IDLE");
}

}  // namespace hero::bt::detail
