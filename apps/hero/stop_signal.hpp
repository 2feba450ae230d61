#pragma once
// SIGINT and SIGTERM end hero's long commands cleanly: while a StopOnSignal lives, either signal
// only records itself in a flag (async-signal-safe), the command's run polls it (flag()) and ends
// after its current step, and the command writes the complete run folder and exits 128 + signal.
// A second signal while the folder is being written is recorded too and changes nothing.
#include <csignal>

#include "apps/stop_request.hpp"

namespace hero::app {

class StopOnSignal {
 public:
  StopOnSignal();   // installs the handlers
  ~StopOnSignal();  // restores the previous actions
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  // The first signal received (0: none yet).
  int signal() const;
  const StopFlag* flag() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace hero::app
