// What a hero explore run leaves behind besides its figures: the LCM log of its bus (every channel
// the onboard stack uses, decodable with the bus contract), the Groot2 log, and a tree that stops
// with a run-time error ending the run with that error instead of taking the program down.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <unistd.h>
#include <hero_lcm/bt_event_t.hpp>
#include <hero_lcm/hero_state_t.hpp>
#include <hero_lcm/odometry_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "apps/explore/explore_mission.hpp"
#include "apps/explore/explore_report.hpp"
#include "apps/explore/explore_runner.hpp"
#include "apps/explore/run_lcm_log.hpp"
#include "apps/fly/fly_mission.hpp"

namespace hero::explore {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(HERO_SOURCE_DIR) + "/missions/explore";

const sim::MineWorld& mineEntrance() {
  static const sim::MineWorld world =
      sim::MineWorld::load(std::string(HERO_SOURCE_DIR) + "/missions/worlds/mine_entrance.yaml");
  return world;
}

std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hero_explore_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The first 15 s of the calm mission: waiting for Global on the floor, the take-off, the start of
// the exploration.
TEST(ExploreOutputs, TheLcmLogHoldsTheRunsBusOnTheStacksChannels) {
  const ExploreMission m = loadExploreMission(kDir + "/mine_entrance_calm.yaml");
  const std::filesystem::path dir = freshDir("lcm");
  std::map<std::string, int> per_channel;
  std::size_t written = 0;
  {
    ExploreRun run(m, mineEntrance(), {dir / "tree.btlog", dir / "run.lcmlog"});
    run.advance(15'000'000);
    const ExploreResult r = run.result();
    written = r.lcm_messages;
    writeExploreReport(m, r, dir.string());
  }  // closes both logs
  ASSERT_GT(written, 0u);

  lcm::LogFile log((dir / "run.lcmlog").string(), "r");
  ASSERT_TRUE(log.good());
  std::size_t read = 0;
  std::vector<std::string> bt_starts;
  int64_t last_state_utime = -1;
  bool states_in_order = true;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    ++read;
    ++per_channel[e->channel];
    if (e->channel == kBtChannel) {
      hero_lcm::bt_event_t bt;
      ASSERT_EQ(bt.decode(e->data, 0, e->datalen), e->datalen);
      if (bt.to_status == hero_lcm::bt_event_t::STATUS_RUNNING) bt_starts.push_back(bt.node_type);
      EXPECT_THAT(bt.path, HasSubstr("MineExploration/"));
    } else if (e->channel == "HERO_STATE") {
      hero_lcm::hero_state_t s;
      ASSERT_EQ(s.decode(e->data, 0, e->datalen), e->datalen);
      EXPECT_EQ(s.num_streams, 3);
      states_in_order = states_in_order && e->timestamp > last_state_utime;
      last_state_utime = e->timestamp;
    } else if (e->channel == "HERO_ODOM_vio") {
      hero_lcm::odometry_t o;
      ASSERT_EQ(o.decode(e->data, 0, e->datalen), e->datalen);
    }
  }
  EXPECT_EQ(read, written);
  EXPECT_TRUE(states_in_order);
  // 15 s: the IMU at 200 Hz, the state at the csv rate (50 Hz), each stream at its own rate once
  // initialised, the logic's events, and the tree: waiting, taking off, exploring.
  EXPECT_NEAR(per_channel["HERO_IMU"], 3000, 5);
  EXPECT_NEAR(per_channel["HERO_STATE"], 750, 2);
  EXPECT_GT(per_channel["HERO_ODOM_vio"], 200);
  EXPECT_GT(per_channel["HERO_ODOM_lio"], 100);
  EXPECT_GT(per_channel["HERO_ODOM_flow"], 200);
  EXPECT_GT(per_channel["HERO_EVENTS"], 3);
  EXPECT_THAT(bt_starts, ::testing::ElementsAre("WaitForQuality", "Takeoff", "ExploreGlobal"));
  // The Groot2 log is there too.
  EXPECT_GT(std::filesystem::file_size(dir / "tree.btlog"), 100u);

  // report.svg: well-formed, the walls at flight height, the path in one piece per action run.
  tinyxml2::XMLDocument svg;
  ASSERT_EQ(svg.LoadFile((dir / "report.svg").string().c_str()), tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* root = svg.RootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->Name(), "svg");
  std::vector<std::string> path_actions;
  int wall_dots = 0;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "polyline" && e->Attribute("class", "path")) {
      path_actions.push_back(e->Attribute("data-action"));
    }
    if (std::string(e->Name()) == "g" && e->Attribute("id", "walls")) {
      for (const tinyxml2::XMLElement* w = e->FirstChildElement(); w; w = w->NextSiblingElement())
        ++wall_dots;
    }
  }
  EXPECT_THAT(path_actions, ::testing::ElementsAre("WaitForQuality", "Takeoff", "ExploreGlobal"));
  EXPECT_GT(wall_dots, 50);
  std::filesystem::remove_all(dir);
}

// A tree whose take-off height is worked out at run time as a negative number: the node throws a
// TickError at its first tick; the run ends there and reports it.
TEST(ExploreOutputs, ATickErrorEndsTheRunAndIsReported) {
  const std::filesystem::path dir = freshDir("tick_error");
  const std::filesystem::path tree = dir / "bad_height.xml";
  std::ofstream(tree) << R"(<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Bad">
  <BehaviorTree ID="Bad">
    <Sequence>
      <Script code="h := 1.5 - 3.0"/>
      <Takeoff height_m="{h}"/>
    </Sequence>
  </BehaviorTree>
</root>
)";
  std::string text = fly::readMissionFile(kDir + "/mine_entrance_calm.yaml");
  const std::string key = "tree: ../../trees/mine_exploration.xml";
  text.replace(text.find(key), key.size(), "tree: " + tree.string());
  const ExploreMission m = parseExploreMission(text, kDir + "/bad_height.yaml");
  ExploreRun run(m, mineEntrance());
  run.runToEnd();
  const ExploreResult r = run.result();
  EXPECT_TRUE(run.finished());
  EXPECT_EQ(r.tree_status, "ERROR");
  EXPECT_THAT(r.tree_error, HasSubstr("height_m"));
  EXPECT_LT(r.sim_time_s, 1.0);
  EXPECT_FALSE(r.crashed);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hero::explore
