#pragma once
// The onboard boundary's messages (lcmtypes/README.md, "The onboard boundary") to and from the
// stack's own types: what the onboard processes publish and what they hand the StackStep halves.
// Pure functions. A message that comes in is checked at the boundary (ARCHITECTURE.md rule 4):
// a non-finite number, a quaternion far from unit norm or an array whose size disagrees with its
// count is std::invalid_argument naming the message and field, and the caller drops the message.
#include <hero_lcm/attitude_aid_t.hpp>
#include <hero_lcm/lidar_scan_t.hpp>
#include <hero_lcm/tree_reinit_t.hpp>
#include <hero_lcm/vehicle_command_t.hpp>
#include <hero_lcm/vehicle_status_t.hpp>

#include <Eigen/Geometry>

#include <limits>

#include "controllers/attitude_estimator.hpp"
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "estimation/time.hpp"
#include "mobility_services/service_interfaces.hpp"
#include "runtime/executive_step.hpp"

namespace pcl {
template <typename PointT>
class PointCloud;
}
namespace hero::estimation {
struct LidarPoint;
}

namespace hero::runtime {

// What the vehicle says about itself (vehicle_status_t).
struct VehicleStatus {
  TimeUs stamp_us = 0;
  bool armed = false;
  controllers::ContactHint contact;
  double battery_fraction = std::numeric_limits<double>::quiet_NaN();
  controllers::AutopilotAttitude autopilot;
};

// What the vehicle is told to fly (vehicle_command_t): the controller's output and its mode.
struct VehicleCommand {
  TimeUs stamp_us = 0;
  controllers::ControlMode mode = controllers::ControlMode::Idle;
  controllers::ControlOutput output;
};

hero_lcm::vehicle_command_t toMessage(const VehicleCommand& command);
VehicleCommand fromMessage(const hero_lcm::vehicle_command_t& msg);

hero_lcm::vehicle_status_t toMessage(const VehicleStatus& status);
VehicleStatus fromMessage(const hero_lcm::vehicle_status_t& msg);

hero_lcm::attitude_aid_t toMessage(const controllers::AttitudeAid& aid, TimeUs stamp_us);
controllers::AttitudeAid fromMessage(const hero_lcm::attitude_aid_t& msg);

hero_lcm::tree_reinit_t toMessage(const mobility::ReinitSelection& selection, TimeUs stamp_us);
mobility::ReinitSelection fromMessage(const hero_lcm::tree_reinit_t& msg);

// A scan's grid checked (counts, sizes, finite angles and pose) and its body-to-sensor pose.
Eigen::Isometry3d checkedBodyToSensor(const hero_lcm::lidar_scan_t& scan);
// The scan as the LiDAR driver's organised cloud in the sensor frame (width = columns, height =
// rings, NaN x y z for no return, ring set), like sim::toPointCloud; `out` is reused. Throws as
// checkedBodyToSensor.
void toCloud(const hero_lcm::lidar_scan_t& scan, pcl::PointCloud<estimation::LidarPoint>& out);

}  // namespace hero::runtime
