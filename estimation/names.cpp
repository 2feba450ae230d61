// Printable names of the estimation enums and records, for events, logs and CSV files.
#include <cstdio>
#include <string>

#include "estimation/check_result.hpp"
#include "estimation/resiliency_event.hpp"
#include "estimation/stream_state.hpp"

namespace hero::estimation {

const char* toString(StreamState s) {
  switch (s) {
    case StreamState::Probation:
      return "Probation";
    case StreamState::Healthy:
      return "Healthy";
    case StreamState::Failed:
      return "Failed";
    case StreamState::Reinitializing:
      return "Reinitializing";
  }
  return "?";
}

const char* toString(EventKind k) {
  switch (k) {
    case EventKind::CheckFailed:
      return "check_failed";
    case EventKind::Transition:
      return "transition";
    case EventKind::ReinitRequest:
      return "reinit_request";
    case EventKind::GaveUp:
      return "gave_up";
    case EventKind::Switch:
      return "switch";
    case EventKind::Reset:
      return "reset";
    case EventKind::Inconsistent:
      return "inconsistent";
    case EventKind::Rejected:
      return "rejected";
    case EventKind::ImuHealth:
      return "imu_health";
    case EventKind::Frame:
      return "frame";
    case EventKind::ImuSwitch:
      return "imu_switch";
  }
  return "?";
}

std::string describe(const CheckResult& r) {
  char buf[96];
  std::snprintf(buf, sizeof buf, " (value %.6g, threshold %.6g)", r.value, r.threshold);
  std::string s = r.name;
  s += r.pass ? ": pass" : ": ";
  if (!r.pass) s += r.reason;
  s += buf;
  return s;
}

}  // namespace hero::estimation
