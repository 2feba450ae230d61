#pragma once
// The executive's half of the stack's control period: the mission tree with the mobility services
// its actions command (when a mission is given), and the flight controller. It acts on a HeroState
// it is handed — the EstimatorStep's in one process (StackStep), the last one received from the
// bus onboard — and asks for the tree's re-inits through a callback (the estimator in one process,
// a bus message onboard).
//
// act(now, state, inputs), once per control period:
//   1. when a tick is due and the tree has not finished: the tree's clock gets now, the
//      HeroBlackboardWriter writes the state and the OutsideInputsWriter the inputs' battery,
//      armed state and operator command to the blackboard, and the tree is ticked once (its
//      actions start and stop commands on the mobility stack and may ask for re-inits);
//   2. the setpoint: the caller's scripted one when given (the tree is not ticked), else the
//      mobility stack's step with the controller's status of its previous update, else Idle;
//   3. HeRO's aid for the autopilot's attitude estimator, while HeRO's attitude is Good;
//   4. the flight controller's update.
// Ticks are due every 1 / tick_rate_hz counted from t = 0. A tree that ends (SUCCESS, FAILURE or a
// TickError) is not ticked again; the mobility stack keeps stepping its last command.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "controllers/attitude_estimator.hpp"
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "controllers/controller_params.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"
#include "executive/bt/status.hpp"
#include "executive/domain/outside_inputs.hpp"
#include "mobility_services/service_interfaces.hpp"
#include "planners/services/mobility_stack.hpp"

namespace pcl {
template <typename PointT>
class PointCloud;
}
namespace hero::estimation {
struct LidarPoint;
}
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

struct ExecutiveConfig {
  // Complete: the vehicle model (its gravity also builds the autopilot's aid) and nominal_dt_s.
  controllers::ControllerParams controller;
  std::optional<MissionConfig> mission;  // absent: every setpoint is scripted by the caller
};

// What the vehicle side tells act() about itself.
struct ActInputs {
  controllers::ContactHint contact;          // a landing-gear switch, when it has one
  controllers::AutopilotAttitude autopilot;  // the autopilot's own attitude (valid=false: none)
  const controllers::ControlSetpoint* scripted = nullptr;  // set: fly this, not the tree's
  // Battery, armed state and the operator's command, written to the tree's blackboard before each
  // tick (executive/domain/outside_inputs.hpp).
  bt::domain::OutsideInputs outside;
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

// Where the tree's RequestReinit goes, with the tick's time: returns how many streams were asked;
// throws std::invalid_argument for a name no stream has (the node turns it into a TickError).
using ReinitTarget = std::function<int(const mobility::ReinitSelection&, TimeUs now_us)>;

class ExecutiveStep {
 public:
  // `reinit` is needed with a mission only. Throws std::invalid_argument when a component refuses
  // its configuration, and the tree loader's bt::LoadFailure when the mission tree does not load.
  ExecutiveStep(const ExecutiveConfig& config, ReinitTarget reinit);
  ~ExecutiveStep();
  ExecutiveStep(const ExecutiveStep&) = delete;
  ExecutiveStep& operator=(const ExecutiveStep&) = delete;

  // One scan (sensor frame, NaN = no return) taken at now_us, placed at `state`'s pose (HeRO's
  // latest); mapped only while its position is Good. Ignored without a mission.
  void addScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
               const estimation::HeroState& state, TimeUs now_us);
  Command act(TimeUs now_us, const estimation::HeroState& state, const ActInputs& inputs);

  controllers::ControllerStatus controllerStatus() const;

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
  // When the tree finished (SUCCESS or FAILURE) or stopped on a TickError.
  std::optional<TimeUs> treeEndUs() const;
  // A TickError stopped the tree, and its message ("" when none).
  bool tickFailed() const;
  const std::string& tickError() const;
  std::uint64_t ticks() const;
  int treeReinitRequests() const;  // the tree's RequestReinit calls that reached the target

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hero::runtime
