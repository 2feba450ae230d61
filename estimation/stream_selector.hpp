#pragma once
// Which stream feeds the output. Only Healthy streams that provide a pose are candidates — never
// one in Probation, Failed or Reinitializing.
//  - Ranked: keep the selected stream while it is Healthy; when it is not, the best-ranked Healthy
//    stream takes over. By default there is no switch back when a preferred stream recovers
//    (switches cost); with `return_hold_s` > 0 (the default) a better-ranked stream that has been
//    Healthy that long takes the output back. At start-up (`wait_for_rank`), nothing is selected
//    before a stream of the best rank is eligible.
//  - QualityWeighted: the Healthy stream with the best score; the selected one is left only for a
//    candidate scoring better by `margin` (relative), so near-equal streams do not flap.
#include <span>

#include "estimation/stream_config.hpp"

namespace hero::estimation {

struct SelectionCandidate {
  bool eligible = false;  // Healthy and provides position + attitude
  int rank = 0;
  double score = 0.0;          // higher is better (QualityWeighted)
  double healthy_for_s = 0.0;  // time since it became Healthy
};

struct SelectionRules {
  SelectionPolicy policy = SelectionPolicy::Ranked;
  double margin = 0.2;         // QualityWeighted hysteresis
  double return_hold_s = 5.0;  // Ranked: 0 never returns to a recovered preferred stream
  // >= 0 while nothing is selected at start-up: select nothing unless a candidate of this rank is
  // eligible (Ranked), so that a better-ranked stream is not passed over for the first to be ready.
  int wait_for_rank = -1;
};

// Returns the index of the stream to select, or -1 when none is eligible.
int selectStream(const SelectionRules& rules, int current,
                 std::span<const SelectionCandidate> candidates);

}  // namespace hero::estimation
