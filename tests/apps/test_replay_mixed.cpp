// The figures issue 10 asks of the resiliency logic on streams as real, heterogeneous algorithms
// publish them. The mixed sets are made from the shipped EuRoC V1_01 / V1_02 VISLAM runs by the
// replay's `derive:` (missions/replay/*_mixed*.yaml): five runs re-expressed as cam0 poses, one
// in a world rotated 110 deg about x, one at an irregular 5-12 Hz with 0.6 s holes, one with
// duplicated stamps, one written as EuRoC CSV (ns) and one as TUM in ns.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "apps/replay/replay_config.hpp"
#include "apps/replay/replay_runner.hpp"
#include "estimation/recorded/trajectory_evaluation.hpp"
#include "estimation/recorded/trajectory_file.hpp"
#include "tests/support/data_dir.hpp"

using namespace hero::replay;
using hero::estimation::EventKind;

namespace {

ReplayConfig config(const std::string& name) {
  return loadReplayConfig(std::string(HERO_SOURCE_DIR) + "/missions/replay/" + name + ".yaml",
                          hero::test::dataDir());
}

ReplayResult replay(const ReplayConfig& c) {
  return runReplay(c, loadReplayInputs(c));
}

const StreamFigures& stream(const ReplayResult& r, const std::string& name) {
  for (const auto& s : r.streams) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no stream " + name);
}

bool isCameraStream(const std::string& name) {
  return name == "run1" || name == "run3" || name == "run5" || name == "run7" || name == "run9";
}

// The first time `stream` became the output, or -1.
hero::TimeUs firstSelected(const ReplayResult& r, const std::string& name) {
  for (const auto& e : r.events) {
    if (e.kind == EventKind::Switch && e.stream == name) return e.stamp_us;
  }
  return -1;
}

hero::TimeUs firstFrameEvent(const ReplayResult& r, const std::string& name,
                             const std::string& containing) {
  for (const auto& e : r.events) {
    if (e.kind == EventKind::Frame && e.stream == name &&
        e.reason.find(containing) != std::string::npos)
      return e.stamp_us;
  }
  return -1;
}

void declaredSet(const std::string& seq) {
  const ReplayResult body = replay(config(seq));
  const ReplayConfig mixed_config = config(seq + "_mixed");
  const ReplayInputs inputs = loadReplayInputs(mixed_config);
  const ReplayResult mixed = runReplay(mixed_config, inputs);
  ASSERT_TRUE(body.output_ate_rmse_m && mixed.output_ate_rmse_m);
  EXPECT_LE(*mixed.output_ate_rmse_m, 1.1 * *body.output_ate_rmse_m);
  EXPECT_EQ(mixed.switches, 0);
  EXPECT_EQ(mixed.reinit_requests, 0);
  for (const auto& e : mixed.events) {
    EXPECT_NE(e.kind, EventKind::CheckFailed) << e.stream << ": " << e.reason;
  }
  // The tilted world is levelled within 2 deg of the 110 deg it was rotated by, within 2 s of its
  // first sample, and it fed the output at no time before.
  const StreamFigures& tilted = stream(mixed, "run6");
  EXPECT_EQ(tilted.world_frame, "levelled");
  EXPECT_NEAR(tilted.tilt_deg, 110.0, 2.0);
  const hero::TimeUs levelled = firstFrameEvent(mixed, "run6", "levelled");
  ASSERT_GE(levelled, 0);
  EXPECT_LE(hero::toSeconds(levelled - inputs.streams[6].front().stamp_us), 2.0);
  const hero::TimeUs selected = firstSelected(mixed, "run6");
  EXPECT_TRUE(selected < 0 || selected >= levelled);
  // The camera streams were converted, not named: their body frames check out.
  for (const auto& s : mixed.streams) {
    EXPECT_NE(s.body_frame, "rotated") << s.name;
  }
  // The files as written: formats and units detected, duplicates dropped and counted.
  EXPECT_EQ(stream(mixed, "run4").format, "euroc_csv");
  EXPECT_EQ(stream(mixed, "run4").time_unit, "ns");
  EXPECT_EQ(stream(mixed, "run9").format, "tum");
  EXPECT_EQ(stream(mixed, "run9").time_unit, "ns");
  EXPECT_GT(stream(mixed, "run8").duplicates_dropped, 30u);
  EXPECT_EQ(stream(mixed, "run0").duplicates_dropped, 0u);
  std::printf(
      "%s mixed, declared: ATE %.4f m (all-body %.4f m, %.3fx), run6 tilt %.2f deg "
      "levelled %.2f s after its first sample\n",
      seq.c_str(), *mixed.output_ate_rmse_m, *body.output_ate_rmse_m,
      *mixed.output_ate_rmse_m / *body.output_ate_rmse_m, tilted.tilt_deg,
      hero::toSeconds(levelled - inputs.streams[6].front().stamp_us));
}

void undeclaredSet(const std::string& seq) {
  const ReplayResult r = replay(config(seq + "_mixed_undeclared"));
  // Every camera stream is named as publishing a rotated frame, with the advice to declare it;
  // none is given up, and none fed the output.
  for (const auto& s : r.streams) {
    if (isCameraStream(s.name)) {
      EXPECT_EQ(s.body_frame, "rotated") << s.name;
      EXPECT_NEAR(s.body_rotation_deg, 89.0, 3.0) << s.name;
      EXPECT_GE(firstFrameEvent(r, s.name, "declare sensor_to_body"), 0) << s.name;
      EXPECT_LT(firstSelected(r, s.name), 0) << s.name;
    } else {
      EXPECT_NE(s.body_frame, "rotated") << s.name;
    }
  }
  for (const auto& e : r.events) EXPECT_NE(e.kind, EventKind::GaveUp) << e.stream;
  // The tilted world is never the output before it is levelled.
  const hero::TimeUs levelled = firstFrameEvent(r, "run6", "levelled");
  ASSERT_GE(levelled, 0) << "the tilted world was levelled once its body frame was known";
  EXPECT_NEAR(stream(r, "run6").tilt_deg, 110.0, 2.0);
  const hero::TimeUs selected = firstSelected(r, "run6");
  EXPECT_TRUE(selected < 0 || selected >= levelled);
  ASSERT_TRUE(r.output_ate_rmse_m);
  EXPECT_LE(*r.output_ate_rmse_m, 0.1);
  std::printf("%s mixed, undeclared: ATE %.4f m, %d switches, %d re-init requests\n", seq.c_str(),
              *r.output_ate_rmse_m, r.switches, r.reinit_requests);
}

}  // namespace

TEST(ReplayMixed, V1_01_DeclaredFramesKeepTheAllBodyFigures) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_01_easy/mav0/cam0/sensor.yaml");
  declaredSet("v1_01_easy");
}

TEST(ReplayMixed, V1_02_DeclaredFramesKeepTheAllBodyFigures) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_02_medium/estimates/vislam_realtime_run0.tum");
  HERO_REQUIRE_DATA_PATH(cam, "euroc/V1_01_easy/mav0/cam0/sensor.yaml");
  declaredSet("v1_02_medium");
}

TEST(ReplayMixed, V1_01_UndeclaredFramesAreNamedNotVotedAway) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_01_easy/mav0/cam0/sensor.yaml");
  undeclaredSet("v1_01_easy");
}

TEST(ReplayMixed, V1_02_UndeclaredFramesAreNamedNotVotedAway) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_02_medium/estimates/vislam_realtime_run0.tum");
  HERO_REQUIRE_DATA_PATH(cam, "euroc/V1_01_easy/mav0/cam0/sensor.yaml");
  undeclaredSet("v1_02_medium");
}

// In every shipped replay configuration the output is no worse than the streams it followed
// (each at the times it was followed) and than the median stream.
TEST(ReplayMixed, TheOutputIsNoWorseThanTheFollowedAndTheMedianStream) {
  HERO_REQUIRE_DATA_PATH(dir, "euroc/V1_02_medium/estimates/vislam_realtime_run0.tum");
  HERO_REQUIRE_DATA_PATH(cam, "euroc/V1_01_easy/mav0/cam0/sensor.yaml");
  for (const std::string name :
       {"v1_01_easy", "v1_01_easy_faults", "v1_01_easy_mixed", "v1_01_easy_mixed_undeclared",
        "v1_02_medium", "v1_02_medium_faults", "v1_02_medium_mixed",
        "v1_02_medium_mixed_undeclared"}) {
    const ReplayResult r = replay(config(name));
    ASSERT_TRUE(r.output_ate_rmse_m && r.followed_ate_rmse_m && r.median_stream_ate_rmse_m) << name;
    EXPECT_LE(*r.output_ate_rmse_m, *r.followed_ate_rmse_m) << name;
    EXPECT_LE(*r.output_ate_rmse_m, *r.median_stream_ate_rmse_m) << name;
    std::printf("%-30s output %.5f m, followed %.5f m, median %.5f m\n", name.c_str(),
                *r.output_ate_rmse_m, *r.followed_ate_rmse_m, *r.median_stream_ate_rmse_m);
  }
}

// A 0.3 m/s drift on the followed stream while the vehicle flies at >= 1.5 m/s (the fastest 3 s
// of V1_02) is caught within 3 s, along every axis, and at four start times on that stretch.
TEST(ReplayMixed, DriftAtSpeedIsCaughtWithinThreeSeconds) {
  HERO_REQUIRE_DATA_PATH(gt_path, "euroc/V1_02_medium/groundtruth.tum");
  const auto gt = hero::estimation::readTrajectoryFile(gt_path).poses;
  ReplayConfig c = config("v1_02_medium");
  const ReplayInputs inputs = loadReplayInputs(c);
  hero::TimeUs start_us = inputs.streams[0].front().stamp_us;
  for (const auto& s : inputs.streams) start_us = std::min(start_us, s.front().stamp_us);
  for (const double at_s : {53.5, 54.0, 54.5, 55.0}) {
    // The vehicle's mean speed over the 3 s after the drift starts: path length / 3 s.
    double path_m = 0.0;
    const hero::TimeUs from_us = start_us + hero::fromSeconds(at_s);
    for (std::size_t k = 1; k < gt.size(); ++k) {
      if (gt[k - 1].stamp_us >= from_us && gt[k].stamp_us <= from_us + hero::fromSeconds(3.0))
        path_m += (gt[k].p - gt[k - 1].p).norm();
    }
    ASSERT_GE(path_m / 3.0, 1.5) << "not a fast stretch at " << at_s << " s";
    for (int axis = 0; axis < 3; ++axis) {
      ReplayConfig drifting = c;
      drifting.streams[0].faults = {FaultSpec{FaultType::Drift, at_s, 5.0, 0.3, axis}};
      const ReplayResult r = runReplay(drifting, inputs);
      ASSERT_EQ(r.detections.size(), 1u);
      ASSERT_TRUE(r.detections[0].latency_s()) << "drift at " << at_s << " s, axis " << axis;
      EXPECT_LE(*r.detections[0].latency_s(), 3.0) << "drift at " << at_s << " s, axis " << axis;
      std::printf("drift 0.3 m/s from %.1f s along %c: caught by %s after %.2f s\n", at_s,
                  "xyz"[axis], r.detections[0].check.c_str(), *r.detections[0].latency_s());
    }
  }
}
