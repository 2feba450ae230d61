#pragma once
// How a long run is asked to end early: a flag the run polls once per step. hero's commands point
// it at the value their SIGINT / SIGTERM handler sets (apps/hero/stop_signal.hpp); a test may set
// it itself. 0: go on; otherwise the run ends after its current step, writes its complete folder
// and reports the value (the signal number) as why it stopped.
#include <csignal>
#include <string>

namespace hero {

using StopFlag = volatile std::sig_atomic_t;

// "SIGINT", "SIGTERM" or "signal N": how summary.json names what stopped a run.
inline std::string stopRequestName(int request) {
  if (request == SIGINT) return "SIGINT";
  if (request == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(request);
}

}  // namespace hero
