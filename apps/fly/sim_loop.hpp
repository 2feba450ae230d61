#pragma once
// The simulated vehicle and its world, stepped 1 ms at a time in lockstep with the autonomy stack
// (runtime::StackStep): the shared core of `hero fly` (scripted setpoints) and `hero explore` (the
// mission tree on the mobility services). The mine, the quadrotor, the IMUs, the scripted
// environment and the emulated odometry streams feed the stack's real resiliency logic; the flight
// controller closes its loops on the HeroState it outputs (never on the truth).
//
// Per step: vehicle, environment, the LiDAR at its rate when enabled (from the true pose, under the
// environment's dust; the scan goes to the stack at HeRO's pose, then to the client), the emulated
// streams (each at its own rate and latency), the IMUs at their rate; every controller period the
// stack's estimate() is taken (its events are logged and its re-init requests go to the streams),
// the client may script the setpoint, the stack's act() gives thrust and torques, which are held
// until the next period, and the autopilot's own estimator takes HeRO's aid; rows are offered to
// the client at the mission's csv rate.
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/fly/fly_mission.hpp"
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "estimation/hero_state.hpp"
#include "runtime/stack_step.hpp"
#include "sim/sensors/lidar_model.hpp"
#include "sim/vehicle/quadrotor.hpp"
#include "sim/world/mine_world.hpp"

namespace pcl {
template <typename PointT>
class PointCloud;
}
namespace hero::estimation {
struct LidarPoint;
struct OdometrySample;
struct ImuSample;
struct ResiliencyEvent;
struct ReinitRequest;
}  // namespace hero::estimation

namespace hero::fly {

// What the simulation asks of the program that flies the vehicle.
class SimClient {
 public:
  virtual ~SimClient() = default;
  // Every controller period, after the stack's estimate(): the setpoint to fly, or none to let the
  // stack's tree and mobility services decide. `hero` is the estimate at now; the controller's
  // status is that of its previous update.
  virtual std::optional<controllers::ControlSetpoint> setpoint(
      const estimation::HeroState& hero) = 0;
  // Every LiDAR scan (sensor frame, NaN = no return, at the loop's now), when the loop scans.
  virtual void onScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor) {
    static_cast<void>(cloud_sensor);
  }
  // At the mission's csv rate, after the step's control.
  virtual void record() {}
  // What went to and came from the resiliency logic, as it happened (for a run log): each sample
  // of emulated stream `stream` (the configuration's index), each IMU reading, each event and
  // re-init request of the logic.
  virtual void onOdometry(int stream, const estimation::OdometrySample& sample) {
    static_cast<void>(stream);
    static_cast<void>(sample);
  }
  virtual void onImu(const estimation::ImuSample& sample) { static_cast<void>(sample); }
  virtual void onEvent(const estimation::ResiliencyEvent& event) { static_cast<void>(event); }
  virtual void onReinitRequest(const estimation::ReinitRequest& request) {
    static_cast<void>(request);
  }
};

class SimLoop {
 public:
  static constexpr TimeUs kStepUs = 1000;  // the vehicle's integration period

  // The world and the stack (built from stackConfigOf(mission), a mission half added or not) must
  // outlive the loop. with_lidar: scan the simulated LiDAR at its rate. Throws MissionError when
  // the start is not free space or a component refuses its configuration.
  SimLoop(const FlyMission& mission, const sim::MineWorld& world, bool with_lidar,
          runtime::StackStep& stack);
  ~SimLoop();
  SimLoop(const SimLoop&) = delete;
  SimLoop& operator=(const SimLoop&) = delete;

  // One step; nothing after a crash.
  void step(SimClient& client);

  TimeUs now() const;
  bool crashed() const;
  // max_duration_s of the mission has been simulated.
  bool timeUp() const;
  TimeUs maxUs() const;
  TimeUs controlPeriodUs() const;

  const sim::MineWorld& world() const;
  const sim::QuadrotorState& truth() const;
  const estimation::HeroState& estimate() const;
  controllers::ControllerStatus controllerStatus() const;
  // The LiDAR (null without it) and the latest scan as a cloud (sensor frame).
  const sim::LidarModel* lidar() const;

  // The truth in the mission frame (the vehicle's body frame where it rested at the start).
  Eigen::Vector3d missionPosition() const;
  Eigen::Vector3d missionVelocity() const;
  double missionYaw() const;
  double heightAboveFloor() const;
  // The mission frame's pose in the world.
  Eigen::Vector3d missionOrigin() const;
  Eigen::Matrix3d missionRotation() const;
  double dustHere() const;
  // The battery's state of charge, 0..1 (NaN without a `battery:` model).
  double batteryFraction() const;

  // Largest distance between the estimate and the truth (mission frame) while HeRO called the
  // position Good.
  double maxPositionErrorM() const;
  // Every resiliency event so far: "t_s,kind,stream,from,to,\"reason\"" (events.csv rows).
  const std::vector<std::string>& eventLog() const;
  int switches() const;
  int reinitRequests() const;
  int events() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The controller's model of the simulated vehicle (mass, inertia, thrust and torque limits).
controllers::VehicleModel vehicleModelOf(const sim::QuadrotorParams& p);
// The stack that flies the mission's vehicle: its resiliency logic and flight controller (no
// mission half).
runtime::StackConfig stackConfigOf(const FlyMission& mission);

}  // namespace hero::fly
