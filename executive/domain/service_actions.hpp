#pragma once
// The actions that command a mobility service: each starts one command when it begins, reports
// the command's status every tick (Running -> RUNNING, Succeeded -> SUCCESS, Failed -> FAILURE;
// a command stopped or replaced by someone else -> FAILURE), and stops it when halted, so a halted
// navigation leaves the vehicle holding safely (service_interfaces.hpp). A tick of a running
// command is one virtual call; nothing is allocated.
//
//   Takeoff height_m      Lander::takeoff          ExploreGlobal   GlobalNavigator::explore
//   NavigateTo x y z      GlobalNavigator::navigateTo   ReturnHome  GlobalNavigator::returnHome
//   WallFollow speed_m_s side   LocalBehavior::wallFollow   Hover   LocalBehavior::hover
//   AltitudeHold height_m (0: current)   LocalBehavior::altitudeHold
//   AttitudeLand  Lander::attitudeLand     OpenLoopLand   Lander::openLoopLand
#include "executive/bt/tree_node.hpp"
#include "executive/domain/service_set.hpp"

namespace hero::bt::domain {

class ServiceCommandNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

 protected:
  virtual mobility::CommandId startCommand() = 0;
  virtual mobility::CommandStatus commandStatus(mobility::CommandId id) const = 0;
  virtual void stopCommand(mobility::CommandId id) = 0;

 private:
  NodeStatus onStart() final;
  NodeStatus onRunning() final;
  void onHalted() final;
  NodeStatus report() const;

  mobility::CommandId id_ = 0;
};

// A command of one service interface.
template <typename Service>
class CommandOf : public ServiceCommandNode {
 public:
  CommandOf(NodeConfig config, Service* service)
      : ServiceCommandNode(std::move(config)), service_(service) {}

 protected:
  mobility::CommandStatus commandStatus(mobility::CommandId id) const override {
    return service_->status(id);
  }
  void stopCommand(mobility::CommandId id) override { service_->stop(id); }
  Service& service() const { return *service_; }

 private:
  Service* service_;
};

class Takeoff final : public CommandOf<mobility::Lander> {
 public:
  Takeoff(NodeConfig config, mobility::Lander* lander);
  static PortList ports();

 protected:
  void finishBuild() override;
  mobility::CommandId startCommand() override;

 private:
  Input<double> height_m_;
};

class ExploreGlobal final : public CommandOf<mobility::GlobalNavigator> {
 public:
  using CommandOf::CommandOf;
  static PortList ports() { return {}; }

 protected:
  mobility::CommandId startCommand() override { return service().explore(); }
};

class NavigateTo final : public CommandOf<mobility::GlobalNavigator> {
 public:
  NavigateTo(NodeConfig config, mobility::GlobalNavigator* global);
  static PortList ports();

 protected:
  void finishBuild() override;
  mobility::CommandId startCommand() override;

 private:
  Input<double> x_, y_, z_;
};

class ReturnHome final : public CommandOf<mobility::GlobalNavigator> {
 public:
  using CommandOf::CommandOf;
  static PortList ports() { return {}; }

 protected:
  mobility::CommandId startCommand() override { return service().returnHome(); }
};

class WallFollow final : public CommandOf<mobility::LocalBehavior> {
 public:
  WallFollow(NodeConfig config, mobility::LocalBehavior* local);
  static PortList ports();

 protected:
  void finishBuild() override;
  mobility::CommandId startCommand() override;

 private:
  Input<double> speed_m_s_;
  mobility::WallSide side_;
};

class Hover final : public CommandOf<mobility::LocalBehavior> {
 public:
  using CommandOf::CommandOf;
  static PortList ports() { return {}; }

 protected:
  mobility::CommandId startCommand() override { return service().hover(); }
};

class AltitudeHold final : public CommandOf<mobility::LocalBehavior> {
 public:
  AltitudeHold(NodeConfig config, mobility::LocalBehavior* local);
  static PortList ports();

 protected:
  void finishBuild() override;
  mobility::CommandId startCommand() override;

 private:
  Input<double> height_m_;
};

class AttitudeLand final : public CommandOf<mobility::Lander> {
 public:
  using CommandOf::CommandOf;
  static PortList ports() { return {}; }

 protected:
  mobility::CommandId startCommand() override { return service().attitudeLand(); }
};

class OpenLoopLand final : public CommandOf<mobility::Lander> {
 public:
  using CommandOf::CommandOf;
  static PortList ports() { return {}; }

 protected:
  mobility::CommandId startCommand() override { return service().openLoopLand(); }
};

}  // namespace hero::bt::domain
