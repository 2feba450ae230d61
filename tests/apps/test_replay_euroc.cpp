// The figures issue 2 asks of the resiliency logic, on the real EuRoC VISLAM runs: no false alarms
// without faults; with the shipped fault schedule every fault detected, gaps within three nominal
// periods, jumps at the sample that carries them, output ATE within 1.1x of the fault-free replay,
// and no discontinuity at switches.
#include <gtest/gtest.h>

#include <csignal>

#include "apps/replay/replay_config.hpp"
#include "apps/replay/replay_runner.hpp"
#include "tests/support/data_dir.hpp"

using namespace hero::replay;

namespace {

ReplayResult replay(const std::string& name) {
  const ReplayConfig c = loadReplayConfig(
      std::string(HERO_SOURCE_DIR) + "/missions/replay/" + name + ".yaml", hero::test::dataDir());
  return runReplay(c, loadReplayInputs(c));
}

void checkSequence(const std::string& seq) {
  const ReplayResult clean = replay(seq);
  EXPECT_EQ(clean.switches, 0);
  EXPECT_EQ(clean.reinit_requests, 0);
  for (const auto& e : clean.events) {
    EXPECT_NE(e.kind, hero::estimation::EventKind::CheckFailed) << e.stream << ": " << e.reason;
  }
  ASSERT_TRUE(clean.output_ate_rmse_m);

  const ReplayResult faulty = replay(seq + "_faults");
  ASSERT_GE(faulty.detections.size(), 6u);
  for (const auto& d : faulty.detections) {
    ASSERT_TRUE(d.latency_s()) << d.stream << " " << toString(d.fault.type) << " at "
                               << d.fault.start_s << " s missed";
    if (d.fault.type == FaultType::Gap) {
      EXPECT_LE(*d.latency_s(), 3 * 0.05) << d.stream;
    }
    if (d.fault.type == FaultType::Jump) {
      EXPECT_EQ(*d.latency_s(), 0.0) << d.stream;
    }
  }
  EXPECT_GE(faulty.switches, 1);  // the schedule hits the selected stream
  ASSERT_TRUE(faulty.output_ate_rmse_m);
  EXPECT_LE(*faulty.output_ate_rmse_m, 1.1 * *clean.output_ate_rmse_m);
  EXPECT_GE(faulty.anchor_steps, 1u);
  EXPECT_LT(faulty.max_switch_jump_m, 0.01);
  std::printf(
      "%s: ATE %.4f m clean, %.4f m with faults (%.3fx); %d switches, %d re-init requests, max "
      "switch jump %.5f m\n",
      seq.c_str(), *clean.output_ate_rmse_m, *faulty.output_ate_rmse_m,
      *faulty.output_ate_rmse_m / *clean.output_ate_rmse_m, faulty.switches, faulty.reinit_requests,
      faulty.max_switch_jump_m);
}

}  // namespace

TEST(ReplayEuroc, V1_01_FiguresHold) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_01_easy/estimates/vislam_realtime_run0.tum");
  checkSequence("v1_01_easy");
}

TEST(ReplayEuroc, V1_02_FiguresHold) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_02_medium/estimates/vislam_realtime_run0.tum");
  checkSequence("v1_02_medium");
}

// A stop request (what hero replay's SIGINT / SIGTERM handler sets) ends the replay at the next
// message; the result covers what was replayed and says why it ended.
TEST(ReplayEuroc, AStopRequestEndsTheReplayAtTheNextMessage) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_01_easy/estimates/vislam_realtime_run0.tum");
  const ReplayConfig c = loadReplayConfig(
      std::string(HERO_SOURCE_DIR) + "/missions/replay/v1_01_easy.yaml", hero::test::dataDir());
  const ReplayInputs inputs = loadReplayInputs(c);
  const ReplayResult full = runReplay(c, inputs);
  hero::StopFlag stop = 0;
  int progress_calls = 0;
  // The second progress call comes after 20,000 messages: ask to stop there.
  const ReplayResult stopped = runReplay(
      c, inputs,
      [&](double) {
        if (++progress_calls == 2) stop = SIGINT;
      },
      &stop);
  EXPECT_EQ(full.stop_request, 0);
  EXPECT_EQ(stopped.stop_request, SIGINT);
  EXPECT_EQ(progress_calls, 2);
  EXPECT_LT(stopped.end_us, full.end_us);
  EXPECT_GT(stopped.output.size(), 0u);
  EXPECT_LT(stopped.output.size(), full.output.size());
  EXPECT_EQ(stopped.start_us, full.start_us);
}
