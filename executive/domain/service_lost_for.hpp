#pragma once
// ServiceLostFor service="Global" msec="3000": SUCCESS once the mobility service has been
// unavailable without a break for at least msec; FAILURE while it is available, lost for less, or
// not yet written. The mission tree lands when Global has been lost for 3 s (the seed paper's dead
// reckoning window): the time counts from the loss itself, whatever the tree flew meanwhile.
#include "executive/bt/tree_node.hpp"
#include "executive/domain/service_watch.hpp"

namespace hero::bt::domain {

class ServiceLostFor final : public ConditionNode {
 public:
  explicit ServiceLostFor(NodeConfig config);
  static PortList ports();

 protected:
  bool check() override;
  void finishBuild() override;

 private:
  ServiceWatch watch_;
  Input<std::int64_t> msec_;
};

}  // namespace hero::bt::domain
