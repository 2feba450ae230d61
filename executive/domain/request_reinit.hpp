#pragma once
// RequestReinit streams="failed" [count="{recoveries}"]: asks odometry streams to re-initialise
// through the ReinitRequester and succeeds (also when no stream needed it). `streams` is "failed"
// (every stream not Healthy), a comma-separated list of configured stream names, or both
// ("failed,lio"). When `count` is bound, it is incremented by one per request (an unset entry
// counts from 0), which ReinitAttemptsLeft reads. A literal `streams` is parsed at load time; one
// read from the blackboard is parsed at each request (a rare action, so its allocation is fine).
// A name no stream has is a TickError naming the node.
#include <string>

#include "executive/bt/tree_node.hpp"
#include "mobility_services/service_interfaces.hpp"

namespace hero::bt::domain {

class RequestReinit final : public SyncActionNode {
 public:
  RequestReinit(NodeConfig config, mobility::ReinitRequester* requester);
  static PortList ports();

 protected:
  NodeStatus onTick() override;
  void finishBuild() override;

 private:
  mobility::ReinitRequester* requester_;
  Input<std::string> streams_;
  Input<std::int64_t> count_in_;
  Output<std::int64_t> count_out_;
  mobility::ReinitSelection literal_;  // parsed at load when `streams` is a literal
};

// "failed,lio" -> {failed = true, names = {"lio"}}; spaces around names are ignored. Throws
// std::invalid_argument for an empty list or an empty name.
mobility::ReinitSelection parseReinitSelection(const std::string& text);

}  // namespace hero::bt::domain
