// The service actions and conditions against recording fakes of the four service interfaces:
// commands start once, report their command's status, and stop only their own command when
// halted; ports are checked at load time; the timing conditions read the writer's since_us.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "executive/bt/testing/tree_tester.hpp"
#include "executive/bt/tick_error.hpp"
#include "executive/bt/xml/default_registry.hpp"
#include "executive/domain/domain_nodes.hpp"
#include "executive/domain/hero_blackboard_writer.hpp"
#include "executive/domain/hero_entries.hpp"
#include "executive/domain/hero_enums.hpp"
#include "executive/domain/request_reinit.hpp"

namespace hero::bt::domain {
namespace {

using mobility::CommandId;
using mobility::CommandStatus;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// One fake for all four interfaces' bookkeeping: what was called, in order; each interface keeps
// its own current command.
struct Record {
  std::vector<std::string> calls;
};

class FakeCommands {
 public:
  explicit FakeCommands(Record& r, const char* name) : r_(r), name_(name) {}
  CommandId start(const std::string& what) {
    r_.calls.push_back(std::string(name_) + "." + what);
    current_ = ++issued_;
    result = CommandStatus::Running;
    return current_;
  }
  CommandStatus status(CommandId id) const { return id == current_ ? result : CommandStatus::Idle; }
  void stop(CommandId id) {
    r_.calls.push_back(std::string(name_) + ".stop(" + (id == current_ ? "current" : "stale") +
                       ")");
    if (id == current_) current_ = 0;
  }
  CommandStatus result = CommandStatus::Running;

 private:
  Record& r_;
  const char* name_;
  CommandId issued_ = 0;
  CommandId current_ = 0;
};

class FakeGlobal final : public mobility::GlobalNavigator {
 public:
  explicit FakeGlobal(Record& r) : c(r, "global") {}
  CommandId explore() override { return c.start("explore"); }
  CommandId navigateTo(const Eigen::Vector3d& g) override {
    goal = g;
    return c.start("navigateTo");
  }
  CommandId returnHome() override { return c.start("returnHome"); }
  CommandStatus status(CommandId id) const override { return c.status(id); }
  void stop(CommandId id) override { c.stop(id); }
  bool explorationDone() const override { return done; }
  FakeCommands c;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  bool done = false;
};

class FakeLocal final : public mobility::LocalBehavior {
 public:
  explicit FakeLocal(Record& r) : c(r, "local") {}
  CommandId wallFollow(double speed, mobility::WallSide s) override {
    speed_m_s = speed;
    side = s;
    return c.start("wallFollow");
  }
  CommandId hover() override { return c.start("hover"); }
  CommandId altitudeHold(double h) override {
    height_m = h;
    return c.start("altitudeHold");
  }
  CommandStatus status(CommandId id) const override { return c.status(id); }
  void stop(CommandId id) override { c.stop(id); }
  FakeCommands c;
  double speed_m_s = 0.0;
  mobility::WallSide side = mobility::WallSide::Centre;
  double height_m = 0.0;
};

class FakeLander final : public mobility::Lander {
 public:
  explicit FakeLander(Record& r) : c(r, "lander") {}
  CommandId takeoff(double h) override {
    height_m = h;
    return c.start("takeoff");
  }
  CommandId attitudeLand() override { return c.start("attitudeLand"); }
  CommandId openLoopLand() override { return c.start("openLoopLand"); }
  CommandStatus status(CommandId id) const override { return c.status(id); }
  void stop(CommandId id) override { c.stop(id); }
  bool landed() const override { return on_floor; }
  FakeCommands c;
  double height_m = 0.0;
  bool on_floor = false;
};

class FakeReinit final : public mobility::ReinitRequester {
 public:
  int requestReinit(const mobility::ReinitSelection& s) override {
    if (!s.names.empty() && s.names.front() == "nope")
      throw std::invalid_argument("no stream 'nope'");
    requests.push_back(s);
    return static_cast<int>(s.names.size()) + (s.failed ? 1 : 0);
  }
  std::vector<mobility::ReinitSelection> requests;
};

class ServiceNodes : public ::testing::Test {
 protected:
  testing::TreeTester load(const std::string& body) {
    testing::TesterOptions o;
    NodeRegistry r = defaultRegistry();
    registerDomainNodes(r);
    registerServiceNodes(r, {&global_, &local_, &lander_, &reinit_});
    o.registry = std::move(r);
    static const script::EnumRegistry enums = [] {
      script::EnumRegistry e;
      registerHeroEnums(e);
      return e;
    }();
    o.load.enums = &enums;
    declareHeroEntries(o.load);
    o.before_tick = [this](testing::TreeTester& t) {
      HeroBlackboardWriter(t.tree().rootBlackboard()).write(quality_, t.clock().nowUs());
    };
    return testing::TreeTester::fromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>",
        std::move(o));
  }

  Record record_;
  FakeGlobal global_{record_};
  FakeLocal local_{record_};
  FakeLander lander_{record_};
  FakeReinit reinit_;
  estimation::QualityVector quality_{true, true, true, true, true};
};

TEST_F(ServiceNodes, ACommandStartsOnceAndReportsItsStatus) {
  testing::TreeTester t = load("<Takeoff height_m=\"2.5\"/>");
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_THAT(record_.calls, ElementsAre("lander.takeoff"));
  EXPECT_DOUBLE_EQ(lander_.height_m, 2.5);
  lander_.c.result = CommandStatus::Succeeded;
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  lander_.c.result = CommandStatus::Running;
  EXPECT_EQ(t.tick(), NodeStatus::Running);  // a new run starts a new command
  EXPECT_THAT(record_.calls, ElementsAre("lander.takeoff", "lander.takeoff"));
  lander_.c.result = CommandStatus::Failed;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST_F(ServiceNodes, AHaltedCommandIsStoppedButNeverTheCommandThatReplacedIt) {
  // WallFollow runs; losing Local for ZHold starts AltitudeHold on the same service first, then
  // halts WallFollow, whose stop must not end the altitude hold.
  testing::TreeTester t = load(
      "<ReactiveFallback>"
      "  <ReactiveSequence><ServiceAvailable service=\"Local\"/><WallFollow speed_m_s=\"0.8\" "
      "side=\"left\"/></ReactiveSequence>"
      "  <ReactiveSequence><ServiceAvailable service=\"ZHold\"/><AltitudeHold/></ReactiveSequence>"
      "</ReactiveFallback>");
  quality_ = {false, true, true, true, true};
  t.tick();
  EXPECT_DOUBLE_EQ(local_.speed_m_s, 0.8);
  EXPECT_EQ(local_.side, mobility::WallSide::Left);
  quality_ = {false, true, false, true, true};
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  EXPECT_TRUE(t.expectRunningOnly({"AltitudeHold"}));
  EXPECT_TRUE(std::isnan(local_.height_m));  // height_m 0: the current height
  // The fallback halted WallFollow when it failed (ServiceAvailable Local failed first).
  EXPECT_THAT(record_.calls,
              ElementsAre("local.wallFollow", "local.stop(current)", "local.altitudeHold"));
  EXPECT_EQ(t.tick(), NodeStatus::Running);  // the hold is still the service's command
}

TEST_F(ServiceNodes, ACommandReplacedByAnotherNodeEndsInFailure) {
  testing::TreeTester t = load("<Hover/>");
  t.tick();
  local_.wallFollow(1.0, mobility::WallSide::Centre);  // someone else took the service
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST_F(ServiceNodes, NavigateToPassesTheGoalAndPortsAreCheckedAtLoad) {
  testing::TreeTester t = load("<NavigateTo x=\"1\" y=\"-2\" z=\"0.5\"/>");
  t.tick();
  EXPECT_EQ(global_.goal, Eigen::Vector3d(1, -2, 0.5));
  try {
    load("<WallFollow speed_m_s=\"-1\"/>");
    FAIL() << "a negative speed loaded";
  } catch (const LoadFailure& e) {
    EXPECT_THAT(e.what(), HasSubstr("speed_m_s"));
    EXPECT_THAT(e.what(), HasSubstr("above 0"));
  }
  EXPECT_THROW(load("<WallFollow side=\"middle\"/>"), LoadFailure);
  EXPECT_THROW(load("<Takeoff height_m=\"0\"/>"), LoadFailure);
}

TEST_F(ServiceNodes, ABadValueFromTheBlackboardIsATickErrorNamingThePort) {
  testing::TreeTester t =
      load("<Sequence><Script code=\"h := -3.0\"/><Takeoff height_m=\"{h}\"/></Sequence>");
  try {
    t.tick();
    FAIL() << "no TickError";
  } catch (const TickError& e) {
    EXPECT_THAT(e.what(), HasSubstr("height_m"));
  }
}

TEST_F(ServiceNodes, RequestReinitAsksTheSelectedStreamsAndCounts) {
  testing::TreeTester t = load(
      "<Sequence><RequestReinit streams=\"failed, lio\" count=\"{n}\"/>"
      "<RequestReinit streams=\"vio\" count=\"{n}\"/></Sequence>");
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  ASSERT_EQ(reinit_.requests.size(), 2U);
  EXPECT_TRUE(reinit_.requests[0].failed);
  EXPECT_THAT(reinit_.requests[0].names, ElementsAre("lio"));
  EXPECT_FALSE(reinit_.requests[1].failed);
  EXPECT_THAT(reinit_.requests[1].names, ElementsAre("vio"));
  EXPECT_TRUE(t.expectBlackboard("n", Value::ofInt(2)));
  EXPECT_THROW(load("<RequestReinit streams=\"lio,,vio\"/>"), LoadFailure);
  testing::TreeTester bad = load("<RequestReinit streams=\"nope\"/>");
  EXPECT_THROW(bad.tick(), TickError);
}

TEST_F(ServiceNodes, ServiceLostForCountsFromTheLoss) {
  testing::TreeTester t = load("<ServiceLostFor service=\"Global\" msec=\"3000\"/>");
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
  t.advance(10000);
  quality_.p = false;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);  // lost just now
  t.advance(2999);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
  t.advance(1);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  quality_.p = true;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST_F(ServiceNodes, ServiceAvailableWithAHoldNeedsAnUnbrokenRun) {
  testing::TreeTester t = load("<ServiceAvailable service=\"Global\" hold_msec=\"1000\"/>");
  EXPECT_EQ(t.tick(), NodeStatus::Failure);  // available since now
  t.advance(1000);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  quality_.vz = false;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
  quality_.vz = true;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);  // back, but the run starts again now
  t.advance(999);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
  t.advance(1);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
}

TEST_F(ServiceNodes, WaitForQualityHoldsAndTimesOut) {
  quality_.p = false;
  testing::TreeTester t =
      load("<WaitForQuality service=\"Global\" hold_msec=\"500\" timeout_msec=\"2000\"/>");
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  t.advance(1000);
  quality_.p = true;
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  t.advance(500);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  quality_.p = false;
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  t.advance(2000);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST_F(ServiceNodes, LandedWaitLandedAndExplorationDoneAskTheServices) {
  testing::TreeTester t =
      load("<Sequence><WaitLanded timeout_msec=\"1000\"/><Landed/><ExplorationDone/></Sequence>");
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  lander_.on_floor = true;
  EXPECT_EQ(t.tick(), NodeStatus::Failure);  // landed, but exploration is not done
  global_.done = true;
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  lander_.on_floor = false;
  EXPECT_EQ(t.tick(), NodeStatus::Running);
  t.advance(1000);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
}

TEST_F(ServiceNodes, ReinitAttemptsLeftComparesTheCounter) {
  testing::TreeTester t = load("<ReinitAttemptsLeft used=\"{n}\" max=\"2\"/>");
  t.set("n", 1);
  EXPECT_EQ(t.tick(), NodeStatus::Success);
  t.set("n", 2);
  EXPECT_EQ(t.tick(), NodeStatus::Failure);
  t.set("n", -1);
  EXPECT_THROW(t.tick(), TickError);
}

TEST(ServiceNodesRegistry, RefusesMissingServicesAndDocumentsEveryPort) {
  NodeRegistry r;
  EXPECT_THROW(registerServiceNodes(r, {}), std::invalid_argument);
  Record rec;
  FakeGlobal g(rec);
  FakeLocal l(rec);
  FakeLander d(rec);
  FakeReinit q;
  registerServiceNodes(r, {&g, &l, &d, &q});
  registerDomainNodes(r);
  for (const char* id : {"Takeoff", "ExploreGlobal", "NavigateTo", "ReturnHome", "WallFollow",
                         "Hover", "AltitudeHold", "AttitudeLand", "OpenLoopLand", "RequestReinit",
                         "WaitForQuality", "WaitLanded", "QualityGood", "ServiceAvailable",
                         "Landed", "ExplorationDone", "ReinitAttemptsLeft", "ServiceLostFor"}) {
    const NodeManifest* m = r.find(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_FALSE(m->description.empty()) << id;
    for (const PortInfo& p : m->ports) EXPECT_FALSE(p.description.empty()) << id << "." << p.name;
  }
  EXPECT_EQ(r.find("Landed")->kind, NodeKind::Condition);
  EXPECT_EQ(r.find("Takeoff")->kind, NodeKind::Action);
}

TEST(ReinitSelection, ParsesFailedAndNames) {
  const mobility::ReinitSelection s = parseReinitSelection(" lio ,failed");
  EXPECT_TRUE(s.failed);
  EXPECT_THAT(s.names, ElementsAre("lio"));
  EXPECT_THROW(parseReinitSelection(""), std::invalid_argument);
}

}  // namespace
}  // namespace hero::bt::domain
