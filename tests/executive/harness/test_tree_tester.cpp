// TreeTester on a small reactive tree: a condition flips, the running action is halted and the
// other one starts; failing expectations say which tick, node, expected and actual.
#include <gtest/gtest.h>

#include "executive/bt/testing/tree_tester.hpp"
#include "executive/bt/xml/default_registry.hpp"

namespace hero::bt::testing {
namespace {

constexpr const char* kTree = R"(
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback name="Fallback">
      <ReactiveSequence name="Nominal">
        <ScriptCondition name="Ok" code="ok"/>
        <Explore/>
      </ReactiveSequence>
      <Hover/>
    </ReactiveFallback>
  </BehaviorTree>
</root>)";

TesterOptions fakesFor(FakeBehaviour hover) {
  TesterOptions o;
  o.fake_unknown_actions = true;
  o.fakes["Hover"] = hover;
  o.load.root_entries["ok"] = ValueType::Bool;
  return o;
}

TEST(TreeTester, ConditionFlipHaltsTheRunningActionAndStartsTheOther) {
  TreeTester t = TreeTester::fromText(kTree, fakesFor(FakeBehaviour::running()));
  t.set("ok", true);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_TRUE(t.expectRunning("Explore"));
  EXPECT_TRUE(t.expectRunningOnly({"Explore"}));
  EXPECT_EQ(t.runningActions(), std::vector<std::string>{"Explore"});

  t.set("ok", false);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_TRUE(t.expectStatus("Main/Fallback/Nominal/Explore", NodeStatus::Idle));
  EXPECT_TRUE(t.expectRunningOnly({"Hover"}));
  EXPECT_EQ(dynamic_cast<const FakeAction&>(t.node("Explore")).halts(), 1u);
  EXPECT_EQ(t.trace().count(t.node("Explore"), NodeStatus::Running), 1u);

  t.set("ok", true);  // reactive: back to exploring, Hover halted
  t.tick();
  EXPECT_TRUE(t.expectRunningOnly({"Explore"}));
  EXPECT_TRUE(t.expectStatus("Hover", NodeStatus::Idle));
}

TEST(TreeTester, FailingExpectationsNameTickNodeExpectedAndActual) {
  TreeTester t = TreeTester::fromText(kTree, fakesFor(FakeBehaviour::running()));
  t.set("ok", true);
  t.tick(2);
  const ::testing::AssertionResult r = t.expectRunning("Hover");
  ASSERT_FALSE(r);
  EXPECT_STREQ(r.message(), "tick 2, node 'Main/Fallback/Hover': expected RUNNING, got IDLE");

  const ::testing::AssertionResult only = t.expectRunningOnly({});
  ASSERT_FALSE(only);
  EXPECT_STREQ(only.message(),
               "tick 2: expected only [] running, also running [Main/Fallback/Nominal/Explore]");

  const ::testing::AssertionResult root = t.expectRoot(NodeStatus::Success);
  EXPECT_STREQ(root.message(), "tick 2, root 'Main/Fallback': expected SUCCESS, got RUNNING");

  const ::testing::AssertionResult missing = t.expectStatus("Nope", NodeStatus::Idle);
  EXPECT_STREQ(missing.message(), "tick 2: no node named 'Nope' (by path or name) in the tree");

  const ::testing::AssertionResult bb = t.expectBlackboard("ok", Value::ofBool(false));
  EXPECT_STREQ(bb.message(), "tick 2, blackboard 'ok': expected false, got true");
}

TEST(TreeTester, FakeBehavioursFinishAfterTheirTicksAndCanChangeWhileRunning) {
  TreeTester t = TreeTester::fromText(kTree, fakesFor(FakeBehaviour::succeedAfter(2)));
  t.set("ok", false);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_EQ(t.tick(), NodeStatus::Success);

  t.tick();  // Hover restarts (succeed_after 2 again); fail it now
  EXPECT_EQ(t.setFake("Hover", FakeBehaviour::failAfter(0)), 1);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST(TreeTester, TimeMovesOnlyWithAdvance) {
  TreeTester t = TreeTester::fromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="T"><Sleep name="Wait" msec="100"/></BehaviorTree></root>)");
  EXPECT_EQ(t.tick(5), NodeStatus::Running);
  t.advance(99);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  t.advance(1);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
}

TEST(TreeTester, UnknownActionsAreErrorsUnlessFaked) {
  EXPECT_THROW(TreeTester::fromText(kTree), LoadFailure);
  TesterOptions o = fakesFor(FakeBehaviour::running());
  o.fakes["Nothing"] = FakeBehaviour::running();
  EXPECT_THROW(TreeTester::fromText(kTree, o), std::invalid_argument);
}

TEST(TreeTester, AFakeKeyedByARegisteredActionTypeReplacesItWithItsPorts) {
  // Sleep is a real, registered action; faked by id it keeps its typed `msec` port.
  TesterOptions o;
  o.fakes["Sleep"] = FakeBehaviour::succeedAfter(1);
  TreeTester t = TreeTester::fromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sleep msec="100000"/></BehaviorTree></root>)",
      o);
  const NodeManifest* m = t.registry().find("Sleep");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->ports.size(), 1u);
  EXPECT_EQ(m->ports[0].type, ValueType::Int);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_EQ(t.tick(), NodeStatus::Success);  // the fake's behaviour, not 100 s of sleep
  int loads = 0;
  o.after_load = [&loads](TreeTester&) { ++loads; };
  TreeTester::fromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sleep msec="1"/></BehaviorTree></root>)", o);
  EXPECT_EQ(loads, 1);
}

TEST(TreeTester, InferredPortsAcceptTheXmlAttributes) {
  TesterOptions o;
  o.fake_unknown_actions = true;
  TreeTester t = TreeTester::fromText(R"(
<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
  <GoTo name="A" target="{goal}" speed="2"/>
  <Action ID="GoTo" name="B"/>
</Sequence></BehaviorTree></root>)",
                                      o);
  const NodeManifest* m = t.registry().find("GoTo");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->ports.size(), 2u);
  EXPECT_EQ(m->ports[0].name, "speed");
  EXPECT_EQ(m->ports[1].name, "target");
  EXPECT_EQ(m->ports[1].type, ValueType::String);
  ASSERT_NE(t.entry("goal"), nullptr);
  EXPECT_EQ(t.entry("goal")->type, ValueType::String);
}

TEST(FakeBehaviour, ParsesItsText) {
  EXPECT_EQ(parseFakeBehaviour("running"), FakeBehaviour::running());
  EXPECT_EQ(parseFakeBehaviour("success"), FakeBehaviour::succeedAfter(0));
  EXPECT_EQ(parseFakeBehaviour("succeed_after 3"), FakeBehaviour::succeedAfter(3));
  EXPECT_EQ(parseFakeBehaviour("fail_after:2"), FakeBehaviour::failAfter(2));
  EXPECT_EQ(parseFakeBehaviour("fail_after -1"), std::nullopt);
  EXPECT_EQ(parseFakeBehaviour("sometimes"), std::nullopt);
  EXPECT_EQ(FakeBehaviour::failAfter(4).toString(), "fail_after 4");
}

}  // namespace
}  // namespace hero::bt::testing
