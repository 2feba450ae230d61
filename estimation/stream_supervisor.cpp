#include "estimation/stream_supervisor.hpp"

#include <cmath>

namespace hero::estimation {

StreamSupervisor::StreamSupervisor(const StreamConfig& config) : cfg_(config) {}

void StreamSupervisor::transition(TimeUs now_us, StreamState to, const std::string& reason,
                                  EventLog& log) {
  log.add(ResiliencyEvent{now_us, EventKind::Transition, cfg_.name, status_.state, to, reason});
  status_.state = to;
}

void StreamSupervisor::enterFailed(TimeUs now_us, const std::string& reason, EventLog& log) {
  transition(now_us, StreamState::Failed, reason, log);
  if (status_.reinit_attempts >= cfg_.reinit.max_attempts) {
    if (!status_.gave_up) {
      status_.gave_up = true;
      log.add(ResiliencyEvent{
          now_us, EventKind::GaveUp, cfg_.name, StreamState::Failed, StreamState::Failed,
          std::to_string(status_.reinit_attempts) + " re-init attempts spent; no more requests"});
    }
    return;
  }
  const double wait_s =
      cfg_.reinit.backoff_s *
      std::pow(cfg_.reinit.backoff_factor, static_cast<double>(status_.reinit_attempts));
  next_request_us_ = now_us + fromSeconds(wait_s);
}

void StreamSupervisor::fail(TimeUs now_us, const CheckResult& why, EventLog& log) {
  if (!acceptsChecks()) return;
  const std::string text = describe(why);
  log.add(ResiliencyEvent{now_us, EventKind::CheckFailed, cfg_.name, status_.state, status_.state,
                          text});
  enterFailed(now_us, text, log);
}

void StreamSupervisor::restarted(TimeUs now_us, std::uint32_t reset_counter, EventLog& log) {
  status_.last_reset_counter = reset_counter;
  log.add(ResiliencyEvent{
      now_us, EventKind::Reset, cfg_.name, status_.state, status_.state,
      "restarted at a new origin (reset counter " + std::to_string(reset_counter) + ")"});
  if (status_.state == StreamState::Reinitializing || status_.state == StreamState::Failed) {
    transition(now_us, StreamState::Probation,
               status_.state == StreamState::Failed ? "restarted by itself"
                                                    : "restarted after re-init request",
               log);
    probation_start_us_ = now_us;
    probation_clock_started_ = true;
  }
}

void StreamSupervisor::sampleArrived(TimeUs now_us) {
  if (!probation_clock_started_ && status_.state == StreamState::Probation) {
    probation_start_us_ = now_us;  // a stream's first sample starts its initial probation
    probation_clock_started_ = true;
  }
}

void StreamSupervisor::requestReinit(TimeUs now_us, const std::string& why, EventLog& log) {
  status_.reinit_attempts = 0;
  status_.gave_up = false;
  if (status_.state != StreamState::Failed) {
    transition(now_us, StreamState::Failed, "re-init asked for: " + why, log);
  }
  next_request_us_ = now_us;
}

bool StreamSupervisor::restartsByPublishing(TimeUs now_us) const {
  return status_.state == StreamState::Reinitializing && !cfg_.reinit.expect_reset &&
         now_us > request_sent_us_;
}

void StreamSupervisor::step(TimeUs now_us, bool vouched, EventLog& log) {
  switch (status_.state) {
    case StreamState::Probation:
      if (vouched && probation_clock_started_ &&
          toSeconds(now_us - probation_start_us_) >= cfg_.reinit.probation_s) {
        transition(now_us, StreamState::Healthy, "checks passed throughout probation", log);
        healthy_since_us_ = now_us;
        status_.reinit_attempts = 0;
        status_.gave_up = false;
      }
      break;
    case StreamState::Failed:
      if (!status_.gave_up && now_us >= next_request_us_) {
        ++status_.reinit_attempts;
        request_sent_us_ = now_us;
        const std::string reason = "attempt " + std::to_string(status_.reinit_attempts) + " of " +
                                   std::to_string(cfg_.reinit.max_attempts);
        log.request(ReinitRequest{now_us, cfg_.name, status_.reinit_attempts, reason});
        log.add(ResiliencyEvent{now_us, EventKind::ReinitRequest, cfg_.name, StreamState::Failed,
                                StreamState::Reinitializing, reason});
        transition(now_us, StreamState::Reinitializing, "re-init requested (" + reason + ")", log);
      }
      break;
    case StreamState::Reinitializing:
      if (toSeconds(now_us - request_sent_us_) >= cfg_.reinit.timeout_s) {
        enterFailed(now_us, "did not restart within the re-init timeout", log);
      }
      break;
    case StreamState::Healthy:
      break;
  }
}

}  // namespace hero::estimation
