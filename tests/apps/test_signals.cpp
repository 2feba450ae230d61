// SIGINT and SIGTERM end hero's long commands cleanly, with the hero binary: the run stops at its
// next step, the run folder is complete and readable (summary.json marked interrupted, state.csv,
// events.csv, map, report, the tree's log and a whole LCM log), and the exit code is 128 + signal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/text_file.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const fs::path kDir = SIGNALS_TEST_DIR;
const std::string kHero = HERO_BINARY;

// Starts hero with `argv`; its stderr goes to `stderr_file` when one is given.
pid_t spawn(std::vector<std::string> argv, const fs::path& stderr_file = {}) {
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!stderr_file.empty()) {
    posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  }
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kHero.c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// The simulated time of hero fly's latest progress line in `file` (-1 when none yet).
double flownSeconds(const fs::path& file) {
  const std::string text = hero::test::readTextFile(file);
  const std::size_t at = text.rfind("hero fly: ");
  if (at == std::string::npos) return -1.0;
  double t = -1.0;
  return std::sscanf(text.c_str() + at, "hero fly: %lf s simulated", &t) == 1 ? t : -1.0;
}

int exitCode(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status);
}

std::size_t lines(const fs::path& p) {
  const std::string s = hero::test::readTextFile(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Signals, SigtermEndsHeroExploreWithACompleteRunFolder) {
  const fs::path out = kDir / "explore";
  fs::remove_all(out);
  const pid_t pid =
      spawn({kHero, "explore",
             std::string(HERO_SOURCE_DIR) + "/missions/explore/mine_entrance_short.yaml", "--out",
             out.string(), "--quiet"});
  ASSERT_GT(pid, 0);
  // The LCM log grows as the run goes: stop it a few simulated seconds in.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline &&
         !(fs::exists(out / "run.lcmlog", ec) && fs::file_size(out / "run.lcmlog", ec) > 400'000)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGTERM);
  ASSERT_EQ(exitCode(pid), 128 + SIGTERM);

  const nlohmann::json summary =
      nlohmann::json::parse(hero::test::readTextFile(out / "summary.json"));
  EXPECT_EQ(summary["interrupted"], "SIGTERM");
  EXPECT_GT(summary["sim_time_s"].get<double>(), 1.0);
  EXPECT_LT(summary["sim_time_s"].get<double>(), 90.0) << "the run ended before the signal";
  EXPECT_EQ(summary["tree_status"], "RUNNING");
  EXPECT_GT(lines(out / "state.csv"), 50u);
  EXPECT_GE(lines(out / "events.csv"), 2u);
  EXPECT_GT(fs::file_size(out / "map.bt"), 0u);
  EXPECT_GT(fs::file_size(out / "report.svg"), 0u);
  EXPECT_GT(fs::file_size(out / "tree.btlog"), 200u) << "more than the header";
  // Every message of the LCM log reads back, as many as the summary says were written.
  lcm::LogFile log((out / "run.lcmlog").string(), "r");
  ASSERT_TRUE(log.good());
  std::size_t messages = 0;
  while (log.readNextEvent() != nullptr) ++messages;
  EXPECT_EQ(messages, summary["lcm_messages"].get<std::size_t>());
}

TEST(Signals, SigintEndsHeroFlyWithACompleteRunFolder) {
  const fs::path out = kDir / "fly";
  fs::remove_all(out);
  fs::create_directories(kDir);
  const fs::path progress = kDir / "fly.stderr";
  const pid_t pid =
      spawn({kHero, "fly", std::string(HERO_SOURCE_DIR) + "/missions/fly/adit_wall_follow.yaml",
             "--out", out.string()},
            progress);
  ASSERT_GT(pid, 0);
  // Its progress line says how far it has flown: stop it a few simulated seconds in.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && flownSeconds(progress) < 3.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGINT);
  ASSERT_EQ(exitCode(pid), 128 + SIGINT);
  const nlohmann::json summary =
      nlohmann::json::parse(hero::test::readTextFile(out / "summary.json"));
  EXPECT_EQ(summary["interrupted"], "SIGINT");
  EXPECT_GT(summary["sim_time_s"].get<double>(), 3.0);
  EXPECT_LT(summary["sim_time_s"].get<double>(), 116.0) << "the flight ended before the signal";
  EXPECT_GT(lines(out / "state.csv"), 100u);
  EXPECT_TRUE(fs::is_regular_file(out / "events.csv"));
}

}  // namespace
