// hero explore mission files: the shipped missions load, and every mistake is reported with the
// file, line and key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "apps/explore/explore_mission.hpp"
#include "apps/fly/fly_mission.hpp"

namespace hero::explore {
namespace {

using ::testing::HasSubstr;

const std::string kDir = std::string(HERO_SOURCE_DIR) + "/missions/explore";

// The calm mission's text with `from` replaced by `to` (once).
std::string calmWith(const std::string& from, const std::string& to) {
  std::string text = fly::readMissionFile(kDir + "/mine_entrance_calm.yaml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string errorOf(const std::string& text) {
  try {
    parseExploreMission(text, kDir + "/test.yaml");
  } catch (const MissionError& e) {
    return e.what();
  }
  return "";
}

TEST(ExploreMission, TheShippedMissionsLoad) {
  for (const char* name : {"mine_entrance_calm.yaml", "mine_entrance_dust.yaml"}) {
    const ExploreMission m = loadExploreMission(kDir + "/" + name);
    EXPECT_THAT(m.tree_path, HasSubstr("trees/mine_exploration.xml")) << name;
    EXPECT_TRUE(m.sim.segments.empty());
    EXPECT_DOUBLE_EQ(m.tick_rate_hz, 10.0);
    EXPECT_DOUBLE_EQ(m.stack.map.min_range_m, 1.0);
    EXPECT_FALSE(m.sim.emulated_streams.empty());
  }
}

TEST(ExploreMission, ExplorationKeysReachTheMobilityStack) {
  const ExploreMission m = parseExploreMission(
      calmWith("exploration: {max_duration_s: 120, home_reserve_s: 20, cruise_speed_m_s: 0.7}",
               "exploration: {max_duration_s: 75, home_reserve_s: 5, cruise_speed_m_s: 0.9, "
               "min_gain_voxels: 10}\ntick_rate_hz: 20\nmap_min_range_m: 0.6\nend_hold_s: 1"),
      kDir + "/test.yaml");
  EXPECT_DOUBLE_EQ(m.stack.exploration.max_duration_s, 75.0);
  EXPECT_DOUBLE_EQ(m.stack.exploration.home_reserve_s, 5.0);
  EXPECT_DOUBLE_EQ(m.stack.exploration.min_gain_voxels, 10.0);
  EXPECT_DOUBLE_EQ(m.stack.cruise_speed_m_s, 0.9);
  // The budget counts the flight home at the speed the navigator flies.
  EXPECT_DOUBLE_EQ(m.stack.exploration.nominal_speed_m_s, 0.9);
  EXPECT_DOUBLE_EQ(m.tick_rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(m.stack.map.min_range_m, 0.6);
  EXPECT_DOUBLE_EQ(m.end_hold_s, 1.0);
}

TEST(ExploreMission, MistakesNameTheFileLineAndKey) {
  EXPECT_THAT(errorOf(calmWith("tree: ../../trees/mine_exploration.xml\n", "")),
              HasSubstr("missing required key 'tree'"));
  EXPECT_THAT(errorOf(calmWith("tree: ../../trees/mine_exploration.xml", "tree: nowhere.xml")),
              HasSubstr("test.yaml:6: tree: no such file"));
  EXPECT_THAT(errorOf(calmWith("seed: 1", "seed: 1\ntick_rate_hz: 0")),
              HasSubstr("tick_rate_hz: value 0 out of range"));
  EXPECT_THAT(errorOf(calmWith("cruise_speed_m_s: 0.7", "cruise_speed: 0.7")),
              HasSubstr("unknown key 'cruise_speed'"));
  EXPECT_THAT(errorOf(calmWith("seed: 1", "seed: 1\nsetpoints: []")),
              HasSubstr("unknown key 'setpoints'"));
  EXPECT_THAT(errorOf(calmWith("seed: 1", "seed: 1\nmap_min_range_m: 9")),
              HasSubstr("map_min_range_m: value 9 out of range"));
  // The simulation's own keys are checked as hero fly checks them.
  EXPECT_THAT(errorOf(calmWith("start: {x_m: 60.0", "start: {x_m: abc")),
              HasSubstr("start.x_m: expected a number"));
}

}  // namespace
}  // namespace hero::explore
