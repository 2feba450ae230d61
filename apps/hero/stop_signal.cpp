#include "apps/hero/stop_signal.hpp"

namespace hero::app {
namespace {

StopFlag g_stop = 0;

void recordStop(int sig) {
  if (g_stop == 0) g_stop = sig;
}

}  // namespace

StopOnSignal::StopOnSignal() {
  g_stop = 0;
  struct sigaction action {};
  action.sa_handler = recordStop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress goes on
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopOnSignal::signal() const {
  return g_stop;
}

const StopFlag* StopOnSignal::flag() const {
  return &g_stop;
}

}  // namespace hero::app
