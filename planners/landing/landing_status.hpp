#pragma once
// What a landing profile reports to the executive that steps it.
#include <cstdint>

#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"

namespace hero::planners {

enum class LandingStatus : std::uint8_t {
  NotStarted = 0,
  Landing = 1,  // flying the profile
  Landed = 2,   // the controller finished the landing: on the floor, motors off
  Failed = 3,   // the profile cannot go on (see the profile's reason()): the executive must act
};
const char* toString(LandingStatus status);

// The controller finished a landing it flew in `mode` (its touchdown detection, or the contact
// hint, then the spin-down): the one test of "landed" both profiles share.
inline bool landedIn(const controllers::ControllerStatus& s, controllers::ControlMode mode) {
  return s.landed && s.active == mode && !s.motors_armed;
}

}  // namespace hero::planners
