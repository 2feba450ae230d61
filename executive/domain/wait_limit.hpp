#pragma once
// The optional time limit of a waiting action (WaitForQuality, WaitLanded): started with the
// node, 0 meaning no limit.
#include "estimation/time.hpp"

namespace hero::bt::domain {

class WaitLimit {
 public:
  void start(TimeUs now_us, TimeUs timeout_us) {
    deadline_us_ = timeout_us == 0 ? 0 : now_us + timeout_us;
  }
  bool expired(TimeUs now_us) const { return deadline_us_ != 0 && now_us >= deadline_us_; }

 private:
  TimeUs deadline_us_ = 0;  // 0: none
};

}  // namespace hero::bt::domain
