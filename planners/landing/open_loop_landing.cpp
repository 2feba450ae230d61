#include "planners/landing/open_loop_landing.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hero::planners {

void validate(const OpenLoopLandingParams& p) {
  if (!std::isfinite(p.timeout_s) || p.timeout_s <= 0.0) {
    throw std::invalid_argument("OpenLoopLandingParams.timeout_s must be finite and > 0, got " +
                                std::to_string(p.timeout_s));
  }
}

OpenLoopLanding::OpenLoopLanding(OpenLoopLandingParams params) : params_(params) {
  validate(params_);
}

void OpenLoopLanding::start(TimeUs now_us) {
  status_ = LandingStatus::Landing;
  reason_ = "";
  start_us_ = now_us;
}

controllers::ControlSetpoint OpenLoopLanding::step(
    const estimation::HeroState& /*state*/, TimeUs now_us,
    const controllers::ControllerStatus& controller) {
  if (status_ == LandingStatus::NotStarted) start(now_us);
  if (status_ == LandingStatus::Landing) {
    if (landedIn(controller, controllers::ControlMode::OpenLoopLand)) {
      status_ = LandingStatus::Landed;
    } else if (now_us > start_us_ &&
               static_cast<double>(now_us - start_us_) * 1e-6 >= params_.timeout_s) {
      status_ = LandingStatus::Failed;
      reason_ = "the controller's open-loop profile did not finish within timeout_s";
    }
  }
  controllers::ControlSetpoint sp;
  sp.mode = controllers::ControlMode::OpenLoopLand;
  return sp;
}

}  // namespace hero::planners
