#pragma once
// How the executive hands HeRO's output to a tree: built once per tree (after loading), it binds
// every HeRO entry of the tree's root blackboard (hero_entries.hpp) and then writes them on each
// tick through those pointers: no lookup, no string work, no allocation. The available services
// come from mobility_services' table (availableServices()), so the tree and the rest of the stack
// agree on what the quality vector allows. The writer keeps no state of its own: when a service's
// availability changes, the change time goes to the entry `service_<name>_since_us`, so a writer
// built anew each tick behaves exactly like one kept for the tree's life.
//
// Not thread-safe: write between ticks, from the thread that ticks the tree.
#include <array>

#include "estimation/hero_state.hpp"
#include "estimation/quality_vector.hpp"
#include "estimation/time.hpp"
#include "executive/bt/blackboard.hpp"
#include "executive/domain/hero_entries.hpp"
#include "mobility_services/mobility_service.hpp"

namespace hero::bt::domain {

class HeroBlackboardWriter {
 public:
  // `bb`: the tree's root blackboard (or any blackboard below it). Throws TypeConflict when the
  // tree uses one of the HeRO keys with another type. The blackboard must outlive the writer.
  explicit HeroBlackboardWriter(Blackboard& bb);

  // The quality entries, the services they allow and the best of them, at now_us (the executive's
  // clock, the one the tree's nodes read): a service whose availability differs from the last
  // write (or that was never written) gets since_us = now_us.
  void write(const estimation::QualityVector& quality, TimeUs now_us);
  // All of the above from state.quality, plus hero_valid, hero_stamp_us, hero_selected_stream.
  void write(const estimation::HeroState& state, TimeUs now_us);

 private:
  std::array<Entry*, kQualityFieldCount> quality_{};
  std::array<Entry*, mobility::kMobilityServiceCount> service_{};
  std::array<Entry*, mobility::kMobilityServiceCount> since_{};
  Entry* best_service_ = nullptr;
  Entry* valid_ = nullptr;
  Entry* stamp_us_ = nullptr;
  Entry* selected_stream_ = nullptr;
};

}  // namespace hero::bt::domain
