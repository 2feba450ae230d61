#pragma once
// The state machine of one stream (see stream_state.hpp): failures, re-init requests with
// exponential back-off, give-up after the configured attempts, probation before a stream is trusted
// again. Every transition is an event with its time and reason.
#include "estimation/check_result.hpp"
#include "estimation/event_log.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/stream_config.hpp"

namespace hero::estimation {

class StreamSupervisor {
 public:
  explicit StreamSupervisor(const StreamConfig& config);

  StreamState state() const { return status_.state; }
  const StreamStatus& status() const { return status_; }
  // When the stream last became Healthy (meaningful while it is Healthy).
  TimeUs healthySinceUs() const { return healthy_since_us_; }
  bool acceptsChecks() const {
    return state() == StreamState::Healthy || state() == StreamState::Probation;
  }

  // A check failed: Healthy/Probation -> Failed. Ignored in the other states.
  void fail(TimeUs now_us, const CheckResult& why, EventLog& log);
  // The stream restarted at a new origin: Reinitializing/Failed -> Probation. A Healthy or
  // Probation stream that restarts by itself stays where it is (the reset is declared, and the
  // transform manager bridges it).
  void restarted(TimeUs now_us, std::uint32_t reset_counter, EventLog& log);
  // A valid sample arrived (the first one starts the initial probation).
  void sampleArrived(TimeUs now_us);
  // For a stream that cannot report resets (expect_reset false), a sample after the re-init request
  // is its restart: the caller then treats it as one (restarted()).
  bool restartsByPublishing(TimeUs now_us) const;
  // Someone outside the logic (the executive, e.g. landed with the dust settled) asks for a
  // re-initialisation now: the stream gets a fresh attempt budget (a stream that gave up is asked
  // again), leaves Healthy/Probation/Reinitializing for Failed, and its request goes out at the
  // next step, whatever its back-off.
  void requestReinit(TimeUs now_us, const std::string& why, EventLog& log);
  // Time passes: probation promotion, back-off expiry (sends the request), re-init timeout.
  // `vouched`: the other streams have had a chance to compare this one and found it consistent
  // (or there is no one to compare it with); a stream is not promoted before that.
  void step(TimeUs now_us, bool vouched, EventLog& log);

 private:
  void transition(TimeUs now_us, StreamState to, const std::string& reason, EventLog& log);
  void enterFailed(TimeUs now_us, const std::string& reason, EventLog& log);

  const StreamConfig& cfg_;
  StreamStatus status_;
  TimeUs probation_start_us_ = 0;
  bool probation_clock_started_ = false;
  TimeUs next_request_us_ = 0;
  TimeUs request_sent_us_ = 0;
  TimeUs healthy_since_us_ = 0;
};

}  // namespace hero::estimation
