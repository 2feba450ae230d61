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
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "controllers/attitude_estimator.hpp"
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "controllers/controller_params.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/stream_config.hpp"
#include "estimation/time.hpp"
#include "executive/bt/status.hpp"
#include "planners/services/mobility_stack.hpp"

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
namespace hero::bt {
class NodeRegistry;
class Tree;
}  // namespace hero::bt

namespace hero::runtime {

// The mission half of the stack: the tree and the mobility services its actions command.
struct MissionConfig {
  std::string tree_path;  // the mission tree (XML), loaded with the HeRO domain nodes
  double tick_rate_hz = 10.0;
  planners::MobilityStackParams stack;  // its T_body_sensor places the LiDAR scans
};

struct StackConfig {
  estimation::ResiliencyConfig resiliency;
  // Complete: the vehicle model (its gravity also builds the autopilot's aid) and nominal_dt_s.
  controllers::ControllerParams controller;
  std::optional<MissionConfig> mission;  // absent: every setpoint is scripted by the caller
};

// What estimate() returns; valid until the next call into the StackStep.
struct Estimate {
  const estimation::HeroState* state = nullptr;
  // Produced since the previous estimate(), in order (a tree's re-init request of the previous
  // period shows up here, as the logic logged it then).
  std::span<const estimation::ResiliencyEvent> events;
  std::span<const estimation::ReinitRequest> reinit_requests;
};

// What the vehicle side tells act() about itself.
struct ActInputs {
  controllers::ContactHint contact;          // a landing-gear switch, when it has one
  controllers::AutopilotAttitude autopilot;  // the autopilot's own attitude (valid=false: none)
  const controllers::ControlSetpoint* scripted = nullptr;  // set: fly this, not the tree's
};

struct Command {
  controllers::ControlSetpoint setpoint;  // what the controller flew
  controllers::ControlOutput output;      // thrust, torques, motors armed
  // HeRO's attitude (and velocity and specific force when Good) for the autopilot's estimator,
  // present while HeRO vouches for the attitude.
  std::optional<controllers::AttitudeAid> aid;
  bool ticked = false;  // the tree was ticked in this period
};

// HeRO's aid to an autopilot's attitude estimator: present while the attitude is Good.
std::optional<controllers::AttitudeAid> attitudeAidOf(const estimation::HeroState& state,
                                                      double gravity_m_s2);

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

  // The mission half (null / nothing without a mission).
  bool hasMission() const;
  bt::Tree* tree();
  const bt::Tree* tree() const;
  // The registry the tree was built from (for a Groot2 log's node models).
  const bt::NodeRegistry* registry() const;
  planners::MobilityStack* mobility();
  const planners::MobilityStack* mobility() const;
  // The tree's status after its latest tick (Idle before the first).
  bt::NodeStatus treeStatus() const;
  // When the tree finished (SUCCESS or FAILURE) or stopped on a TickError; it is not ticked again.
  std::optional<TimeUs> treeEndUs() const;
  // A TickError stopped the tree, and its message ("" when none).
  bool tickFailed() const;
  const std::string& tickError() const;
  std::uint64_t ticks() const;
  int treeReinitRequests() const;  // the tree's RequestReinit calls that reached the logic

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::runtime
