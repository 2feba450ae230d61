#pragma once
// The mobility services a mission tree's actions command
// (mobility_services/service_interfaces.hpp): the real planners and controllers onboard and in the
// simulator, scripted fakes in tick-level tests. Every pointer must be set and must outlive the
// trees built with it.
#include "mobility_services/service_interfaces.hpp"

namespace hero::bt::domain {

struct ServiceSet {
  mobility::GlobalNavigator* global = nullptr;
  mobility::LocalBehavior* local = nullptr;
  mobility::Lander* lander = nullptr;
  mobility::ReinitRequester* reinit = nullptr;
};

}  // namespace hero::bt::domain
