#pragma once
// ServiceAvailable service="Global|Local|ZHold|Attitude|OpenLoopLand" [hold_msec="N"]: SUCCESS
// while the quality vector HeRO reports allows that mobility service (mobility_services' table) and
// has allowed it continuously for at least hold_msec (default 0); FAILURE otherwise, and before the
// executive has written it. The hold keeps a tree from switching back and forth when a quality
// field flaps at its threshold: a service lost for one tick must prove itself again before a
// branch that needs it is re-entered. The service picks the root entries at load time; a tick
// reads two entries and the clock.
#include "executive/bt/tree_node.hpp"
#include "executive/domain/service_watch.hpp"

namespace hero::bt::domain {

class ServiceAvailable final : public ConditionNode {
 public:
  explicit ServiceAvailable(NodeConfig config);
  static PortList ports();

 protected:
  bool check() override;
  void finishBuild() override;

 private:
  ServiceWatch watch_;
  Input<std::int64_t> hold_msec_;
};

}  // namespace hero::bt::domain
