#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

TEST(ReplayConfig, FileFormatsAndDerivedRecordingsAreReadAndCheckedWithTheirLines) {
  const ReplayConfig c = loadReplayConfig(writeTemp("derive.yaml", R"(
streams:
  - name: cam
    file: a.csv
    format: euroc_csv
    time_unit: ns
    derive:
      publish_sensor: {translation: [0.1, 0, 0], quaternion_xyzw: [0, 0, 0, 1]}
      world_rotation: {axis: [1, 0, 0], angle_deg: 110}
      irregular_rate: {min_hz: 5, max_hz: 12, hole_every_s: 10, hole_s: 0.6, seed: 3}
      duplicate_every: 40
      write_as: {format: euroc_csv}
)"),
                                          std::nullopt);
  ASSERT_EQ(c.streams.size(), 1u);
  EXPECT_EQ(c.streams[0].read.format, hero::estimation::TrajectoryFormat::EurocCsv);
  EXPECT_EQ(c.streams[0].read.time_unit, hero::estimation::TimeUnit::Nanoseconds);
  ASSERT_TRUE(c.streams[0].derive);
  const DerivedRecording& d = *c.streams[0].derive;
  EXPECT_TRUE(d.publish_sensor && d.rotate_world && d.irregular);
  EXPECT_NEAR(Eigen::AngleAxisd(d.q_world).angle(), 110.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(d.duplicate_every, 40u);
  EXPECT_EQ(d.write_as, hero::estimation::TrajectoryFormat::EurocCsv);
  EXPECT_EQ(d.time_unit, hero::estimation::TimeUnit::Nanoseconds);

  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    format: csv\n"),
            "cfg.yaml:4: stream 'a'.format: expected auto, tum or euroc_csv, got 'csv'");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    time_unit: [s]\n"),
            "cfg.yaml:4: stream 'a'.time_unit: expected auto, s or ns, got a list");
  EXPECT_EQ(
      errorOf("streams:\n  - name: a\n    file: a.tum\n    derive: {duplicate_every: -1}\n"),
      "cfg.yaml:4: stream 'a'.derive.duplicate_every: value -1 out of range [0, 2.14748e+09]");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    derive:\n      irregular_rate: "
                    "{min_hz: 12, max_hz: 5}\n"),
            "cfg.yaml:5: stream 'a'.derive.irregular_rate: max_hz must not be below min_hz");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    derive: {write_as: {format: "
                    "euroc_csv, time_unit: s}}\n"),
            "cfg.yaml:4: stream 'a'.derive.write_as.time_unit: EuRoC CSV stamps are always in ns");
  EXPECT_EQ(errorOf("streams:\n  - name: a\n    file: a.tum\n    derive: {shuffle: true}\n"),
            "cfg.yaml:4: stream 'a'.derive: unknown key 'shuffle'");
}

// A recording re-expressed as a camera in a tilted world, at an irregular rate, written as EuRoC
// CSV: read back, its poses are the recording's, moved exactly as declared.
TEST(ReplayConfig, ADerivedRecordingIsTheRecordingAsAnotherAlgorithmWouldWriteIt) {
  std::string tum;
  for (int k = 0; k < 400; ++k) {
    const double t = 1403715000.0 + 0.05 * k;
    tum += std::to_string(t) + " " + std::to_string(0.01 * k) + " 1 2 0 0 " +
           std::to_string(std::sin(0.001 * k)) + " " + std::to_string(std::cos(0.001 * k)) + "\n";
  }
  const std::string file = writeTemp("rec.tum", tum);
  const std::string cfg = writeTemp("derived.yaml", "streams:\n  - name: cam\n    file: " + file +
                                                        R"(
    derive:
      publish_sensor: {translation: [0.1, 0.2, 0.3], quaternion_xyzw: [0, 0, 0.7071068, 0.7071068]}
      world_rotation: {axis: [0, 1, 0], angle_deg: 30}
      irregular_rate: {min_hz: 5, max_hz: 12, hole_every_s: 8, hole_s: 0.6}
      duplicate_every: 10
      write_as: {format: euroc_csv}
)");
  const ReplayConfig c = loadReplayConfig(cfg, std::nullopt);
  const ReplayInputs in = loadReplayInputs(c);
  const auto& rec = in.recordings[0];
  const auto& pub = in.streams[0];
  EXPECT_EQ(in.files[0].format, hero::estimation::TrajectoryFormat::EurocCsv);
  EXPECT_EQ(in.files[0].time_unit, hero::estimation::TimeUnit::Nanoseconds);
  EXPECT_GT(in.files[0].duplicates_dropped, 0u);
  EXPECT_NE(in.derived_text[0].find("#timestamp [ns]"), std::string::npos);
  ASSERT_GT(pub.size(), 60u);
  EXPECT_LT(pub.size(), rec.size() / 2) << "5-12 Hz out of 20 Hz";
  const DerivedRecording& d = *c.streams[0].derive;
  double largest_gap_s = 0.0;
  for (std::size_t k = 0; k < pub.size(); ++k) {
    if (k > 0)
      largest_gap_s =
          std::max(largest_gap_s, hero::toSeconds(pub[k].stamp_us - pub[k - 1].stamp_us));
    const auto body = std::find_if(rec.begin(), rec.end(),
                                   [&](const auto& p) { return p.stamp_us == pub[k].stamp_us; });
    ASSERT_NE(body, rec.end());
    const Eigen::Vector3d expected = d.q_world * (body->p + body->q * d.sensor.p_body_sensor);
    EXPECT_LT((pub[k].p - expected).norm(), 1e-6);
    EXPECT_LT(pub[k].q.angularDistance(d.q_world * body->q * d.sensor.q_body_sensor), 1e-6);
  }
  EXPECT_GE(largest_gap_s, 0.6);
  EXPECT_LE(largest_gap_s, 0.6 + 0.2 + 1e-6);
}
