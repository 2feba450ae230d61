#pragma once
// TreeTester: tick a behavior tree step by step in a GoogleTest (or a scenario run) and check what
// it does. It owns a ManualClock (time moves only through advance()), the tree, and a TraceRecorder
// attached to it. Expectations return ::testing::AssertionResult, so a failure prints the tick, the
// node's path, what was expected and what it was:
//
//   TreeTester t = TreeTester::fromFile("trees/examples/hover_or_land.xml", opts);
//   t.set("battery_ok", true);
//   t.tick();
//   EXPECT_TRUE(t.expectRunning("Hover"));
//     -> "tick 7, node 'Main/Fallback/Hover': expected RUNNING, got IDLE"
//
// Nodes are named by path ("Main/Fallback/Hover") or by instance name when that is unique in the
// tree. Not thread-safe; everything runs on the caller's thread.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "executive/bt/clock.hpp"
#include "executive/bt/node_registry.hpp"
#include "executive/bt/observers/trace_recorder.hpp"
#include "executive/bt/testing/fake_action.hpp"
#include "executive/bt/tree.hpp"
#include "executive/bt/xml/loader.hpp"

namespace hero::bt::testing {

class TreeTester;

struct TesterOptions {
  // The node types the tree may use; empty: defaultRegistry().
  std::optional<NodeRegistry> registry;
  // Register a FakeAction for every action type the tree uses that the registry lacks, with ports
  // inferred from the XML attributes (inferredPorts) and `unknown_behaviour` as default.
  bool fake_unknown_actions = false;
  FakeBehaviour unknown_behaviour = FakeBehaviour::running();
  // Behaviours for fake instances after loading, keyed by node path, instance name or type id
  // (the most specific wins: path, then name, then id). A key that is an unknown action type is
  // faked even without fake_unknown_actions; a key that is a registered action type replaces that
  // type by a fake with the same ports. A key matching no fake node is an error.
  std::map<std::string, FakeBehaviour> fakes;
  LoadOptions load;
  TimeUs start_us = 0;
  // Runs before every tick: what the executive would do each tick outside the tree (e.g. derive
  // the available services from the quality entries a test wrote).
  std::function<void(TreeTester&)> before_tick;
  // Runs once when the tree is loaded (e.g. bind test doubles to the new tree's blackboard).
  std::function<void(TreeTester&)> after_load;
};

class TreeTester {
 public:
  // Load the tree; throw LoadFailure (every load error) or std::invalid_argument (a `fakes` key
  // that names no fake action).
  static TreeTester fromFile(const std::string& path, TesterOptions options = {});
  static TreeTester fromText(std::string_view xml, TesterOptions options = {},
                             const std::string& source_name = "<text>");

  // Writes a root blackboard entry (declared with T's type when the tree has none by that name);
  // numbers convert where exact. Throws std::invalid_argument when the entry has another type.
  template <typename T>
  void set(std::string_view key, const T& value) {
    if constexpr (std::is_same_v<T, bool>) {
      setValue(key, Value::ofBool(value));
    } else if constexpr (std::is_integral_v<T>) {
      setValue(key, Value::ofInt(static_cast<std::int64_t>(value)));
    } else if constexpr (std::is_floating_point_v<T>) {
      setValue(key, Value::ofDouble(static_cast<double>(value)));
    } else {
      setValue(key, Value::ofString(std::string(value)));
    }
  }
  void setValue(std::string_view key, const Value& value);
  // The root blackboard entry `key`, or nullptr.
  const Entry* entry(std::string_view key) const;

  // Moves the clock forward (Timeout, Delay, Sleep see it on the next tick).
  void advance(std::int64_t ms) { clock_->advance(ms * 1000); }
  // Ticks the root n times; returns its status after the last tick.
  NodeStatus tick(int n = 1);

  // The node named by path or unique instance name; throws std::invalid_argument when none or
  // several match (the message lists them).
  const TreeNode& node(std::string_view name_or_path) const;
  // What the node ended the latest tick with: its status, except that a node its parent reset to
  // IDLE in the same tick right after it completed keeps that result (SUCCESS, FAILURE, SKIPPED) —
  // a halted node (RUNNING -> IDLE) is IDLE. node(...).status() is the raw status.
  NodeStatus status(std::string_view name_or_path) const { return tickResult(node(name_or_path)); }
  NodeStatus tickResult(const TreeNode& node) const;
  NodeStatus rootStatus() const { return tree_->root()->status(); }
  // Names of the action nodes that are RUNNING now, depth-first.
  std::vector<std::string> runningActions() const;
  // Sets the behaviour of fake instances matching `key` (path, name or id); returns how many.
  int setFake(std::string_view key, FakeBehaviour behaviour);

  // Expectations, with the messages described above.
  ::testing::AssertionResult expectStatus(std::string_view name_or_path, NodeStatus expected) const;
  ::testing::AssertionResult expectRunning(std::string_view name_or_path) const;
  // Exactly these actions are RUNNING (any order).
  ::testing::AssertionResult expectRunningOnly(
      const std::vector<std::string>& names_or_paths) const;
  ::testing::AssertionResult expectRoot(NodeStatus expected) const;
  ::testing::AssertionResult expectBlackboard(std::string_view key, const Value& expected) const;

  // The same checks as plain values: nothing when they hold, else the failure message.
  std::optional<std::string> checkStatus(std::string_view name_or_path, NodeStatus expected) const;
  std::optional<std::string> checkRunningOnly(const std::vector<std::string>& names_or_paths) const;
  std::optional<std::string> checkRoot(NodeStatus expected) const;
  std::optional<std::string> checkBlackboard(std::string_view key, const Value& expected) const;

  Tree& tree() { return *tree_; }
  const Tree& tree() const { return *tree_; }
  const TraceRecorder& trace() const { return *trace_; }
  ManualClock& clock() { return *clock_; }
  const NodeRegistry& registry() const { return *registry_; }
  std::uint64_t tickCount() const { return tree_->tickCount(); }

 private:
  TreeTester() = default;
  static TreeTester build(const XmlSources& sources, TesterOptions options,
                          const std::function<std::unique_ptr<Tree>(
                              const NodeRegistry&, const Clock&, const LoadOptions&)>& load);
  // The node, or the reason there is none (no match, several matches).
  const TreeNode* resolve(std::string_view name_or_path, std::string* why) const;
  std::string prefix() const;  // "tick N"

  std::unique_ptr<NodeRegistry> registry_;
  std::unique_ptr<ManualClock> clock_;
  std::unique_ptr<Tree> tree_;
  std::unique_ptr<TraceRecorder> trace_;
  std::function<void(TreeTester&)> before_tick_;
};

// How a Value reads in messages and scenario files: true, 3, 2.5, 'text'.
std::string describe(const Value& v);
// A status by its printed name ("RUNNING"...), or nothing.
std::optional<NodeStatus> statusNamed(std::string_view name);

}  // namespace hero::bt::testing
