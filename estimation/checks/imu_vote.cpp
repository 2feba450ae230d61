#include "estimation/checks/imu_vote.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hero::estimation {
namespace {

// Per-axis median of n vectors (n <= kMaxImuSources).
Eigen::Vector3d medianOf(const std::array<Eigen::Vector3d, kMaxImuSources>& v, std::size_t n) {
  Eigen::Vector3d m;
  for (int axis = 0; axis < 3; ++axis) {
    std::array<double, kMaxImuSources> a{};
    for (std::size_t i = 0; i < n; ++i) {
      // Insertion sort: n is at most kMaxImuSources.
      std::size_t j = i;
      for (; j > 0 && a[j - 1] > v[i][axis]; --j) a[j] = a[j - 1];
      a[j] = v[i][axis];
    }
    m[axis] = n % 2 == 1 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]);
  }
  return m;
}

std::string offBy(double gyro_rad_s, double accel_m_s2) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "gyro off by %.3f rad/s, accelerometer by %.2f m/s^2", gyro_rad_s,
                accel_m_s2);
  return buf;
}

}  // namespace

ImuVote::ImuVote(const ImuThresholds& t) : t_(t) {
  std::vector<std::string> names = t.sources;
  if (names.empty()) names.push_back("imu");
  sources_.reserve(names.size());
  for (auto& n : names) sources_.push_back(Source{std::move(n), ImuHealth(t)});
  sample_period_s_ = 1.0 / t.nominal_rate_hz;
}

bool ImuVote::fresh(const Source& s, TimeUs now_us) const {
  return s.last_us >= 0 && toSeconds(now_us - s.last_us) <= 3.0 * sample_period_s_;
}

bool ImuVote::addSample(int source, const ImuSample& sample) {
  Source& s = sources_[static_cast<std::size_t>(source)];
  s.seen = true;
  if (!s.health.addSample(sample).pass) return false;
  if (sources_.size() > 1) {
    const double dt_s = s.last_us >= 0 ? toSeconds(sample.stamp_us - s.last_us) : 0.0;
    const double k = s.has_fast ? std::min(1.0, dt_s / kFastTimeConstantS) : 1.0;
    s.fast_gyro += k * (sample.gyro_rad_s - s.fast_gyro);
    s.fast_accel += k * (sample.accel_m_s2 - s.fast_accel);
    s.has_fast = true;
  }
  s.last_us = sample.stamp_us;
  return source == selected_;
}

void ImuVote::vote(TimeUs now_us, EventLog& log) {
  std::array<std::size_t, kMaxImuSources> idx{};
  std::array<Eigen::Vector3d, kMaxImuSources> gyro, accel;
  std::size_t n = 0;
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    Source& s = sources_[i];
    if (!s.seen || !s.has_fast || !fresh(s, now_us) || !s.health.evaluate(now_us).pass) continue;
    idx[n] = i;
    gyro[n] = s.fast_gyro;
    accel[n] = s.fast_accel;
    ++n;
  }
  const TimeUs hold_us = fromSeconds(t_.vote_hold_s);
  if (n == 2) {
    // Two cannot outvote each other: say so once while they disagree.
    const double dg = (gyro[0] - gyro[1]).norm();
    const double da = (accel[0] - accel[1]).norm();
    Source& a = sources_[idx[0]];
    Source& b = sources_[idx[1]];
    const bool off = dg > t_.vote_gyro_rad_s || da > t_.vote_accel_m_s2;
    if (!off) {
      a.off_since_us = b.off_since_us = -1;
      disagreement_reported_ = false;
    } else if (a.off_since_us < 0) {
      a.off_since_us = b.off_since_us = now_us;
    } else if (now_us - a.off_since_us >= hold_us && !disagreement_reported_) {
      disagreement_reported_ = true;
      const Source& kept = sources_[static_cast<std::size_t>(selected_)];
      log.add(ResiliencyEvent{
          now_us, EventKind::ImuHealth, kept.name, StreamState::Healthy, StreamState::Healthy,
          "IMUs " + sources_[idx[0]].name + " and " + sources_[idx[1]].name + " disagree (" +
              offBy(dg, da) + "): two cannot tell which is wrong; HeRO keeps " + kept.name});
    }
    return;
  }
  if (n < 3) return;
  const Eigen::Vector3d mg = medianOf(gyro, n);
  const Eigen::Vector3d ma = medianOf(accel, n);
  for (std::size_t j = 0; j < n; ++j) {
    Source& s = sources_[idx[j]];
    const double dg = (gyro[j] - mg).norm();
    const double da = (accel[j] - ma).norm();
    const bool off = dg > t_.vote_gyro_rad_s || da > t_.vote_accel_m_s2;
    if (!s.voted_out) {
      if (!off) {
        s.off_since_us = -1;
      } else if (s.off_since_us < 0) {
        s.off_since_us = now_us;
      } else if (now_us - s.off_since_us >= hold_us) {
        s.voted_out = true;
        s.agree_since_us = -1;
        log.add(ResiliencyEvent{now_us, EventKind::CheckFailed, s.name, StreamState::Healthy,
                                StreamState::Failed,
                                "imu_vote: leaves the other IMUs' median (" + offBy(dg, da) + ")"});
      }
    } else if (off) {
      s.agree_since_us = -1;
    } else if (s.agree_since_us < 0) {
      s.agree_since_us = now_us;
    } else if (now_us - s.agree_since_us >= 4 * hold_us) {
      s.voted_out = false;
      s.off_since_us = -1;
    }
  }
}

ImuVote::Change ImuVote::evaluate(TimeUs now_us, EventLog& log) {
  Change change;
  const double dt_s = has_last_eval_ ? std::max(0.0, toSeconds(now_us - last_eval_us_)) : 0.0;
  has_last_eval_ = true;
  last_eval_us_ = now_us;

  if (sources_.size() > 1) vote(now_us, log);
  for (Source& s : sources_) {
    const bool checks = s.seen && s.health.evaluate(now_us).pass;
    s.good = checks && !s.voted_out;
    if (s.good != s.reported) {
      // From and to say which way it went (an IMU has no state machine: Healthy and Failed).
      const StreamState was = s.good ? StreamState::Failed : StreamState::Healthy;
      const StreamState is = s.good ? StreamState::Healthy : StreamState::Failed;
      const std::string why = s.good   ? std::string("IMU good")
                              : checks ? std::string("voted out: it leaves the other IMUs")
                                       : describe(s.health.evaluate(now_us));
      log.add(ResiliencyEvent{now_us, EventKind::ImuHealth, s.name, was, is, why});
      s.reported = s.good;
    }
  }

  // Every pair of good IMUs read together: the running mean of their difference is their bias
  // difference (the same body, the same motion).
  if (sources_.size() > 1 && dt_s > 0.0) {
    const double k = std::min(1.0, dt_s / t_.offset_time_constant_s);
    for (std::size_t j = 0; j < sources_.size(); ++j) {
      for (std::size_t i = 0; i < sources_.size(); ++i) {
        const Source& a = sources_[j];
        const Source& b = sources_[i];
        // Not while either leaves the others: its offset keeps the value from before.
        if (i == j || !a.good || !b.good || !a.has_fast || !b.has_fast || !fresh(a, now_us) ||
            !fresh(b, now_us) || a.off_since_us >= 0 || b.off_since_us >= 0)
          continue;
        PairOffset& o = pair(j, i);
        const double w = o.watched_s > 0.0 ? k : 1.0;
        o.gyro += w * (a.fast_gyro - b.fast_gyro - o.gyro);
        o.accel += w * (a.fast_accel - b.fast_accel - o.accel);
        o.watched_s += dt_s;
      }
    }
  }

  if (!sources_[static_cast<std::size_t>(selected_)].good) {
    for (std::size_t i = 0; i < sources_.size(); ++i) {
      if (!sources_[i].good || static_cast<int>(i) == selected_) continue;
      const int from = selected_;
      const PairOffset& o = pair(i, static_cast<std::size_t>(from));
      change.changed = true;
      change.from = from;
      change.to = static_cast<int>(i);
      change.offset_known = o.watched_s >= t_.offset_time_constant_s;
      if (change.offset_known) {
        change.gyro_delta_rad_s = o.gyro;
        change.accel_delta_m_s2 = o.accel;
      }
      selected_ = change.to;
      char buf[160];
      std::snprintf(
          buf, sizeof buf,
          change.offset_known
              ? "HeRO now integrates IMU %s (%s is not good); biases moved by %.4f rad/s, "
                "%.3f m/s^2"
              : "HeRO now integrates IMU %s (%s is not good); bias difference unknown",
          sources_[i].name.c_str(), sources_[static_cast<std::size_t>(from)].name.c_str(),
          change.gyro_delta_rad_s.norm(), change.accel_delta_m_s2.norm());
      log.add(ResiliencyEvent{now_us, EventKind::ImuSwitch, sources_[i].name, StreamState::Failed,
                              StreamState::Healthy, buf});
      break;
    }
  }
  ok_ = sources_[static_cast<std::size_t>(selected_)].good;
  return change;
}

}  // namespace hero::estimation
