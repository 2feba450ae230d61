// hero campaign end to end, with the hero binary: a tiny campaign (2 seeds x 2 stacks of the
// short mine_entrance mission, a VIO crash drawn on one seed) made by `hero campaign -j 2`, the
// same campaign made by GNU parallel from commands.txt and reported by `hero campaign report`,
// with a byte-identical campaign.json; and a campaign stopped by SIGTERM that still reports its
// finished runs, marked incomplete (the run it stopped ends with its folder marked interrupted).
// CAMPAIGN_TEST_DIR is shared by the ctest entries (fixtures).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/support/text_file.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kDir = CAMPAIGN_TEST_DIR;
const std::string kHero = HERO_BINARY;

// Seed 1 draws the VIO crash at 15 s, seed 2 nothing (campaign seed 2).
fs::path writeCampaign(const std::string& name, int seeds) {
  fs::create_directories(kDir);
  const fs::path file = kDir / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\nseed: 2\nmissions: [" << HERO_SOURCE_DIR
                      << "/missions/explore/mine_entrance_short.yaml]\nseeds: {count: " << seeds
                      << ", first: 1}\n"
                         "stacks:\n"
                         "  - {name: hero, streams: [vio, lio, flow]}\n"
                         "  - {name: vio_only, streams: [vio]}\n"
                         "faults:\n"
                         "  - {kind: stream_crash, probability: 0.5, streams: [vio], start_s: 15, "
                         "duration_s: 2}\n";
  return file;
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CampaignRuns, TwoWorkersMakeEveryRunAndReport) {
  const fs::path out = kDir / "j2";
  fs::remove_all(out);
  const fs::path file = writeCampaign("tiny", 2);
  ASSERT_EQ(run(kHero + " campaign " + file.string() + " --out " + out.string() + " -j 2 --quiet"),
            0);
  const nlohmann::json j = nlohmann::json::parse(hero::test::readTextFile(out / "campaign.json"));
  EXPECT_TRUE(j["complete"]);
  EXPECT_EQ(j["runs_finished"], 4);
  ASSERT_EQ(j["seeds"].size(), 2u);
  EXPECT_FALSE(j["seeds"][0]["fault_free"]) << "the campaign seed should draw the crash on seed 1";
  EXPECT_TRUE(j["seeds"][1]["fault_free"]);
  // HeRO rides through the VIO's crash on the LIO; the VIO-only baseline detects it (the rate
  // check's gap) and lands on its fail-safe.
  const nlohmann::json& hero = j["stacks"][0]["figures"];
  const nlohmann::json& vio = j["stacks"][1]["figures"];
  EXPECT_EQ(hero["crashed"], 0);
  EXPECT_EQ(hero["mission_complete"], 2);
  EXPECT_EQ(hero["runs_with_failsafe_landing"], 0);
  EXPECT_EQ(hero["detected"], 1);
  EXPECT_EQ(hero["false_alarm_runs"], 0);
  EXPECT_EQ(vio["crashed"], 0);
  EXPECT_EQ(vio["runs_with_failsafe_landing"], 1);
  EXPECT_EQ(vio["detected"], 1);
  EXPECT_LT(vio["detection_latency_s"]["max"].get<double>(), 0.5);
  EXPECT_THAT(hero::test::readTextFile(out / "campaign.md"), HasSubstr("Wall time"));
  EXPECT_TRUE(fs::is_regular_file(out / "runs" / "mine_entrance_short_s1_hero" / "explore.log"));
}

TEST(CampaignRuns, GnuParallelFromCommandsTxtGivesTheSameCampaignJson) {
  ASSERT_EQ(run("command -v parallel > /dev/null"), 0)
      << "GNU parallel is missing (scripts/install-deps.sh installs it)";
  const fs::path out = kDir / "parallel";
  fs::remove_all(out);
  const fs::path file = writeCampaign("tiny", 2);
  ASSERT_EQ(
      run(kHero + " campaign plan " + file.string() + " --out " + out.string() + " > /dev/null"),
      0);
  const std::string commands = hero::test::readTextFile(out / "commands.txt");
  EXPECT_EQ(std::count(commands.begin(), commands.end(), '\n'), 4);
  // parallel's exit status is the number of runs that did not exit 0: `hero explore` exits 3
  // when the tree did not succeed (the VIO-only run after its crash), which is an outcome, not a
  // failure to make the run. The report says what happened.
  const int failed = run("parallel --will-cite -j 2 < " + (out / "commands.txt").string());
  EXPECT_GE(failed, 0);
  EXPECT_LE(failed, 4);
  ASSERT_EQ(run(kHero + " campaign report " + out.string() + " > /dev/null"), 0);
  const std::string made_by_hero = hero::test::readTextFile(kDir / "j2" / "campaign.json");
  ASSERT_FALSE(made_by_hero.empty()) << "CampaignRuns.TwoWorkersMakeEveryRunAndReport first";
  EXPECT_EQ(hero::test::readTextFile(out / "campaign.json"), made_by_hero);
  EXPECT_FALSE(fs::exists(out / "wall_time.json"));
}

TEST(CampaignRuns, SigtermStopsTheRunsAndReportsTheFinishedOnesAsIncomplete) {
  const fs::path out = kDir / "stopped";
  fs::remove_all(out);
  const fs::path file = writeCampaign("stopped", 1);
  std::vector<std::string> argv = {kHero,        "campaign", file.string(), "--out",
                                   out.string(), "-j",       "1",           "--quiet"};
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, kHero.c_str(), nullptr, nullptr, args.data(), environ), 0);
  // Once the first run (HeRO) has finished, the second (VIO only) is running: stop there.
  const fs::path first = out / "runs" / "mine_entrance_short_s1_hero" / "map.bt";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(50);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(fs::exists(first));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const nlohmann::json j = nlohmann::json::parse(hero::test::readTextFile(out / "campaign.json"));
  EXPECT_FALSE(j["complete"]);
  EXPECT_EQ(j["runs_planned"], 2);
  EXPECT_EQ(j["runs_finished"], 1);
  EXPECT_TRUE(j["runs"][0]["finished"]);
  EXPECT_FALSE(j["runs"][1]["finished"]);
  EXPECT_THAT(hero::test::readTextFile(out / "campaign.md"), HasSubstr("**INCOMPLETE**"));
  EXPECT_THAT(hero::test::readTextFile(out / "campaign.md"), HasSubstr("interrupted"));
  // The child was stopped before it finished: it wrote its folder, marked interrupted, and the
  // campaign counts it as not finished (a resumed campaign makes it again).
  const fs::path stopped = out / "runs" / "mine_entrance_short_s1_vio_only" / "summary.json";
  ASSERT_TRUE(fs::exists(stopped));
  EXPECT_EQ(nlohmann::json::parse(hero::test::readTextFile(stopped))["interrupted"], "SIGTERM");
}

}  // namespace
