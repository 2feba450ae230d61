// Feeding HeRO's output (and the battery and the operator's command) to a tree and ticking it
// allocates nothing: the writers and the domain
// conditions go through entries bound at load time (the global operator new is replaced to count;
// its own executable, so the counting new sees only this test).
#include "domain_test_tree.hpp"
#include "executive/domain/outside_inputs.hpp"
#include "tests/support/allocation_counter.hpp"

namespace hero::bt::domain::testing {
namespace {

TEST_F(DomainTreeTest, WritingAndTickingThroughRowChangesDoesNotAllocate) {
  auto tree = load(R"(<ReactiveFallback>
  <ReactiveSequence><ServiceAvailable service="Global"/><Explore/></ReactiveSequence>
  <ReactiveSequence><QualityGood field="vxy"/><ServiceAvailable service="Local"/><Hover/></ReactiveSequence>
  <ReactiveSequence><ScriptCondition code="best_service == ZHold"/><HoldZ/></ReactiveSequence>
  <LandOpenLoop/>
</ReactiveFallback>)");
  HeroBlackboardWriter writer(tree->rootBlackboard());
  OutsideInputsWriter outside_writer(tree->rootBlackboard());
  OutsideInputs outside;
  estimation::HeroState state;
  state.valid = true;
  const estimation::QualityVector rows[] = {kRow1, kRow2, kRow4, kImuFailed};
  for (const auto& q : rows) {  // warm up
    state.quality = q;
    writer.write(state, 0);
    ASSERT_EQ(tree->tickOnce(), NodeStatus::Running);
  }
  const long before = hero::test::allocationCount();
  for (int i = 0; i < 100; ++i) {
    state.stamp_us += 20'000;
    state.quality = rows[i % 4];
    writer.write(state, 0);
    outside.battery_fraction = 1.0 - 0.01 * i;
    outside.operator_command = static_cast<OperatorCommand>(i % 4);
    outside_writer.write(outside);
    ASSERT_EQ(tree->tickOnce(), NodeStatus::Running);
  }
  EXPECT_EQ(hero::test::allocationCount() - before, 0);
  EXPECT_EQ(actionOf(*tree, "Explore").started, 26);
}

}  // namespace
}  // namespace hero::bt::domain::testing
