#pragma once
// The landing of last resort (the IMU is Bad, nothing is trusted), as a stateful profile the
// executive steps: the controller's OpenLoopLand mode flies a fixed thrust profile from the learned
// hover thrust to the floor and stops the motors (docs/controllers.md); this profile only commands
// it, reads no state, and reports Landed when the controller has finished (its profile's end, or
// a contact hint), Failed when that has not happened within timeout_s (longer than the
// controller's profile: something else is wrong).
//
// Pure: time comes in as now_us, no clock, no allocation. Not thread-safe.
#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"
#include "planners/landing/landing_status.hpp"

namespace hero::planners {

struct OpenLoopLandingParams {
  // The controller's default profile runs 7.0 s plus a 0.5 s spin-down.
  double timeout_s = 20.0;  // > 0
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const OpenLoopLandingParams& p);

class OpenLoopLanding {
 public:
  explicit OpenLoopLanding(OpenLoopLandingParams params = {});

  void start(TimeUs now_us);
  // The state is not read (it is not trusted); it is taken so both profiles step alike. Before
  // start() it starts at now_us.
  controllers::ControlSetpoint step(const estimation::HeroState& state, TimeUs now_us,
                                    const controllers::ControllerStatus& controller);

  LandingStatus status() const { return status_; }
  const char* reason() const { return reason_; }

 private:
  OpenLoopLandingParams params_;
  LandingStatus status_ = LandingStatus::NotStarted;
  const char* reason_ = "";
  TimeUs start_us_ = 0;
};

}  // namespace hero::planners
