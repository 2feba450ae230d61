#pragma once
// Mobility services whose behaviour a tick-level test writes on the tree's root blackboard, so a
// mission tree built for the real services runs unchanged in `hero-tree test` scenarios
// (docs/bt_testing.md, "Scripted services"). Real nodes call them; only the services are fake.
//
// What a scenario sets (root entries; unset means the default):
//   svc_<command>          String  'running' (default), 'success' or 'failure': what the current
//                                  command of that name reports. <command> is one of takeoff,
//                                  explore, navigate_to, return_home, wall_follow, hover,
//                                  altitude_hold, attitude_land, open_loop_land.
//   svc_landed             Bool    Lander::landed() (default false); a landing command left at
//                                  'running' succeeds once it is true.
//   svc_exploration_done   Bool    GlobalNavigator::explorationDone() (default false).
//   svc_failed_streams     Int     how many streams a 'failed' re-init request reaches (default 0).
// What the services write, for expectations:
//   svc_global_command, svc_local_command, svc_lander_command  String  the command each service
//                                  runs now ('' when idle or stopped)
//   svc_reinit_requests    Int     RequestReinit calls so far
//   svc_reinit_streams     Int     streams asked so far (failed ones plus names)
// A result that is not one of the three words is a TickError naming the entry.
#include <memory>

#include "executive/bt/blackboard.hpp"
#include "executive/bt/xml/loader.hpp"
#include "executive/domain/service_set.hpp"

namespace hero::bt::domain {

class ScriptedServices {
 public:
  ScriptedServices();
  ~ScriptedServices();
  ScriptedServices(const ScriptedServices&) = delete;
  ScriptedServices& operator=(const ScriptedServices&) = delete;

  // Declares every svc_ entry with its type in options.root_entries (std::invalid_argument when
  // one is declared with another type).
  static void declareEntries(LoadOptions& options);
  // Binds to the root blackboard above `bb` and forgets every command: call once per loaded tree,
  // before its first tick. Throws TypeConflict when the tree uses an svc_ key with another type.
  void bind(Blackboard& bb);
  // The services, for registerServiceNodes. They live as long as this object and answer only
  // once bound.
  ServiceSet services();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hero::bt::domain
