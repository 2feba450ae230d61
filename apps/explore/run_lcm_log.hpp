#pragma once
// The LCM log of a hero explore run (DIR/run.lcmlog): what crossed HeRO's bus in the simulated
// run, on the channels and in the messages of the onboard stack (lcmtypes/README.md), so the same
// tools read a simulated run and a flight: every odometry sample (HERO_ODOM_<stream>) and IMU
// reading (HERO_IMU) the resiliency logic was given, its output (HERO_STATE, at the mission's csv
// rate), its events (HERO_EVENTS) and re-init requests (HERO_REINIT), and the tree's action
// transitions (HERO_BT). Event timestamps are the simulation's clock (µs since the run's start),
// as every utime. Writes are buffered by the C library; a failed write throws.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "estimation/hero_state.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/odometry_sample.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "executive/bt/status.hpp"

namespace hero::explore {

// The executive's channel (the estimator's are estimation::EdgeChannels).
inline constexpr const char* kBtChannel = "HERO_BT";

class RunLcmLog {
 public:
  // stream_names: the configured streams in configuration order (HERO_STATE names them, the
  // odometry channels are HERO_ODOM_<name>). Throws std::runtime_error when the file cannot be
  // created.
  RunLcmLog(const std::filesystem::path& path, std::vector<std::string> stream_names);
  ~RunLcmLog();
  RunLcmLog(const RunLcmLog&) = delete;
  RunLcmLog& operator=(const RunLcmLog&) = delete;

  // Logged at now_us, when the logic was given it (the sample's own stamp is its measurement time).
  void odometry(int stream, const estimation::OdometrySample& sample, TimeUs now_us);
  void imu(const estimation::ImuSample& sample);
  void state(const estimation::HeroState& state, TimeUs now_us);
  void event(const estimation::ResiliencyEvent& event);
  void reinit(const estimation::ReinitRequest& request);
  void btTransition(TimeUs now_us, std::uint16_t uid, const std::string& type,
                    const std::string& name, const std::string& path, bt::NodeStatus from,
                    bt::NodeStatus to);

  std::size_t messages() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::explore
