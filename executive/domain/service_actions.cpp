#include "executive/domain/service_actions.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "executive/bt/nodes/port_value.hpp"
#include "executive/domain/choice_port.hpp"

namespace hero::bt::domain {

namespace {

using mobility::CommandStatus;

// A height above ground a vehicle in a mine can be asked for.
constexpr detail::DoubleRule kHeightRule{[](double h) { return h > 0.0 && h <= 100.0; },
                                         "a height above 0 and at most 100 m"};
constexpr detail::DoubleRule kHoldHeightRule{[](double h) { return h >= 0.0 && h <= 100.0; },
                                             "a height from 0 (the current one) to 100 m"};
constexpr detail::DoubleRule kSpeedRule{[](double v) { return v > 0.0 && v <= 20.0; },
                                        "a speed above 0 and at most 20 m/s"};
constexpr detail::DoubleRule kCoordinateRule{[](double) { return true; },
                                             "a finite coordinate in metres"};

}  // namespace

NodeStatus ServiceCommandNode::onStart() {
  id_ = startCommand();
  return report();
}

NodeStatus ServiceCommandNode::onRunning() {
  return report();
}

void ServiceCommandNode::onHalted() {
  stopCommand(id_);
}

NodeStatus ServiceCommandNode::report() const {
  switch (commandStatus(id_)) {
    case CommandStatus::Running:
      return NodeStatus::Running;
    case CommandStatus::Succeeded:
      return NodeStatus::Success;
    case CommandStatus::Failed:
    case CommandStatus::Idle:  // stopped or replaced by another node: this command is over
      return NodeStatus::Failure;
  }
  return NodeStatus::Failure;
}

Takeoff::Takeoff(NodeConfig config, mobility::Lander* lander)
    : CommandOf(std::move(config), lander), height_m_(input<double>("height_m")) {}

PortList Takeoff::ports() {
  return {InputPort<double>("height_m", "height above ground to climb to and hold (m)", "1.5")};
}

void Takeoff::finishBuild() {
  detail::checkLiteral(height_m_, *this, "height_m", kHeightRule);
}

mobility::CommandId Takeoff::startCommand() {
  return service().takeoff(detail::checked(height_m_, *this, "height_m", kHeightRule));
}

NavigateTo::NavigateTo(NodeConfig config, mobility::GlobalNavigator* global)
    : CommandOf(std::move(config), global),
      x_(input<double>("x")),
      y_(input<double>("y")),
      z_(input<double>("z")) {}

PortList NavigateTo::ports() {
  return {InputPort<double>("x", "goal, world x (m)"), InputPort<double>("y", "goal, world y (m)"),
          InputPort<double>("z", "goal, world z (m)")};
}

void NavigateTo::finishBuild() {
  detail::checkLiteral(x_, *this, "x", kCoordinateRule);
  detail::checkLiteral(y_, *this, "y", kCoordinateRule);
  detail::checkLiteral(z_, *this, "z", kCoordinateRule);
}

mobility::CommandId NavigateTo::startCommand() {
  return service().navigateTo({detail::checked(x_, *this, "x", kCoordinateRule),
                               detail::checked(y_, *this, "y", kCoordinateRule),
                               detail::checked(z_, *this, "z", kCoordinateRule)});
}

WallFollow::WallFollow(NodeConfig config, mobility::LocalBehavior* local)
    : CommandOf(std::move(config), local),
      speed_m_s_(input<double>("speed_m_s")),
      side_(static_cast<mobility::WallSide>(
          choiceIndex(binding("side"), "side", mobility::kWallSideNames))) {}

PortList WallFollow::ports() {
  return {InputPort<double>("speed_m_s", "forward speed along the tunnel (m/s)", "0.5"),
          InputPort<std::string>("side",
                                 "centre the vehicle in the tunnel or keep to one wall: " +
                                     choiceList(mobility::kWallSideNames),
                                 "centre")};
}

void WallFollow::finishBuild() {
  detail::checkLiteral(speed_m_s_, *this, "speed_m_s", kSpeedRule);
}

mobility::CommandId WallFollow::startCommand() {
  return service().wallFollow(detail::checked(speed_m_s_, *this, "speed_m_s", kSpeedRule), side_);
}

AltitudeHold::AltitudeHold(NodeConfig config, mobility::LocalBehavior* local)
    : CommandOf(std::move(config), local), height_m_(input<double>("height_m")) {}

PortList AltitudeHold::ports() {
  return {InputPort<double>(
      "height_m", "height above ground to hold (m); 0: the height when the hold starts", "0")};
}

void AltitudeHold::finishBuild() {
  detail::checkLiteral(height_m_, *this, "height_m", kHoldHeightRule);
}

mobility::CommandId AltitudeHold::startCommand() {
  const double h = detail::checked(height_m_, *this, "height_m", kHoldHeightRule);
  return service().altitudeHold(h > 0.0 ? h : std::numeric_limits<double>::quiet_NaN());
}

}  // namespace hero::bt::domain
