#pragma once
// Every decision of the resiliency logic leaves one of these: a check that failed, a stream state
// transition, a re-init request, a selection switch, a reset seen on a stream. Events are produced
// only when something changes, never in the steady state, so building their text may allocate.
#include <cstdint>
#include <string>

#include "estimation/stream_state.hpp"
#include "estimation/time.hpp"

namespace hero::estimation {

enum class EventKind : std::uint8_t {
  CheckFailed = 0,    // a confidence check failed on a stream (reason names the check)
  Transition = 1,     // stream state changed (from -> to)
  ReinitRequest = 2,  // the logic asked the stream to re-initialise
  GaveUp = 3,  // re-init attempts exhausted: no more requests (it may still restart by itself)
  Switch = 4,  // the selected stream changed (stream = the new one, reason names the old)
  Reset = 5,   // a stream restarted at a new origin (reset counter or detected discontinuity)
  Inconsistent = 6,  // streams disagree and no vote can isolate the outlier (two streams)
  Rejected = 7,      // a sample was rejected at the boundary (invalid input)
  ImuHealth = 8,     // the IMU changed between good and bad
  Frame = 9,         // a stream's frames: world levelled or verified, a body-frame mismatch named
  ImuSwitch = 10,    // HeRO integrates another of its IMUs (stream = the new IMU; reason: the old)
};

const char* toString(EventKind k);

struct ResiliencyEvent {
  TimeUs stamp_us = 0;
  EventKind kind = EventKind::CheckFailed;
  std::string stream;  // empty for events that concern no single stream
  StreamState from = StreamState::Probation;
  StreamState to = StreamState::Probation;
  std::string reason;
};

}  // namespace hero::estimation
