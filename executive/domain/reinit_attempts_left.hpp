#pragma once
// ReinitAttemptsLeft used="{recoveries}" max="3": SUCCESS while fewer than `max` recovery attempts
// have been used, FAILURE once they are spent. The count lives on the blackboard (RequestReinit
// increments it through its `count` port), so a tree decides what an attempt is and a test can
// read and set it.
#include "executive/bt/tree_node.hpp"

namespace hero::bt::domain {

class ReinitAttemptsLeft final : public ConditionNode {
 public:
  explicit ReinitAttemptsLeft(NodeConfig config);
  static PortList ports();

 protected:
  bool check() override;
  void finishBuild() override;

 private:
  Input<std::int64_t> used_;
  Input<std::int64_t> max_;
};

}  // namespace hero::bt::domain
