// Steady-state cost of ResiliencyLogic: one odometry sample of one stream plus update(), with every
// stream Healthy, the IMU enabled and fed at its nominal rate, the consistency check running on
// full histories, and every stream publishing a sensor's pose (its declared sensor_to_body
// converts each sample) in a world of its own; the vehicle turns about one axis only, so the frame
// monitor never pins the frames down and keeps comparing every pair (its costliest state).
// Architecture rule 5: this path never touches the heap; the benchmark checks that.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "estimation/resiliency_logic.hpp"
#include "tests/support/allocation_counter.hpp"

namespace {

using hero::TimeUs;
using namespace hero::estimation;

// The vehicle flies a horizontal circle at 1 m/s with a small vertical oscillation. The period is
// exactly 12 s, so one pre-generated table of noisy samples per stream can be replayed forever
// without a discontinuity (the noise simply repeats every 12 s).
constexpr double kPeriodS = 12.0;
constexpr double kSpeedMS = 1.0;
constexpr double kRadiusM = kSpeedMS * kPeriodS / (2.0 * std::numbers::pi);
constexpr double kYawRateRadS = 2.0 * std::numbers::pi / kPeriodS;
constexpr double kHeaveAmplitudeM = 0.1;
constexpr double kHeavePeriodS = 4.0;  // divides kPeriodS
constexpr double kGravityMS2 = 9.81;

constexpr TimeUs kOdometryPeriodUs = 50'000;  // 20 Hz, the streams' nominal rate
constexpr TimeUs kImuPeriodUs = 5'000;        // 200 Hz, the IMU's nominal rate
constexpr TimeUs kCycleUs = 12'000'000;
constexpr std::size_t kOdometryPerCycle = kCycleUs / kOdometryPeriodUs;
constexpr std::size_t kImuPerCycle = kCycleUs / kImuPeriodUs;
constexpr TimeUs kStartUs = 1'000'000;
constexpr TimeUs kWarmUpUs = 5'000'000;  // past probation (2 s) with full consistency windows (2 s)

constexpr double kPositionNoiseM = 0.003;
constexpr double kAttitudeNoiseRad = 0.001;
constexpr double kGyroNoiseRadS = 0.005;
constexpr double kAccelNoiseMS2 = 0.05;
constexpr double kPositionSigmaM = 0.01;  // reported in each sample's covariance

Eigen::Vector3d positionAt(double t_s) {
  const double phase = kYawRateRadS * t_s;
  const double heave = 2.0 * std::numbers::pi / kHeavePeriodS;
  return {kRadiusM * std::sin(phase), -kRadiusM * std::cos(phase),
          1.5 + kHeaveAmplitudeM * std::sin(heave * t_s)};
}

// Body x along the track, z up: the yaw follows the circle's tangent.
Eigen::Quaterniond attitudeAt(double t_s) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(kYawRateRadS * t_s, Eigen::Vector3d::UnitZ()));
}

Eigen::Vector3d accelWorldAt(double t_s) {
  const double phase = kYawRateRadS * t_s;
  const double heave = 2.0 * std::numbers::pi / kHeavePeriodS;
  const double centripetal = kRadiusM * kYawRateRadS * kYawRateRadS;
  return {-centripetal * std::sin(phase), centripetal * std::cos(phase),
          -kHeaveAmplitudeM * heave * heave * std::sin(heave * t_s)};
}

Eigen::Vector3d gaussian3(std::mt19937& rng, double sigma) {
  std::normal_distribution<double> n(0.0, sigma);
  return {n(rng), n(rng), n(rng)};
}

struct StreamPose {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

// The sensor stream i publishes: turned about z and x by a stream-dependent angle, 10 cm out.
hero::estimation::SensorToBody sensorOf(int i) {
  hero::estimation::SensorToBody e;
  e.q_body_sensor = Eigen::AngleAxisd(0.5 * i, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitX());
  e.p_body_sensor = Eigen::Vector3d(0.1, -0.05 * i, 0.02);
  return e;
}

// All inputs of the run, generated before timing starts. Stream i reports in its own world frame
// (rotated and shifted from the others) and samples at an offset of i/N of the period, so that
// the N streams' samples interleave evenly.
struct Scenario {
  explicit Scenario(int stream_count) : n(stream_count), poses(static_cast<std::size_t>(n)) {
    std::mt19937 rng(42);
    for (int i = 0; i < n; ++i) {
      const Eigen::Quaterniond q_stream_world(Eigen::AngleAxisd(0.7 * i, Eigen::Vector3d::UnitZ()));
      const Eigen::Vector3d p_stream_world(10.0 * i, -3.0 * i, 0.5 * i);
      auto& table = poses[static_cast<std::size_t>(i)];
      table.reserve(kOdometryPerCycle);
      for (std::size_t j = 0; j < kOdometryPerCycle; ++j) {
        const double t_s = hero::toSeconds(odometryStamp(i, j) - kStartUs);
        const Eigen::Vector3d dtheta = gaussian3(rng, kAttitudeNoiseRad);
        const Eigen::Quaterniond q_noise(Eigen::AngleAxisd(dtheta.norm(), dtheta.normalized()));
        const hero::estimation::SensorToBody sensor = sensorOf(i);
        const Eigen::Vector3d p_sensor = positionAt(t_s) + attitudeAt(t_s) * sensor.p_body_sensor;
        table.push_back(
            {q_stream_world * p_sensor + p_stream_world + gaussian3(rng, kPositionNoiseM),
             (q_stream_world * attitudeAt(t_s) * q_noise * sensor.q_body_sensor).normalized()});
      }
    }
    imu.reserve(kImuPerCycle);
    for (std::size_t m = 0; m < kImuPerCycle; ++m) {
      const double t_s = hero::toSeconds(static_cast<TimeUs>(m) * kImuPeriodUs);
      ImuSample s;
      s.gyro_rad_s = Eigen::Vector3d(0.0, 0.0, kYawRateRadS) + gaussian3(rng, kGyroNoiseRadS);
      s.accel_m_s2 = attitudeAt(t_s).conjugate() *
                         (accelWorldAt(t_s) + Eigen::Vector3d(0.0, 0.0, kGravityMS2)) +
                     gaussian3(rng, kAccelNoiseMS2);
      imu.push_back(s);
    }
  }

  // Stamp of stream i's j-th sample (j counts from the start of the run).
  TimeUs odometryStamp(int i, std::size_t j) const {
    return kStartUs + static_cast<TimeUs>(j) * kOdometryPeriodUs + i * kOdometryPeriodUs / n;
  }

  int n;
  std::vector<std::vector<StreamPose>> poses;
  std::vector<ImuSample> imu;
};

ResiliencyConfig benchConfig(int stream_count) {
  ResiliencyConfig c;
  c.imu.enabled = true;
  for (int i = 0; i < stream_count; ++i) {
    StreamConfig s;
    s.name = "s" + std::to_string(i);
    s.rank = i;
    s.has_sensor_to_body = true;
    s.sensor_to_body = sensorOf(i);
    c.streams.push_back(s);
  }
  return c;
}

// Drives one ResiliencyLogic through the scenario, one odometry sample per step, in stamp order.
class Driver {
 public:
  Driver(const Scenario& scenario, ResiliencyLogic& logic)
      : sc_(scenario), logic_(logic), samples_(static_cast<std::size_t>(scenario.n)) {
    for (auto& s : samples_) {
      s.fields = kPosition | kAttitude;
      s.pose_cov.diagonal() << Eigen::Vector3d::Constant(kPositionSigmaM * kPositionSigmaM),
          Eigen::Vector3d::Constant(kAttitudeNoiseRad * kAttitudeNoiseRad);
      s.has_pose_cov = true;
    }
  }

  TimeUs now() const { return now_us_; }

  // One steady-state update: the IMU samples due by the next odometry stamp, that odometry sample,
  // then update().
  void step() {
    const int i = static_cast<int>(k_ % static_cast<std::size_t>(sc_.n));
    const std::size_t j = k_ / static_cast<std::size_t>(sc_.n);
    ++k_;
    now_us_ = sc_.odometryStamp(i, j);
    while (kStartUs + static_cast<TimeUs>(imu_index_) * kImuPeriodUs <= now_us_) {
      ImuSample imu = sc_.imu[imu_index_ % kImuPerCycle];
      imu.stamp_us = kStartUs + static_cast<TimeUs>(imu_index_) * kImuPeriodUs;
      logic_.addImu(imu);
      ++imu_index_;
    }
    OdometrySample& s = samples_[static_cast<std::size_t>(i)];
    const StreamPose& pose = sc_.poses[static_cast<std::size_t>(i)][j % kOdometryPerCycle];
    s.stamp_us = now_us_;
    s.p_world = pose.p;
    s.q_world_body = pose.q;
    logic_.addOdometry(i, s);
    benchmark::DoNotOptimize(&logic_.update(now_us_));
  }

 private:
  const Scenario& sc_;
  ResiliencyLogic& logic_;
  std::vector<OdometrySample> samples_;
  std::size_t k_ = 0;
  std::size_t imu_index_ = 0;
  TimeUs now_us_ = kStartUs;
};

bool allHealthy(const HeroState& s) {
  for (const auto& st : s.streams) {
    if (st.state != StreamState::Healthy) return false;
  }
  return s.selected == 0 && s.quality.att && s.quality.p;
}

void BM_ResiliencyUpdate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario scenario(n);
  ResiliencyLogic logic(benchConfig(n));
  Driver driver(scenario, logic);
  while (driver.now() < kStartUs + kWarmUpUs) driver.step();
  if (!allHealthy(logic.state())) {
    state.SkipWithError("warm-up did not bring every stream to Healthy with stream 0 selected");
    return;
  }
  logic.clearEvents();
  logic.clearReinitRequests();

  const long allocations_before = hero::test::allocationCount();
  for (auto _ : state) driver.step();
  const long allocations = hero::test::allocationCount() - allocations_before;

  state.SetItemsProcessed(state.iterations());
  state.counters["allocs_per_update"] =
      benchmark::Counter(static_cast<double>(allocations), benchmark::Counter::kAvgIterations);
  state.counters["sim_s"] = hero::toSeconds(driver.now() - kStartUs);
  if (allocations != 0) {
    state.SkipWithError("steady-state update allocated");
  } else if (!logic.events().empty() || !allHealthy(logic.state())) {
    state.SkipWithError("not a steady state: events were raised during the timed loop");
  }
}
BENCHMARK(BM_ResiliencyUpdate)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
