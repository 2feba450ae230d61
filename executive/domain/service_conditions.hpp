#pragma once
// What a tree asks of the services' state: Landed and ExplorationDone (conditions), and
// WaitLanded (an action that waits for the touchdown).
//
//   Landed            SUCCESS while Lander::landed()
//   ExplorationDone   SUCCESS once GlobalNavigator::explorationDone()
//   WaitLanded [timeout_msec]   RUNNING until landed (SUCCESS); FAILURE after timeout_msec
//                               (0: no limit, the default)
#include "executive/bt/tree_node.hpp"
#include "executive/domain/wait_limit.hpp"
#include "mobility_services/service_interfaces.hpp"

namespace hero::bt::domain {

class Landed final : public ConditionNode {
 public:
  Landed(NodeConfig config, const mobility::Lander* lander)
      : ConditionNode(std::move(config)), lander_(lander) {}
  static PortList ports() { return {}; }

 protected:
  bool check() override { return lander_->landed(); }

 private:
  const mobility::Lander* lander_;
};

class ExplorationDone final : public ConditionNode {
 public:
  ExplorationDone(NodeConfig config, const mobility::GlobalNavigator* global)
      : ConditionNode(std::move(config)), global_(global) {}
  static PortList ports() { return {}; }

 protected:
  bool check() override { return global_->explorationDone(); }

 private:
  const mobility::GlobalNavigator* global_;
};

class WaitLanded final : public StatefulActionNode {
 public:
  WaitLanded(NodeConfig config, const mobility::Lander* lander);
  static PortList ports();

 protected:
  void finishBuild() override;
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  NodeStatus decide() const;

  const mobility::Lander* lander_;
  Input<std::int64_t> timeout_msec_;
  WaitLimit limit_;
};

}  // namespace hero::bt::domain
