#include "executive/bt/testing/tree_tester.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "executive/bt/xml/default_registry.hpp"

namespace hero::bt::testing {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : ", ") + names[i];
  return out + "]";
}

::testing::AssertionResult asAssertion(const std::optional<std::string>& failure) {
  if (!failure) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << *failure;
}

bool sameValue(const Value& a, const Value& b) {
  if (a.type == ValueType::String || b.type == ValueType::String) {
    return a.type == b.type && a.s == b.s;
  }
  const double x = a.number();
  const double y = b.number();
  return x == y || std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
}

}  // namespace

std::string describe(const Value& v) {
  switch (v.type) {
    case ValueType::Bool:
      return v.b ? "true" : "false";
    case ValueType::Int:
      return std::to_string(v.i);
    case ValueType::Double: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.10g", v.d);
      return buf;
    }
    case ValueType::String:
      return "'" + v.s + "'";
  }
  return "?";
}

std::optional<NodeStatus> statusNamed(std::string_view name) {
  for (const NodeStatus s : {NodeStatus::Idle, NodeStatus::Running, NodeStatus::Success,
                             NodeStatus::Failure, NodeStatus::Skipped}) {
    if (name == toString(s)) return s;
  }
  return std::nullopt;
}

TreeTester TreeTester::fromFile(const std::string& path, TesterOptions options) {
  std::vector<LoadError> ignored;  // the loader reports them
  const XmlSources sources = readXmlFile(path, ignored);
  return build(sources, std::move(options),
               [&](const NodeRegistry& r, const Clock& c, const LoadOptions& o) {
                 return loadTreeFromFile(path, r, c, o);
               });
}

TreeTester TreeTester::fromText(std::string_view xml, TesterOptions options,
                                const std::string& source_name) {
  std::vector<LoadError> ignored;
  const XmlSources sources = readXmlSources(xml, source_name, ignored);
  return build(sources, std::move(options),
               [&](const NodeRegistry& r, const Clock& c, const LoadOptions& o) {
                 return loadTreeFromText(xml, source_name, r, c, o);
               });
}

TreeTester TreeTester::build(const XmlSources& sources, TesterOptions options,
                             const std::function<std::unique_ptr<Tree>(
                                 const NodeRegistry&, const Clock&, const LoadOptions&)>& load) {
  TreeTester t;
  t.registry_ = std::make_unique<NodeRegistry>(options.registry ? std::move(*options.registry)
                                                                : defaultRegistry());
  for (const UnknownAction& u : findUnknownActions(sources, *t.registry_)) {
    if (options.fake_unknown_actions || options.fakes.count(u.id) != 0) {
      addFakeAction(*t.registry_, u.id, inferredPorts(u), options.unknown_behaviour);
    }
  }
  // A key naming a registered action type fakes that type too, with the real node's ports, so a
  // tree built for the real services can have one of them faked.
  for (const auto& [key, behaviour] : options.fakes) {
    const NodeManifest* m = t.registry_->find(key);
    if (m == nullptr || m->kind != NodeKind::Action) continue;
    PortList ports = m->ports;
    t.registry_->remove(key);
    addFakeAction(*t.registry_, key, std::move(ports), options.unknown_behaviour);
  }
  t.clock_ = std::make_unique<ManualClock>(options.start_us);
  t.tree_ = load(*t.registry_, *t.clock_, options.load);
  t.trace_ = std::make_unique<TraceRecorder>(*t.tree_);
  t.tree_->addObserver(t.trace_.get());

  // Least specific first, so a path overrides a name, and a name an id.
  for (const int level : {0, 1, 2}) {
    for (const auto& [key, behaviour] : options.fakes) {
      for (const auto& n : t.tree_->nodes()) {
        auto* fake = dynamic_cast<FakeAction*>(n.get());
        if (fake == nullptr) continue;
        const bool hit = level == 0
                             ? (fake->id() == key && fake->name() != key && fake->path() != key)
                         : level == 1 ? (fake->name() == key && fake->path() != key)
                                      : fake->path() == key;
        if (hit) fake->setBehaviour(behaviour);
      }
    }
  }
  for (const auto& [key, behaviour] : options.fakes) {
    bool any = false;
    for (const auto& n : t.tree_->nodes()) {
      const auto* fake = dynamic_cast<const FakeAction*>(n.get());
      any = any ||
            (fake != nullptr && (fake->id() == key || fake->name() == key || fake->path() == key));
    }
    if (!any)
      throw std::invalid_argument("fake '" + key +
                                  "' names no fake action of the tree (by id, name or path)");
  }
  t.before_tick_ = std::move(options.before_tick);
  if (options.after_load) options.after_load(t);
  return t;
}

void TreeTester::setValue(std::string_view key, const Value& value) {
  try {
    tree_->rootBlackboard().set(key, value);
  } catch (const std::exception& e) {
    throw std::invalid_argument("set '" + std::string(key) + "' = " + describe(value) + ": " +
                                e.what());
  }
}

const Entry* TreeTester::entry(std::string_view key) const {
  return tree_->rootBlackboard().get(key);
}

NodeStatus TreeTester::tick(int n) {
  NodeStatus s = rootStatus();
  for (int i = 0; i < n; ++i) {
    if (before_tick_) before_tick_(*this);
    s = tree_->tickOnce();
  }
  return s;
}

const TreeNode* TreeTester::resolve(std::string_view name_or_path, std::string* why) const {
  std::vector<const TreeNode*> named;
  for (const auto& n : tree_->nodes()) {
    if (n->path() == name_or_path) return n.get();
    if (n->name() == name_or_path) named.push_back(n.get());
  }
  if (named.size() == 1) return named.front();
  if (why != nullptr) {
    if (named.empty()) {
      *why = "no node named '" + std::string(name_or_path) + "' (by path or name) in the tree";
    } else {
      std::vector<std::string> paths;
      for (const TreeNode* n : named) paths.push_back(n->path());
      *why = "node name '" + std::string(name_or_path) +
             "' is ambiguous, use a path: " + joinNames(paths);
    }
  }
  return nullptr;
}

const TreeNode& TreeTester::node(std::string_view name_or_path) const {
  std::string why;
  const TreeNode* n = resolve(name_or_path, &why);
  if (n == nullptr) throw std::invalid_argument(why);
  return *n;
}

std::vector<std::string> TreeTester::runningActions() const {
  std::vector<std::string> out;
  for (const auto& n : tree_->nodes()) {
    if (n->kind() == NodeKind::Action && n->status() == NodeStatus::Running)
      out.push_back(n->name());
  }
  return out;
}

int TreeTester::setFake(std::string_view key, FakeBehaviour behaviour) {
  int count = 0;
  for (const auto& n : tree_->nodes()) {
    auto* fake = dynamic_cast<FakeAction*>(n.get());
    if (fake != nullptr && (fake->id() == key || fake->name() == key || fake->path() == key)) {
      fake->setBehaviour(behaviour);
      ++count;
    }
  }
  return count;
}

NodeStatus TreeTester::tickResult(const TreeNode& n) const {
  if (n.status() != NodeStatus::Idle) return n.status();
  const auto transitions = trace_->transitions(n);
  if (transitions.empty() || transitions.back().tick != tree_->tickCount()) return NodeStatus::Idle;
  const NodeStatus from = transitions.back().from;
  return from == NodeStatus::Running ? NodeStatus::Idle : from;
}

std::string TreeTester::prefix() const {
  return "tick " + std::to_string(tree_->tickCount());
}

std::optional<std::string> TreeTester::checkStatus(std::string_view name_or_path,
                                                   NodeStatus expected) const {
  std::string why;
  const TreeNode* n = resolve(name_or_path, &why);
  if (n == nullptr) return prefix() + ": " + why;
  const NodeStatus actual = tickResult(*n);
  if (actual == expected) return std::nullopt;
  return prefix() + ", node '" + n->path() + "': expected " + toString(expected) + ", got " +
         toString(actual);
}

std::optional<std::string> TreeTester::checkRunningOnly(
    const std::vector<std::string>& names_or_paths) const {
  std::vector<const TreeNode*> wanted;
  for (const std::string& name : names_or_paths) {
    if (auto failure = checkStatus(name, NodeStatus::Running)) return failure;
    wanted.push_back(&node(name));
  }
  std::vector<std::string> extra;
  for (const auto& n : tree_->nodes()) {
    if (n->kind() == NodeKind::Action && n->status() == NodeStatus::Running &&
        std::find(wanted.begin(), wanted.end(), n.get()) == wanted.end()) {
      extra.push_back(n->path());
    }
  }
  if (extra.empty()) return std::nullopt;
  return prefix() + ": expected only " + joinNames(names_or_paths) + " running, also running " +
         joinNames(extra);
}

std::optional<std::string> TreeTester::checkRoot(NodeStatus expected) const {
  if (rootStatus() == expected) return std::nullopt;
  return prefix() + ", root '" + tree_->root()->path() + "': expected " + toString(expected) +
         ", got " + toString(rootStatus());
}

std::optional<std::string> TreeTester::checkBlackboard(std::string_view key,
                                                       const Value& expected) const {
  const Entry* e = entry(key);
  if (e == nullptr) return prefix() + ", blackboard '" + std::string(key) + "': no such entry";
  if (!e->has_value) {
    return prefix() + ", blackboard '" + std::string(key) + "': expected " + describe(expected) +
           ", got no value";
  }
  if (sameValue(e->value, expected)) return std::nullopt;
  return prefix() + ", blackboard '" + std::string(key) + "': expected " + describe(expected) +
         ", got " + describe(e->value);
}

::testing::AssertionResult TreeTester::expectStatus(std::string_view name_or_path,
                                                    NodeStatus expected) const {
  return asAssertion(checkStatus(name_or_path, expected));
}
::testing::AssertionResult TreeTester::expectRunning(std::string_view name_or_path) const {
  return asAssertion(checkStatus(name_or_path, NodeStatus::Running));
}
::testing::AssertionResult TreeTester::expectRunningOnly(
    const std::vector<std::string>& names_or_paths) const {
  return asAssertion(checkRunningOnly(names_or_paths));
}
::testing::AssertionResult TreeTester::expectRoot(NodeStatus expected) const {
  return asAssertion(checkRoot(expected));
}
::testing::AssertionResult TreeTester::expectBlackboard(std::string_view key,
                                                        const Value& expected) const {
  return asAssertion(checkBlackboard(key, expected));
}

}  // namespace hero::bt::testing
