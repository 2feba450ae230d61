#include "estimation/stream_selector.hpp"

namespace hero::estimation {

int selectStream(const SelectionRules& rules, int current,
                 std::span<const SelectionCandidate> candidates) {
  const SelectionPolicy policy = rules.policy;
  const int n = static_cast<int>(candidates.size());
  const bool current_ok = current >= 0 && current < n && candidates[current].eligible;
  int best = -1;
  for (int i = 0; i < n; ++i) {
    if (!candidates[i].eligible) continue;
    if (best < 0) {
      best = i;
    } else if (policy == SelectionPolicy::Ranked ? candidates[i].rank < candidates[best].rank
                                                 : candidates[i].score > candidates[best].score) {
      best = i;
    }
  }
  if (!current_ok) {
    const bool wait = policy == SelectionPolicy::Ranked && rules.wait_for_rank >= 0 && best >= 0 &&
                      candidates[best].rank > rules.wait_for_rank;
    return wait ? -1 : best;
  }
  if (policy == SelectionPolicy::Ranked) {
    const bool take_back = rules.return_hold_s > 0.0 &&
                           candidates[best].rank < candidates[current].rank &&
                           candidates[best].healthy_for_s >= rules.return_hold_s;
    return take_back ? best : current;
  }
  return candidates[best].score > candidates[current].score * (1.0 + rules.margin) ? best : current;
}

}  // namespace hero::estimation
