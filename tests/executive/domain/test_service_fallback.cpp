// A mission's service fallback, tick by tick: a ReactiveFallback over the services in order of
// preference flies the best available one, and a change of row halts the action that lost its
// service and starts the next one. Scripts compare best_service with the registered names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "domain_test_tree.hpp"

namespace hero::bt::domain::testing {
namespace {

using ::testing::HasSubstr;

constexpr NodeStatus kIdle = NodeStatus::Idle;
constexpr NodeStatus kRunning = NodeStatus::Running;
constexpr NodeStatus kSuccess = NodeStatus::Success;
constexpr NodeStatus kFailure = NodeStatus::Failure;

constexpr const char* kFallbackTree = R"(<ReactiveFallback name="fly_best_service">
  <ReactiveSequence><ServiceAvailable service="Global"/><Explore/></ReactiveSequence>
  <ReactiveSequence><ServiceAvailable service="Local"/><Hover/></ReactiveSequence>
  <ReactiveSequence><ServiceAvailable service="ZHold"/><HoldZ/></ReactiveSequence>
  <ReactiveSequence><ServiceAvailable service="Attitude"/><AttitudeLand/></ReactiveSequence>
  <LandOpenLoop/>
</ReactiveFallback>)";

class ServiceFallback : public DomainTreeTest {
 protected:
  ServiceFallback()
      : tree(load(kFallbackTree)),
        writer(tree->rootBlackboard()),
        explore(actionOf(*tree, "Explore")),
        hover(actionOf(*tree, "Hover")),
        hold_z(actionOf(*tree, "HoldZ")),
        attitude_land(actionOf(*tree, "AttitudeLand")),
        land_open_loop(actionOf(*tree, "LandOpenLoop")) {}

  NodeStatus step(const estimation::QualityVector& q) {
    writer.write(q, 0);
    clock.advance(20'000);
    return tree->tickOnce();
  }
  // The one fake action that is RUNNING, or "" (and a failure) when not exactly one is.
  std::string running() const {
    std::string name;
    int n = 0;
    for (const FakeMobilityAction* a :
         {&explore, &hover, &hold_z, &attitude_land, &land_open_loop}) {
      if (a->status() == kRunning) {
        name = a->name();
        ++n;
      }
    }
    EXPECT_EQ(n, 1) << "actions running";
    return n == 1 ? name : "";
  }

  std::unique_ptr<Tree> tree;
  HeroBlackboardWriter writer;
  FakeMobilityAction& explore;
  FakeMobilityAction& hover;
  FakeMobilityAction& hold_z;
  FakeMobilityAction& attitude_land;
  FakeMobilityAction& land_open_loop;
};

TEST_F(ServiceFallback, FliesTheBestServiceOfEachRow) {
  const std::pair<estimation::QualityVector, const char*> rows[] = {
      {kRow1, "Explore"}, {kRow2, "Hover"},        {kRow3, "Hover"},
      {kRow4, "HoldZ"},   {kRow5, "AttitudeLand"}, {kImuFailed, "LandOpenLoop"},
  };
  for (const auto& [q, action] : rows) {
    tree->halt();
    EXPECT_EQ(step(q), kRunning) << action;
    EXPECT_EQ(running(), action);
  }
}

TEST_F(ServiceFallback, LosingGlobalHaltsExploreAndStartsHoverOnTheSameTick) {
  EXPECT_EQ(step(kRow1), kRunning);
  EXPECT_EQ(step(kRow1), kRunning);
  EXPECT_EQ(explore.status(), kRunning);
  EXPECT_EQ(explore.started, 1);
  EXPECT_EQ(hover.started, 0);

  EXPECT_EQ(step(kRow2), kRunning);
  EXPECT_EQ(explore.halted, 1);
  EXPECT_EQ(explore.status(), kIdle);
  EXPECT_EQ(hover.started, 1);
  EXPECT_EQ(hover.status(), kRunning);

  EXPECT_EQ(step(kRow3), kRunning);  // still Local: Hover goes on, not restarted
  EXPECT_EQ(hover.started, 1);
  EXPECT_EQ(hover.halted, 0);

  EXPECT_EQ(step(kImuFailed), kRunning);
  EXPECT_EQ(hover.halted, 1);
  EXPECT_EQ(running(), "LandOpenLoop");

  EXPECT_EQ(step(kRow1), kRunning);  // quality back: the better service takes over again
  EXPECT_EQ(land_open_loop.halted, 1);
  EXPECT_EQ(explore.started, 2);
  EXPECT_EQ(running(), "Explore");
  EXPECT_EQ(hold_z.started + attitude_land.started, 0);
}

// Why the fallback uses ReactiveSequence: a plain Sequence resumes at its RUNNING child and never
// re-checks the service, so Explore would go on flying without a good position.
TEST_F(DomainTreeTest, APlainSequenceDoesNotNoticeTheServiceIsLost) {
  auto tree = load(R"(<ReactiveFallback>
  <Sequence><ServiceAvailable service="Global"/><Explore/></Sequence>
  <Sequence><ServiceAvailable service="Local"/><Hover/></Sequence>
</ReactiveFallback>)");
  HeroBlackboardWriter writer(tree->rootBlackboard());
  writer.write(kRow1, 0);
  EXPECT_EQ(tree->tickOnce(), kRunning);
  writer.write(kRow2, 0);
  EXPECT_EQ(tree->tickOnce(), kRunning);
  EXPECT_EQ(actionOf(*tree, "Explore").status(), kRunning);
  EXPECT_EQ(actionOf(*tree, "Hover").started, 0);
}

TEST_F(DomainTreeTest, ScriptsCompareBestServiceWithTheServiceNames) {
  auto is_global = load(R"(<ScriptCondition code="best_service == Global"/>)");
  auto at_least_local = load(R"(<ScriptCondition code="best_service &lt;= Local"/>)");
  HeroBlackboardWriter global_writer(is_global->rootBlackboard());
  HeroBlackboardWriter local_writer(at_least_local->rootBlackboard());
  const std::pair<estimation::QualityVector, std::pair<NodeStatus, NodeStatus>> rows[] = {
      {kRow1, {kSuccess, kSuccess}},
      {kRow2, {kFailure, kSuccess}},
      {kRow4, {kFailure, kFailure}},
      {kImuFailed, {kFailure, kFailure}},
  };
  for (const auto& [q, expected] : rows) {
    global_writer.write(q, 0);
    local_writer.write(q, 0);
    EXPECT_EQ(is_global->tickOnce(), expected.first);
    EXPECT_EQ(at_least_local->tickOnce(), expected.second);
  }
}

TEST_F(DomainTreeTest, ScriptsSeeTheQualityEntriesAsBooleans) {
  auto tree = load(
      R"(<ScriptCondition code="!quality_p &amp;&amp; quality_vxy &amp;&amp; service_local"/>)");
  HeroBlackboardWriter writer(tree->rootBlackboard());
  writer.write(kRow2, 0);
  EXPECT_EQ(tree->tickOnce(), kSuccess);
  writer.write(kRow1, 0);
  EXPECT_EQ(tree->tickOnce(), kFailure);
}

TEST_F(DomainTreeTest, ServiceNamesInScriptsNeedTheRegisteredEnums) {
  options.enums = nullptr;
  const auto errors = errorsOf(R"(<ScriptCondition code="best_service == Global"/>)");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_THAT(errors[0], HasSubstr("Global"));
}

}  // namespace
}  // namespace hero::bt::domain::testing
