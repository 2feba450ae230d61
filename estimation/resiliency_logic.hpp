#pragma once
// HeRO's resiliency logic: supervises N heterogeneous odometry streams (and optionally an IMU),
// runs the confidence checks, drives each stream's state machine, sends re-init requests, selects
// a stream and keeps the output continuous across switches and resets.
//
// Pure of clocks and I/O: the caller passes every sample with its timestamp and calls update(now)
// to advance time (gaps are detected there). Not thread-safe; one owner drives it. After the
// constructor no steady-state call allocates: events and requests allocate only when they happen.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "estimation/frames/frame_monitor.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/imu_sample.hpp"
#include "estimation/odometry_sample.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "estimation/stream_config.hpp"

namespace hero::estimation {

class ResiliencyLogic {
 public:
  explicit ResiliencyLogic(ResiliencyConfig config);
  ~ResiliencyLogic();
  ResiliencyLogic(const ResiliencyLogic&) = delete;
  ResiliencyLogic& operator=(const ResiliencyLogic&) = delete;

  const ResiliencyConfig& config() const;
  int streamCount() const;
  // Index of the stream with that name, or -1.
  int streamIndex(std::string_view name) const;

  // Feeds one sample of stream `stream` (an index from streamIndex). Invalid samples are rejected
  // with an event and never reach the output. Returns false when rejected.
  bool addOdometry(int stream, const OdometrySample& sample);
  // Feeds one reading of IMU `source` (its index in ResiliencyConfig::imu.sources; the first
  // overload is source 0, the only one when no sources are named). Ignored without an IMU
  // configured; throws std::invalid_argument for a source index out of range.
  void addImu(const ImuSample& sample);
  void addImu(int source, const ImuSample& sample);
  // Index of the IMU with that name (ImuThresholds::sources; "imu" when none are named), or -1.
  int imuSourceIndex(std::string_view name) const;
  int imuSourceCount() const;
  // The vehicle stands on the ground with its motors stopped (the autopilot's landed state), or
  // no longer does. While it does, the IMU filter takes zero-velocity updates and a dead-reckoned
  // output keeps its position and reports zero velocity.
  void setAtRest(bool at_rest);

  // Advances the logic to `now_us`: time-based checks, state machine, selection, output.
  const HeroState& update(TimeUs now_us);
  const HeroState& state() const;
  // What the frame checks found for stream `stream` (body frame, world tilt, corrections).
  const StreamFrame& streamFrame(int stream) const;

  // Asks streams to re-initialise now (the executive's RequestReinit): every stream that is not
  // Healthy when `failed` is true, plus the streams named in `names`. Each gets a fresh attempt
  // budget and its request is sent by the next update() (see StreamSupervisor::requestReinit).
  // Returns how many streams were asked; throws std::invalid_argument for a name no stream has
  // (before asking any). Allocates (rare: a mission-level action).
  int requestReinit(bool failed, std::span<const std::string> names, TimeUs now_us,
                    std::string_view reason);

  // Events and re-init requests produced since the last clear; the caller drains them.
  std::span<const ResiliencyEvent> events() const;
  void clearEvents();
  std::span<const ReinitRequest> reinitRequests() const;
  void clearReinitRequests();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::estimation
