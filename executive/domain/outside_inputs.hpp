#pragma once
// What reaches a tree from outside the stack: the vehicle's battery and armed state (from its
// autopilot; in lockstep from the simulator) and an operator's command. The executive writes them
// to root blackboard entries before every tick, beside HeRO's (hero_entries.hpp), so a tree can
// say "return home below 30 %" or "land when the operator aborts":
//
//   battery_fraction  Double  state of charge 0..1; NaN while unknown (every comparison is false)
//   vehicle_armed     Bool    the vehicle's motors run
//   operator_command  Int     the latest OperatorCommand (OperatorNone ... OperatorResume)
//   operator_command_us Int   when it was given, µs on the executive's clock (0: never)
//
// The command's names are registered for scripts by registerHeroEnums(), so a tree compares
// `operator_command == OperatorReturnHome`. A command stays until the next one; a tree that acts
// on it once keeps its own flag (or compares operator_command_us with what it saw last).
#include <cstdint>
#include <limits>
#include <string_view>

#include "estimation/time.hpp"
#include "executive/bt/blackboard.hpp"

namespace hero::bt::domain {

// The values of operator_command_t.COMMAND_* on the bus.
enum class OperatorCommand : std::uint8_t { None = 0, Abort = 1, ReturnHome = 2, Resume = 3 };
inline constexpr std::size_t kOperatorCommandCount = 4;
// "OperatorNone", "OperatorAbort", "OperatorReturnHome", "OperatorResume".
std::string_view toString(OperatorCommand command);

struct OutsideInputs {
  double battery_fraction = std::numeric_limits<double>::quiet_NaN();
  bool vehicle_armed = false;
  OperatorCommand operator_command = OperatorCommand::None;
  TimeUs operator_command_us = 0;
};

inline constexpr std::string_view kBatteryFractionKey = "battery_fraction";
inline constexpr std::string_view kVehicleArmedKey = "vehicle_armed";
inline constexpr std::string_view kOperatorCommandKey = "operator_command";
inline constexpr std::string_view kOperatorCommandUsKey = "operator_command_us";

// Binds the entries on the root blackboard above `bb` at construction (TypeConflict when the tree
// uses one with another type) and writes them without lookups or allocation.
class OutsideInputsWriter {
 public:
  explicit OutsideInputsWriter(Blackboard& bb);
  void write(const OutsideInputs& inputs);

 private:
  Entry* battery_ = nullptr;
  Entry* armed_ = nullptr;
  Entry* command_ = nullptr;
  Entry* command_us_ = nullptr;
};

}  // namespace hero::bt::domain
