#include "executive/domain/domain_nodes.hpp"

#include <stdexcept>

#include "executive/domain/quality_good.hpp"
#include "executive/domain/reinit_attempts_left.hpp"
#include "executive/domain/request_reinit.hpp"
#include "executive/domain/service_actions.hpp"
#include "executive/domain/service_available.hpp"
#include "executive/domain/service_conditions.hpp"
#include "executive/domain/service_lost_for.hpp"
#include "executive/domain/wait_for_quality.hpp"

namespace hero::bt::domain {

void registerDomainNodes(NodeRegistry& registry) {
  registry.add<QualityGood>(
      "QualityGood",
      "SUCCESS while HeRO reports the quality field `field` Good (FAILURE while Bad or not yet "
      "written); reads the root entry quality_<field>.");
  registry.add<ServiceAvailable>(
      "ServiceAvailable",
      "SUCCESS while HeRO's quality vector allows the mobility service `service`, without a break "
      "for at least hold_msec (FAILURE while not, or not yet written); reads the root entries "
      "service_<name> and service_<name>_since_us.");
  registry.add<ServiceLostFor>(
      "ServiceLostFor",
      "SUCCESS once the mobility service `service` has been unavailable without a break for at "
      "least msec (the dead-reckoning window before a landing).");
  registry.add<WaitForQuality>(
      "WaitForQuality",
      "RUNNING until the mobility service `service` has been available without a break for "
      "hold_msec (SUCCESS); FAILURE after timeout_msec (0: never).");
  registry.add<ReinitAttemptsLeft>(
      "ReinitAttemptsLeft",
      "SUCCESS while the counter `used` is below `max` (recovery attempts left), FAILURE once "
      "they are spent.");
}

void registerServiceNodes(NodeRegistry& registry, const ServiceSet& s) {
  if (s.global == nullptr || s.local == nullptr || s.lander == nullptr || s.reinit == nullptr) {
    throw std::invalid_argument(
        "registerServiceNodes: every service (global, local, lander, reinit) must be given");
  }
  registry.addLeafWith<Takeoff>(
      "Takeoff", "Climbs to height_m above ground and holds it (Lander::takeoff); SUCCESS there.",
      s.lander);
  registry.addLeafWith<ExploreGlobal>(
      "ExploreGlobal",
      "Explores frontiers of the map (GlobalNavigator::explore): RUNNING while exploring, SUCCESS "
      "when nothing is left or the budget is spent, FAILURE when no frontier is reachable.",
      s.global);
  registry.addLeafWith<NavigateTo>(
      "NavigateTo", "Flies to the world position (x, y, z) through the map; SUCCESS on arrival.",
      s.global);
  registry.addLeafWith<ReturnHome>(
      "ReturnHome", "Flies back to the mission's start through the map; SUCCESS on arrival.",
      s.global);
  registry.addLeafWith<WallFollow>(
      "WallFollow",
      "Follows the tunnel from the LiDAR at speed_m_s, centred or along one wall (no position "
      "needed): RUNNING while it makes progress, FAILURE at a dead end or without walls.",
      s.local);
  registry.addLeafWith<Hover>("Hover", "Holds zero velocity in place (no position needed).",
                              s.local);
  registry.addLeafWith<AltitudeHold>(
      "AltitudeHold",
      "Holds the height above ground (closed loop on z only), level; RUNNING until halted.",
      s.local);
  registry.addLeafWith<AttitudeLand>(
      "AttitudeLand",
      "Lands on attitude alone: level, thrust ramped down to touchdown; SUCCESS when landed.",
      s.lander);
  registry.addLeafWith<OpenLoopLand>(
      "OpenLoopLand",
      "Lands open loop on a fixed thrust profile (the IMU is bad); SUCCESS when landed.", s.lander);
  registry.addLeafWith<RequestReinit>(
      "RequestReinit",
      "Asks odometry streams to re-initialise ('failed' and/or names) and increments `count`; "
      "SUCCESS.",
      s.reinit);
  registry.addLeafWith<WaitLanded>(
      "WaitLanded",
      "RUNNING until the vehicle is on the floor with the motors off (SUCCESS); FAILURE after "
      "timeout_msec (0: never).",
      static_cast<const mobility::Lander*>(s.lander));
  registry.addLeafWith<Landed>("Landed", "SUCCESS while the vehicle is on the floor, motors off.",
                               static_cast<const mobility::Lander*>(s.lander));
  registry.addLeafWith<ExplorationDone>(
      "ExplorationDone", "SUCCESS once exploration has nothing left or its budget is spent.",
      static_cast<const mobility::GlobalNavigator*>(s.global));
}

}  // namespace hero::bt::domain
