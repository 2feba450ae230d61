// QualityGood and ServiceAvailable loaded from XML: their status for each row of the quality ->
// mobility table and for an IMU failure, before HeRO has written anything, inside a SubTree, and
// the load errors for a bad field or service.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "domain_test_tree.hpp"

namespace hero::bt::domain::testing {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr NodeStatus kSuccess = NodeStatus::Success;
constexpr NodeStatus kFailure = NodeStatus::Failure;

// One tree per condition, each with its own writer, all fed the same quality vector.
class ConditionTable : public DomainTreeTest {
 protected:
  struct Probe {
    std::unique_ptr<Tree> tree;
    std::unique_ptr<HeroBlackboardWriter> writer;
  };

  ConditionTable() {
    for (const char* f : {"p", "gpz", "vxy", "vz", "att"}) {
      fields_.push_back(probe(std::string("<QualityGood field=\"") + f + "\"/>"));
    }
    for (const char* s : {"Global", "Local", "ZHold", "Attitude", "OpenLoopLand"}) {
      services_.push_back(probe(std::string("<ServiceAvailable service=\"") + s + "\"/>"));
    }
  }

  Probe probe(const std::string& xml) {
    Probe p;
    p.tree = load(xml);
    p.writer = std::make_unique<HeroBlackboardWriter>(p.tree->rootBlackboard());
    return p;
  }

  // Writes `q` and ticks every probe: the statuses of QualityGood p, gpz, vxy, vz, att.
  std::vector<NodeStatus> fields(const estimation::QualityVector& q) { return tickAll(fields_, q); }
  // ... and of ServiceAvailable Global, Local, ZHold, Attitude, OpenLoopLand.
  std::vector<NodeStatus> services(const estimation::QualityVector& q) {
    return tickAll(services_, q);
  }

 private:
  static std::vector<NodeStatus> tickAll(std::vector<Probe>& probes,
                                         const estimation::QualityVector& q) {
    std::vector<NodeStatus> out;
    for (Probe& p : probes) {
      p.writer->write(q, 0);
      out.push_back(p.tree->tickOnce());
    }
    return out;
  }

  std::vector<Probe> fields_;
  std::vector<Probe> services_;
};

TEST_F(ConditionTable, Row1AllGoodAllowsEveryService) {
  EXPECT_THAT(fields(kRow1), ElementsAre(kSuccess, kSuccess, kSuccess, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow1), ElementsAre(kSuccess, kSuccess, kSuccess, kSuccess, kSuccess));
}

TEST_F(ConditionTable, Row2BadPositionAllowsLocalAndBelow) {
  EXPECT_THAT(fields(kRow2), ElementsAre(kFailure, kSuccess, kSuccess, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow2), ElementsAre(kFailure, kSuccess, kSuccess, kSuccess, kSuccess));
}

TEST_F(ConditionTable, Row3BadPositionAndHeightAllowsLocalButNotZHold) {
  EXPECT_THAT(fields(kRow3), ElementsAre(kFailure, kFailure, kSuccess, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow3), ElementsAre(kFailure, kSuccess, kFailure, kSuccess, kSuccess));
}

TEST_F(ConditionTable, Row4BadPositionAndHorizontalVelocityAllowsZHold) {
  EXPECT_THAT(fields(kRow4), ElementsAre(kFailure, kSuccess, kFailure, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow4), ElementsAre(kFailure, kFailure, kSuccess, kSuccess, kSuccess));
}

TEST_F(ConditionTable, Row5OnlyAttitudeGoodAllowsAttitudeLanding) {
  EXPECT_THAT(fields(kRow5), ElementsAre(kFailure, kFailure, kFailure, kFailure, kSuccess));
  EXPECT_THAT(services(kRow5), ElementsAre(kFailure, kFailure, kFailure, kSuccess, kSuccess));
}

TEST_F(ConditionTable, ImuFailureLeavesOnlyOpenLoopLandingWhateverElseIsGood) {
  EXPECT_THAT(fields(kImuFailed), ElementsAre(kSuccess, kSuccess, kSuccess, kSuccess, kFailure));
  EXPECT_THAT(services(kImuFailed), ElementsAre(kFailure, kFailure, kFailure, kFailure, kSuccess));
  const auto all_bad = quality(false, false, false, false, false);
  EXPECT_THAT(services(all_bad), ElementsAre(kFailure, kFailure, kFailure, kFailure, kSuccess));
}

TEST_F(ConditionTable, FollowsTheQualityFromTickToTickWithoutReloading) {
  EXPECT_THAT(services(kRow1), ElementsAre(kSuccess, kSuccess, kSuccess, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow5), ElementsAre(kFailure, kFailure, kFailure, kSuccess, kSuccess));
  EXPECT_THAT(services(kRow1), ElementsAre(kSuccess, kSuccess, kSuccess, kSuccess, kSuccess));
}

TEST_F(DomainTreeTest, ConditionsFailUntilHeroHasWrittenTheEntries) {
  auto quality_tree = load(R"(<QualityGood field="att"/>)");
  auto service_tree = load(R"(<ServiceAvailable service="OpenLoopLand"/>)");
  EXPECT_EQ(quality_tree->tickOnce(), kFailure);
  EXPECT_EQ(service_tree->tickOnce(), kFailure);
  HeroBlackboardWriter(quality_tree->rootBlackboard()).write(kRow1, 0);
  HeroBlackboardWriter(service_tree->rootBlackboard()).write(kRow1, 0);
  EXPECT_EQ(quality_tree->tickOnce(), kSuccess);
  EXPECT_EQ(service_tree->tickOnce(), kSuccess);
}

TEST_F(DomainTreeTest, ConditionsInsideASubTreeReadTheRootEntriesWithoutRemapping) {
  const std::string xml = R"(<root BTCPP_format="4" main_tree_to_execute="MainTree">
<BehaviorTree ID="MainTree"><SubTree ID="CanNavigate"/></BehaviorTree>
<BehaviorTree ID="CanNavigate">
  <Sequence><QualityGood field="p"/><ServiceAvailable service="Global"/></Sequence>
</BehaviorTree>
</root>)";
  auto tree = loadTreeFromText(xml, "t.xml", registry, clock, options);
  HeroBlackboardWriter writer(tree->rootBlackboard());
  writer.write(kRow1, 0);
  EXPECT_EQ(tree->tickOnce(), kSuccess);
  writer.write(kRow2, 0);
  EXPECT_EQ(tree->tickOnce(), kFailure);
}

TEST_F(DomainTreeTest, AnUnknownFieldIsALoadErrorListingTheFields) {
  EXPECT_THAT(errorsOf(R"(<Sequence>
  <QualityGood field="pos"/>
</Sequence>)"),
              ElementsAre("t.xml:4: tree 'MainTree' node path 'MainTree/Sequence/QualityGood': "
                          "cannot build QualityGood: port 'field': 'pos' is not p, gpz, vxy, vz "
                          "or att"));
}

TEST_F(DomainTreeTest, AnUnknownServiceIsALoadErrorListingTheServices) {
  EXPECT_THAT(errorsOf(R"(<ServiceAvailable service="global"/>)"),
              ElementsAre("t.xml:3: tree 'MainTree' node path 'MainTree/ServiceAvailable': "
                          "cannot build ServiceAvailable: port 'service': 'global' is not Global, "
                          "Local, ZHold, Attitude or OpenLoopLand"));
}

TEST_F(DomainTreeTest, AFieldOrServiceFromTheBlackboardIsALoadError) {
  const auto field = errorsOf(R"(<QualityGood field="{which}"/>)");
  ASSERT_EQ(field.size(), 1U);
  EXPECT_THAT(field[0], HasSubstr("t.xml:3:"));
  EXPECT_THAT(field[0], HasSubstr("port 'field': takes a literal (p, gpz, vxy, vz or att), not "
                                  "the blackboard entry '{which}'"));
  const auto service = errorsOf(R"(<ServiceAvailable service="{svc}"/>)");
  ASSERT_EQ(service.size(), 1U);
  EXPECT_THAT(service[0], HasSubstr("port 'service': takes a literal"));
}

TEST_F(DomainTreeTest, AMissingFieldOrServiceIsALoadError) {
  const auto field = errorsOf(R"(<QualityGood/>)");
  ASSERT_EQ(field.size(), 1U);
  EXPECT_THAT(field[0], HasSubstr("'field'"));
  const auto service = errorsOf(R"(<ServiceAvailable/>)");
  ASSERT_EQ(service.size(), 1U);
  EXPECT_THAT(service[0], HasSubstr("'service'"));
}

TEST(DomainNodes, AreRegisteredAsConditionsWithDocumentedPorts) {
  NodeRegistry r;
  registerDomainNodes(r);
  const NodeManifest* q = r.find("QualityGood");
  const NodeManifest* s = r.find("ServiceAvailable");
  ASSERT_NE(q, nullptr);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(q->kind, NodeKind::Condition);
  EXPECT_EQ(s->kind, NodeKind::Condition);
  ASSERT_EQ(q->ports.size(), 1U);
  ASSERT_EQ(s->ports.size(), 2U);
  EXPECT_EQ(q->ports[0].name, "field");
  EXPECT_EQ(s->ports[0].name, "service");
  EXPECT_EQ(s->ports[1].name, "hold_msec");
  EXPECT_EQ(s->ports[1].default_value, "0");
  EXPECT_FALSE(q->ports[0].default_value.has_value());
  EXPECT_THAT(q->ports[0].description, HasSubstr("p, gpz, vxy, vz or att"));
  EXPECT_THAT(s->ports[0].description, HasSubstr("Global, Local, ZHold, Attitude or OpenLoopLand"));
  EXPECT_FALSE(q->description.empty());
  EXPECT_FALSE(s->description.empty());
}

}  // namespace
}  // namespace hero::bt::domain::testing
