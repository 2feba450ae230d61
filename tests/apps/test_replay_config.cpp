#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/replay/replay_config.hpp"
#include "apps/replay/replay_runner.hpp"
#include "estimation/recorded/recorded_data_error.hpp"

using namespace hero::replay;

namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "hero_test_replay_config";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string errorOf(const std::string& yaml) {
  try {
    loadReplayConfig(writeTemp("cfg.yaml", yaml), std::nullopt);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    return what.substr(what.find("cfg.yaml"));
  }
  return "";
}

}  // namespace

TEST(ReplayConfig, ParsesStreamsDefaultsFaultsAndResolvesPaths) {
  const std::string path = writeTemp("ok.yaml", R"(
data_dir: data
ground_truth: gt.tum
stream_defaults:
  nominal_rate_hz: 20
  rate: {gap_periods: 3}
streams:
  - name: a
    file: a.tum
    faults:
      - {type: gap, start_s: 5, duration_s: 2}
      - {type: drift, start_s: 10, duration_s: 4, magnitude: 0.3, axis: y}
  - name: b
    file: /abs/b.tum
    rate: {min_fraction: 0.4}
)");
  const ReplayConfig c = loadReplayConfig(path, std::nullopt);
  ASSERT_EQ(c.streams.size(), 2u);
  const std::string base = (std::filesystem::path(path).parent_path() / "data").string();
  EXPECT_EQ(c.streams[0].file, base + "/a.tum");
  EXPECT_EQ(c.streams[1].file, "/abs/b.tum");
  EXPECT_EQ(*c.ground_truth, base + "/gt.tum");
  ASSERT_EQ(c.streams[0].faults.size(), 2u);
  EXPECT_EQ(c.streams[0].faults[1].type, FaultType::Drift);
  EXPECT_EQ(c.streams[0].faults[1].axis, 1);
  EXPECT_DOUBLE_EQ(c.resiliency.streams[1].rate.gap_periods, 3.0);   // from the defaults
  EXPECT_DOUBLE_EQ(c.resiliency.streams[1].rate.min_fraction, 0.4);  // merged, not replaced
  EXPECT_EQ(loadReplayConfig(path, std::string("/elsewhere")).streams[0].file, "/elsewhere/a.tum");
}

TEST(ReplayConfig, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(errorOf("streams:\n  - name: a\n"),
            "cfg.yaml:2: stream 'a': missing required key 'file' (a TUM or EuRoC CSV trajectory)");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    faults:\n      - {type: quake, "
                    "start_s: 1}\n"),
            "cfg.yaml:5: stream 'a' fault: type must be one of gap, jump, drift, divergence, "
            "freeze, nan (got 'quake')");
  EXPECT_EQ(
      errorOf(
          "streams:\n  - name: a\n    file: a.tum\n    faults:\n      - {type: gap, start_s: 1}\n"),
      "cfg.yaml:5: stream 'a' fault (gap): duration_s must be > 0");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    faults:\n      - {type: jump, "
                    "start_s: x}\n"),
            "cfg.yaml:5: stream 'a' fault.start_s: expected a number, got 'x'");
  EXPECT_EQ(errorOf("replay: {delay: 1}\nstreams:\n  - name: a\n    file: a.tum\n"),
            "cfg.yaml:1: replay: unknown key 'delay'");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    colour: red\n"),
            "cfg.yaml:4: stream 'a': unknown key 'colour'");
}

TEST(ReplayConfig, BadTrajectoryFileNamesFileAndLine) {
  const std::string tum = writeTemp("bad.tum", "1.0 0 0 0 0 0 0 1\n2.0 0 0 abc 0 0 0 1\n");
  const std::string cfg = writeTemp("bad.yaml", "streams:\n  - name: a\n    file: " + tum + "\n");
  try {
    loadReplayInputs(loadReplayConfig(cfg, std::nullopt));
    FAIL() << "expected an error";
  } catch (const hero::estimation::RecordedDataError& e) {
    EXPECT_NE(std::string(e.what()).find(tum + ":2:"), std::string::npos) << e.what();
  }
}

TEST(ReplayConfig, ErrorsKeepLineNumbersWithStreamDefaults) {
  const std::string text =
      "stream_defaults:\n  nominal_rate_hz: 20\nstreams:\n  - name: a\n    file: a.tum\n    rank: "
      "x\n";
  EXPECT_EQ(errorOf(text), "cfg.yaml:6: stream 'a'.rank: expected a number, got 'x'");
  EXPECT_EQ(errorOf("stream_defaults:\n  file: a.tum\nstreams:\n  - name: a\n    file: a.tum\n"),
            "cfg.yaml:2: stream_defaults: 'file' belongs to each stream");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    faults:\n      - {type: gap, "
                    "start_s: .nan, duration_s: 1}\n"),
            "cfg.yaml:5: stream 'a' fault.start_s: value .nan out of range");
}
