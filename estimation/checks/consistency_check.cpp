#include "estimation/checks/consistency_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "estimation/checks/chi_square.hpp"
#include "estimation/imu/so3.hpp"

namespace hero::estimation {

ConsistencyCheck::ConsistencyCheck(const ConsistencySettings& settings,
                                   const std::vector<ConsistencyNoise>& noise,
                                   const std::vector<double>& max_bracket_s)
    : s_(settings),
      noise_(noise),
      max_bracket_us_(noise.size(), std::numeric_limits<TimeUs>::max()),
      gate_(chiSquareQuantile(settings.gate_probability, 3)),
      gate1_(chiSquareQuantile(settings.gate_probability, 1)),
      window_us_(fromSeconds(settings.window_s)),
      period_us_(fromSeconds(settings.period_s)),
      inc_(noise.size()),
      disagreements_(noise.size()),
      frame_skips_(noise.size()),
      peers_(noise.size()),
      worst_d2_(noise.size()),
      pair_d2_(noise.size() * noise.size()),
      frame_suspect_(noise.size() * noise.size(), 0),
      suspect_any_(noise.size(), 0),
      row_(noise.size()) {
  for (std::size_t i = 0; i < max_bracket_s.size() && i < noise.size(); ++i)
    max_bracket_us_[i] = fromSeconds(max_bracket_s[i]);
}

bool ConsistencyCheck::evaluate(TimeUs now_us, std::span<const PoseHistory* const> histories,
                                std::span<ConsistencyVerdict> out,
                                std::span<const char> body_known) {
  constexpr const char* kName = "consistency";
  ran_ = true;
  last_run_us_ = now_us;
  const std::size_t n = inc_.size();
  for (std::size_t i = 0; i < n; ++i) out[i] = ConsistencyVerdict{};

  // Common window end: the oldest "latest sample" among streams that are reasonably current, so
  // that every compared stream has data up to it without extrapolation.
  const TimeUs stale_us = now_us - window_us_ / 2;
  TimeUs t1 = std::numeric_limits<TimeUs>::max();
  for (std::size_t i = 0; i < n; ++i) {
    const PoseHistory* h = histories[i];
    if (h != nullptr && !h->empty() && h->latest().pose.stamp_us >= stale_us) {
      t1 = std::min(t1, h->latest().pose.stamp_us);
    }
  }
  if (t1 == std::numeric_limits<TimeUs>::max()) return false;
  const TimeUs t0 = t1 - window_us_;

  std::size_t valid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Increment& inc = inc_[i];
    inc.valid = false;
    const PoseHistory* h = histories[i];
    const auto ea = h == nullptr ? std::nullopt : h->at(t0, max_bracket_us_[i]);
    const auto eb = h == nullptr ? std::nullopt : h->at(t1, max_bracket_us_[i]);
    if (!ea || !eb) continue;
    const HistoryEntry& a = *ea;
    const HistoryEntry& b = *eb;
    relativeMotion(a.pose, b.pose, inc.dp, inc.dq);
    const double sm = noise_[i].increment_sigma_m + noise_[i].increment_sigma_per_m * inc.dp.norm();
    inc.cov_p = Eigen::Matrix3d::Identity() * sm * sm;
    if (a.has_cov && b.has_cov) {
      // Dead-reckoning covariance grows by the increment's own covariance over the window.
      const Eigen::Matrix3d grown = b.position_cov - a.position_cov;
      const Eigen::Matrix3d r0t = a.pose.q.conjugate().toRotationMatrix();
      const Eigen::Matrix3d sym = 0.5 * (grown + grown.transpose());
      inc.cov_p +=
          r0t * Eigen::Matrix3d(sym.diagonal().cwiseMax(0.0).asDiagonal()) * r0t.transpose();
    }
    const double sr = noise_[i].increment_sigma_rad;
    inc.var_rot = sr * sr;
    inc.valid = true;
    ++valid;
  }
  if (valid < 2) return false;

  std::fill(disagreements_.begin(), disagreements_.end(), 0);
  std::fill(peers_.begin(), peers_.end(), 0);
  std::fill(worst_d2_.begin(), worst_d2_.end(), 0.0);
  std::fill(frame_skips_.begin(), frame_skips_.end(), 0);
  std::fill(suspect_any_.begin(), suspect_any_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!inc_[i].valid) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!inc_[j].valid) continue;
      const Eigen::Vector3d e = inc_[i].dp - inc_[j].dp;
      const Eigen::Matrix3d s = inc_[i].cov_p + inc_[j].cov_p;
      const double d2_t = e.dot(s.ldlt().solve(e));
      const double var_rot = inc_[i].var_rot + inc_[j].var_rot;
      const double angle = inc_[i].dq.angularDistance(inc_[j].dq);
      const double d2_r = angle * angle / var_rot;
      const double d2 = std::max(d2_t, d2_r);
      const bool frames_known = body_known.empty() || (body_known[i] && body_known[j]);
      char& suspect = frame_suspect_[i * n + j];
      if (frames_known) suspect = 0;
      if (!frames_known && d2 > gate_) {
        // Equal turns about different axes, and equal distances, are what two frames rotated
        // from each other see; once seen, the pair stays suspect until both frames are known
        // (when it does not turn, a rotated frame shows only in the translation).
        const double da = so3::angleOf(inc_[i].dq) - so3::angleOf(inc_[j].dq);
        const double dl = inc_[i].dp.norm() - inc_[j].dp.norm();
        const double var_len = inc_[i].cov_p.trace() / 3.0 + inc_[j].cov_p.trace() / 3.0;
        const bool alike = da * da / var_rot <= gate1_ && dl * dl / var_len <= gate1_;
        if (alike && d2_r > gate_) suspect = 1;
        if (suspect) suspect_any_[i] = suspect_any_[j] = 1;
        if (alike && suspect) {
          pair_d2_[i * n + j] = pair_d2_[j * n + i] = -1.0;  // not compared
          ++frame_skips_[i];
          ++frame_skips_[j];
          continue;
        }
      }
      ++peers_[i];
      ++peers_[j];
      worst_d2_[i] = std::max(worst_d2_[i], d2);
      worst_d2_[j] = std::max(worst_d2_[j], d2);
      pair_d2_[i * n + j] = pair_d2_[j * n + i] = d2;
      if (d2 > gate_) {
        ++disagreements_[i];
        ++disagreements_[j];
      }
    }
  }

  bool undetermined = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!inc_[i].valid) continue;
    if (peers_[i] == 0) {
      out[i].frames_differ = frame_skips_[i] > 0;
      continue;
    }
    out[i].judged = true;
    std::size_t k = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && inc_[j].valid && pair_d2_[i * n + j] >= 0.0) row_[k++] = pair_d2_[i * n + j];
    }
    std::nth_element(row_.begin(), row_.begin() + static_cast<long>(k / 2),
                     row_.begin() + static_cast<long>(k));
    out[i].median_d2 = row_[k / 2];
    if (peers_[i] == 1) {
      // Two streams: a disagreement is seen, but nothing says which one is wrong.
      if (disagreements_[i] > 0) undetermined = true;
      out[i].result = CheckResult::ok(kName, worst_d2_[i], gate_);
      out[i].agrees = disagreements_[i] == 0;
      continue;
    }
    if (2 * disagreements_[i] > peers_[i]) {
      out[i].result = CheckResult::fail(
          kName, worst_d2_[i], gate_, "motion disagrees with the majority of streams (chi-square)");
    } else {
      out[i].result = CheckResult::ok(kName, worst_d2_[i], gate_);
      out[i].agrees = true;
    }
  }
  return undetermined;
}

}  // namespace hero::estimation
