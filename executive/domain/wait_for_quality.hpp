#pragma once
// WaitForQuality service="Global" hold_msec="5000" [timeout_msec="60000"]: RUNNING until the
// mobility service has been available without a break for hold_msec (then SUCCESS); FAILURE when
// timeout_msec (0: none, the default) passes first. Time counts from the service's own
// availability change, so a service that has long been available succeeds on the first tick.
// Used after a landing: the streams re-initialise and the vehicle takes off only once the
// estimate has held Global quality for a while.
#include "executive/bt/tree_node.hpp"
#include "executive/domain/service_watch.hpp"
#include "executive/domain/wait_limit.hpp"

namespace hero::bt::domain {

class WaitForQuality final : public StatefulActionNode {
 public:
  explicit WaitForQuality(NodeConfig config);
  static PortList ports();

 protected:
  void finishBuild() override;
  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  NodeStatus decide();

  ServiceWatch watch_;
  Input<std::int64_t> hold_msec_;
  Input<std::int64_t> timeout_msec_;
  WaitLimit limit_;
};

}  // namespace hero::bt::domain
