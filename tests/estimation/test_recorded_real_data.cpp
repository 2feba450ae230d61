// The readers and the evaluation on the real EuRoC V1_01 recordings of shared/data.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include "estimation/recorded/euroc_imu.hpp"
#include "estimation/recorded/euroc_trajectory.hpp"
#include "estimation/recorded/trajectory_evaluation.hpp"
#include "estimation/recorded/trajectory_file.hpp"
#include "estimation/recorded/tum.hpp"
#include "tests/support/data_dir.hpp"

namespace hero::estimation {
namespace {

constexpr int kVislamRuns = 10;

TEST(RecordedRealData, ReadsV101GroundTruth) {
  HERO_REQUIRE_DATA_PATH(path, "euroc/V1_01_easy/groundtruth.tum");
  const auto gt = readTumFile(path);
  EXPECT_GT(gt.size(), 28000u);
  // 200 Hz motion capture.
  const double duration_s = toSeconds(gt.back().stamp_us - gt.front().stamp_us);
  EXPECT_NEAR(static_cast<double>(gt.size() - 1) / duration_s, 200.0, 2.0);
}

TEST(RecordedRealData, VislamRunsOfV101HavePlausibleAte) {
  HERO_REQUIRE_DATA_PATH(gt_path, "euroc/V1_01_easy/groundtruth.tum");
  const auto gt = readTumFile(gt_path);
  for (int run = 0; run < kVislamRuns; ++run) {
    const std::string name =
        "euroc/V1_01_easy/estimates/vislam_realtime_run" + std::to_string(run) + ".tum";
    HERO_REQUIRE_DATA_PATH(path, name);
    const auto est = readTumFile(path);
    EXPECT_GT(est.size(), 1900u) << name;
    const AteResult ate = ateRmse(est, gt);
    std::cout << name << ": ATE " << ate.rmse_m << " m over " << ate.matched << " of " << est.size()
              << " poses, yaw " << ate.alignment.yaw_rad << " rad\n";
    EXPECT_GT(ate.rmse_m, 0.005) << name;
    EXPECT_LT(ate.rmse_m, 0.5) << name;
    EXPECT_GT(ate.matched, est.size() * 9 / 10) << name;
  }
}

TEST(RecordedRealData, ReadsVislamRunsOfV102) {
  for (int run = 0; run < kVislamRuns; ++run) {
    HERO_REQUIRE_DATA_PATH(
        path, "euroc/V1_02_medium/estimates/vislam_realtime_run" + std::to_string(run) + ".tum");
    EXPECT_GT(readTumFile(path).size(), 100u) << path;
  }
}

// The ground truth and an estimate through readTrajectoryFile, then the estimate rewritten as a
// EuRoC CSV and as a nanosecond TUM file and read back: same stamps to the microsecond, same ATE.
TEST(RecordedRealData, TrajectoryFileReadsV101InEveryFormatWithTheSameAte) {
  HERO_REQUIRE_DATA_PATH(gt_path, "euroc/V1_01_easy/groundtruth.tum");
  HERO_REQUIRE_DATA_PATH(est_path, "euroc/V1_01_easy/estimates/vislam_realtime_run0.tum");
  const TrajectoryFile gt = readTrajectoryFile(gt_path);
  const TrajectoryFile est = readTrajectoryFile(est_path);
  for (const TrajectoryFile* file : {&gt, &est}) {
    EXPECT_EQ(file->format, TrajectoryFormat::Tum);
    EXPECT_EQ(file->time_unit, TimeUnit::Seconds);
    EXPECT_EQ(file->duplicates_dropped, 0u);
  }
  EXPECT_GT(gt.poses.size(), 28000u);
  EXPECT_GT(est.poses.size(), 1900u);
  const std::vector<StampedPose> via_tum = readTumFile(est_path);
  ASSERT_EQ(via_tum.size(), est.poses.size());
  for (std::size_t i = 0; i < via_tum.size(); ++i) {
    ASSERT_EQ(via_tum[i].stamp_us, est.poses[i].stamp_us) << i;
  }
  const double ate_m = ateRmse(est.poses, gt.poses).rmse_m;

  std::stringstream euroc;
  writeEurocTrajectory(euroc, est.poses);
  std::stringstream tum_ns;
  writeTum(tum_ns, est.poses, TimeUnit::Nanoseconds);
  for (std::stringstream* text : {&euroc, &tum_ns}) {
    const TrajectoryFile back = readTrajectory(*text, "rewritten");
    EXPECT_EQ(back.format, text == &euroc ? TrajectoryFormat::EurocCsv : TrajectoryFormat::Tum);
    EXPECT_EQ(back.time_unit, TimeUnit::Nanoseconds);
    ASSERT_EQ(back.poses.size(), est.poses.size());
    for (std::size_t i = 0; i < back.poses.size(); ++i) {
      ASSERT_EQ(back.poses[i].stamp_us, est.poses[i].stamp_us) << i;
    }
    EXPECT_NEAR(ateRmse(back.poses, gt.poses).rmse_m, ate_m, 1e-6);
  }
}

TEST(RecordedRealData, ReadsV101ImuAt200HzWithGravity) {
  HERO_REQUIRE_DATA_PATH(path, "euroc/V1_01_easy/mav0/imu0/data.csv");
  const auto imu = readEurocImuFile(path);
  EXPECT_GT(imu.size(), 29000u);
  EXPECT_LT(imu.size(), 29200u);
  const double duration_s = toSeconds(imu.back().stamp_us - imu.front().stamp_us);
  EXPECT_NEAR(static_cast<double>(imu.size() - 1) / duration_s, 200.0, 1.0);
  Eigen::Vector3d mean_accel = Eigen::Vector3d::Zero();
  for (const ImuSample& s : imu) mean_accel += s.accel_m_s2;
  mean_accel /= static_cast<double>(imu.size());
  EXPECT_NEAR(mean_accel.norm(), 9.81, 0.1);
}

TEST(RecordedRealData, ReadsV101ImuNoise) {
  HERO_REQUIRE_DATA_PATH(path, "euroc/V1_01_easy/mav0/imu0/sensor.yaml");
  const ImuNoise noise = readEurocImuNoise(path);
  EXPECT_DOUBLE_EQ(noise.gyro_noise_density, 1.6968e-4);
  EXPECT_DOUBLE_EQ(noise.accel_random_walk, 3.0e-3);
  EXPECT_DOUBLE_EQ(noise.rate_hz, 200.0);
}

}  // namespace
}  // namespace hero::estimation
