#pragma once
// One control period of the whole autonomy stack, the same for every way it runs (ARCHITECTURE.md
// rule 3): the lockstep simulator (apps/fly/sim_loop.hpp) and the onboard processes call it.
//
// Between periods the caller hands in what arrived: odometry samples, IMU readings and LiDAR
// scans. Each control period is two calls:
//   1. estimate(now): the resiliency logic's update; the HeroState, and the events and re-init
//      requests the logic produced since the last period (the caller logs them and routes the
//      requests to the streams).
//   2. act(now, inputs): the blackboard is written and the tree ticked when a tick is due (its
//      re-init requests go to the resiliency logic), the mobility services give the setpoint
//      (or the caller's scripted one is flown instead), and the flight controller turns it into
//      thrust and torques; the logic learns whether the motors are off.
// Between the two the caller may read the fresh estimate (a scripted client picks its setpoint
// from it). Everything the stack keeps is in here; time and inputs are arguments, commands and
// events are results. No clock is read, no thread started, nothing written to a file.
//
// Without a mission (StackConfig::mission absent) there is no tree and no mobility services: the
// caller scripts every setpoint (`hero fly`).
//
// It is the EstimatorStep (the logic) and the ExecutiveStep (tree, mobility stack, controller)
// wired together in one process: the tree's re-inits go straight to the logic, the controller's
// motors-off to setAtRest. Onboard the two halves are separate processes on the bus.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "estimation/stream_config.hpp"
#include "runtime/estimator_step.hpp"
#include "runtime/executive_step.hpp"

namespace hero::runtime {

struct StackConfig {
  estimation::ResiliencyConfig resiliency;
  // Complete: the vehicle model (its gravity also builds the autopilot's aid) and nominal_dt_s.
  controllers::ControllerParams controller;
  std::optional<MissionConfig> mission;  // absent: every setpoint is scripted by the caller
};

class StackStep {
 public:
  // Throws std::invalid_argument when a component refuses its configuration, and the tree
  // loader's bt::LoadFailure when the mission tree does not load.
  explicit StackStep(const StackConfig& config);
  ~StackStep();
  StackStep(const StackStep&) = delete;
  StackStep& operator=(const StackStep&) = delete;

  // Inputs, as they arrive. stream / source: the resiliency logic's indices (streamIndex,
  // imuSourceIndex). Returns what the logic returns (false: the sample was refused).
  bool addOdometry(int stream, const estimation::OdometrySample& sample);
  void addImu(int source, const estimation::ImuSample& sample);
  // One scan (sensor frame, NaN = no return) taken at now_us, placed at the latest estimate's
  // pose; mapped only while its position is Good. Ignored without a mission.
  void addScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor, TimeUs now_us);

  // Phase 1 of a control period.
  const Estimate& estimate(TimeUs now_us);
  // Phase 2 of the same period.
  Command act(TimeUs now_us, const ActInputs& inputs);

  // The latest estimate (before the first estimate(): not valid).
  const estimation::HeroState& state() const;
  controllers::ControllerStatus controllerStatus() const;
  int streamIndex(std::string_view name) const;
  int imuSourceIndex(std::string_view name) const;

  // The two halves: the tree, the mobility stack and the tick figures are the executive's.
  EstimatorStep& estimator();
  const EstimatorStep& estimator() const;
  ExecutiveStep& executive();
  const ExecutiveStep& executive() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::runtime
