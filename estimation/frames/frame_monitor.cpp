#include "estimation/frames/frame_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "estimation/frames/gravity_direction.hpp"
#include "estimation/imu/so3.hpp"

namespace hero::estimation {
namespace {

// Mean velocities for the accelerometer's levelling are taken over this span at each end.
constexpr double kVelocitySpanS = 0.2;
// Angular rates are the mean over this span, ending at the round's common time.
constexpr TimeUs kRateSpanUs = 200'000;
// Two rates of the same motion have magnitudes within this plus 20 % (stream noise, timing, the
// gyro's bias, which the alignment itself removes).
constexpr double kRateToleranceRadS = 0.15;
constexpr double kRateToleranceShare = 0.2;
// Frame relations are solved every this many rounds, from at least this many rate pairs (5 s).
constexpr int kSolveEveryRounds = 10;
constexpr int kMinPairs = 50;
// The rotation must explain the rates: residual RMS below this share of their spread.
constexpr double kMaxResidualShare = 0.35;
// Windows in a row in which the attitude does not fit gravity before the stream is failed.
constexpr int kUnreconcilableWindows = 3;
// Step of the attitudes compared without an IMU.
constexpr TimeUs kPeerStepUs = 50'000;
constexpr double kRadToDeg = 180.0 / M_PI;

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

const char* toString(BodyFrameCheck c) {
  switch (c) {
    case BodyFrameCheck::Unverified:
      return "unverified";
    case BodyFrameCheck::Verified:
      return "verified";
    case BodyFrameCheck::Rotated:
      return "rotated";
  }
  return "?";
}

const char* toString(WorldFrameCheck c) {
  switch (c) {
    case WorldFrameCheck::Unverified:
      return "unverified";
    case WorldFrameCheck::Aligned:
      return "aligned";
    case WorldFrameCheck::Levelled:
      return "levelled";
    case WorldFrameCheck::Unreconcilable:
      return "unreconcilable";
  }
  return "?";
}

FrameMonitor::FrameMonitor(const ResiliencyConfig& config, double history_span_s)
    : cfg_(config),
      s_(config.frames),
      n_(config.streams.size()),
      imu_enabled_(config.imu.enabled),
      imu_(config.imu.enabled
               ? static_cast<std::size_t>(std::ceil(1.5 * config.imu.nominal_rate_hz *
                                                    (history_span_s + s_.level_window_s))) +
                     8
               : 1,
           0.1),
      window_us_(fromSeconds(config.consistency.window_s)),
      frames_(n_),
      level_start_us_(n_, -1),
      bad_windows_(n_, 0),
      pairs_((n_ + 1) * n_ / 2),
      omega_(n_ + 1, Eigen::Vector3d::Zero()),
      has_omega_(n_ + 1, false),
      voters_(n_, nullptr),
      component_(n_, 0) {}

FrameMonitor::Pair& FrameMonitor::pair(std::size_t a, std::size_t b) {
  // Row-major upper triangle of an (n + 1) x (n + 1) matrix without its diagonal.
  const std::size_t m = n_ + 1;
  return pairs_[a * m - a * (a + 1) / 2 + (b - a - 1)];
}

void FrameMonitor::restarted(int stream) {
  const auto k = static_cast<std::size_t>(stream);
  StreamFrame& f = frames_[k];
  f.world = WorldFrameCheck::Unverified;
  f.q_level = Eigen::Quaterniond::Identity();
  f.tilt_rad = 0.0;
  f.ambiguous = false;
  level_start_us_[k] = -1;
  bad_windows_[k] = 0;
}

void FrameMonitor::correct(int stream, OdometrySample& s) const {
  const StreamFrame& f = frames_[static_cast<std::size_t>(stream)];
  const bool fix = !f.q_body_fix.vec().isZero(0.0);
  const bool level = !f.q_level.vec().isZero(0.0);
  if (!fix && !level) return;
  const Eigen::Matrix3d body_from_reported = f.q_body_fix.conjugate().toRotationMatrix();
  if (s.has(kAttitude)) s.q_world_body = (f.q_level * s.q_world_body * f.q_body_fix).normalized();
  if (s.has(kPosition)) s.p_world = f.q_level * s.p_world;
  if (fix) {
    if (s.has(kBodyVelocity)) s.v_body = body_from_reported * s.v_body;
    if (s.has(kAngularRate)) s.omega_body = body_from_reported * s.omega_body;
    if (s.has_v_cov) s.v_cov = body_from_reported * s.v_cov * body_from_reported.transpose();
  }
  if (s.has_pose_cov) {
    Eigen::Matrix<double, 6, 6> j = Eigen::Matrix<double, 6, 6>::Zero();
    j.topLeftCorner<3, 3>() = f.q_level.toRotationMatrix();
    j.bottomRightCorner<3, 3>() = body_from_reported;
    s.pose_cov = j * s.pose_cov * j.transpose();
  }
}

bool FrameMonitor::bodyKnown(int stream) const {
  const auto k = static_cast<std::size_t>(stream);
  return cfg_.streams[k].has_sensor_to_body || frames_[k].body != BodyFrameCheck::Unverified;
}

bool FrameMonitor::eligible(int stream) const {
  const auto k = static_cast<std::size_t>(stream);
  const StreamFrame& f = frames_[k];
  if (f.body == BodyFrameCheck::Rotated || f.ambiguous) return false;
  if (f.world == WorldFrameCheck::Aligned || f.world == WorldFrameCheck::Levelled) return true;
  if (f.world == WorldFrameCheck::Unreconcilable) return false;
  // Not verified yet: with a working IMU it soon will be; without one (or while it is bad) a
  // gravity_aligned declaration is trusted until something contradicts it.
  return cfg_.streams[k].world == WorldFrame::GravityAligned && !(imu_enabled_ && imu_ok_);
}

void FrameMonitor::addChange(std::span<FrameChange> changes, std::size_t& changed, int stream,
                             const Eigen::Quaterniond& q_world, const Eigen::Quaterniond& q_body) {
  for (std::size_t i = 0; i < changed; ++i) {
    if (changes[i].stream == stream) {
      // Compose with the earlier change of this round: first it, then this one.
      changes[i].q_world = q_world * changes[i].q_world;
      changes[i].q_body = changes[i].q_body * q_body;
      return;
    }
  }
  if (changed < changes.size()) changes[changed++] = FrameChange{stream, q_world, q_body};
}

std::size_t FrameMonitor::evaluate(TimeUs now_us, std::span<const PoseHistory* const> histories,
                                   bool imu_ok, EventLog& log, std::span<FrameChange> changes,
                                   std::span<CheckResult> failures) {
  std::size_t changed = 0;
  imu_ok_ = imu_enabled_ && imu_ok;
  ++rounds_;
  for (std::size_t i = 0; i < n_; ++i) failures[i] = CheckResult::ok("frame");

  // Angular rates of every participant at the common time of the streams' latest poses.
  const TimeUs stale_us = now_us - window_us_ / 2;
  TimeUs t1 = std::numeric_limits<TimeUs>::max();
  for (std::size_t i = 0; i < n_; ++i) {
    const PoseHistory* h = histories[i];
    if (h != nullptr && providesPose(cfg_.streams[i]) && !h->empty() &&
        h->latest().pose.stamp_us >= stale_us) {
      t1 = std::min(t1, h->latest().pose.stamp_us);
    }
  }
  std::fill(has_omega_.begin(), has_omega_.end(), false);
  if (t1 != std::numeric_limits<TimeUs>::max()) {
    const TimeUs t0 = t1 - kRateSpanUs;
    const double span_s = toSeconds(kRateSpanUs);
    for (std::size_t i = 0; i < n_; ++i) {
      const PoseHistory* h = histories[i];
      if (h == nullptr || !providesPose(cfg_.streams[i]) || !h->covers(t0) || !h->covers(t1))
        continue;
      omega_[i] = so3::log(h->at(t0)->pose.q.conjugate() * h->at(t1)->pose.q) / span_s;
      has_omega_[i] = true;
    }
    if (imu_ok_) {
      if (const auto inc = imu_.increment(t0, t1)) {
        omega_[n_] = so3::log(*inc) / span_s;
        has_omega_[n_] = true;
      }
    }
    const auto settled = [&](std::size_t i) {
      return i == n_ || frames_[i].body != BodyFrameCheck::Unverified;
    };
    for (std::size_t a = 0; a <= n_; ++a) {
      if (!has_omega_[a]) continue;
      for (std::size_t b = a + 1; b <= n_; ++b) {
        if (!has_omega_[b] || (settled(a) && settled(b))) continue;
        Pair& p = pair(a, b);
        if (p.relation != Pair::Relation::Unknown) continue;
        const double rate = std::max(omega_[a].norm(), omega_[b].norm());
        p.rotation.add(omega_[a], omega_[b], kRateToleranceRadS + kRateToleranceShare * rate);
      }
    }
  }
  if (rounds_ % kSolveEveryRounds == 0) updateBodies(now_us, log, changes, changed, histories);

  for (std::size_t k = 0; k < n_; ++k) {
    // A stream whose frames changed this round is re-expressed only after it: next round.
    bool pending = false;
    for (std::size_t c = 0; c < changed; ++c) pending |= changes[c].stream == static_cast<int>(k);
    if (!pending && providesPose(cfg_.streams[k]) && histories[k] != nullptr)
      checkWorld(k, now_us, histories, log, changes, changed, failures);
  }
  return changed;
}

void FrameMonitor::updateBodies(TimeUs now_us, EventLog& log, std::span<FrameChange> changes,
                                std::size_t& changed,
                                std::span<const PoseHistory* const> histories) {
  for (std::size_t a = 0; a <= n_; ++a) {
    for (std::size_t b = a + 1; b <= n_; ++b) {
      Pair& p = pair(a, b);
      if (p.relation != Pair::Relation::Unknown || p.rotation.pairs() < kMinPairs) continue;
      const RotationAlignmentResult sol =
          p.rotation.solve(kMinPairs, s_.min_rate_spread_rad_s, kMaxResidualShare);
      if (!sol.observable) continue;
      p.q_a_b = sol.q_a_b;
      p.relation =
          sol.angle_rad < s_.min_mismatch_rad ? Pair::Relation::Same : Pair::Relation::Rotated;
    }
  }
  // q_{k r}: maps the reference r's vectors into k's reported frame.
  const auto relationTo = [&](std::size_t k, std::size_t r, Eigen::Quaterniond& q_k_r) {
    const Pair& p = k < r ? pair(k, r) : pair(r, k);
    q_k_r = k < r ? p.q_a_b : p.q_a_b.conjugate();
    return p.relation;
  };

  if (imu_enabled_) {
    for (std::size_t k = 0; k < n_; ++k) {
      if (frames_[k].body != BodyFrameCheck::Unverified) continue;
      Eigen::Quaterniond q;
      const Pair::Relation rel = relationTo(k, n_, q);
      if (rel == Pair::Relation::Same) {
        frames_[k].body = BodyFrameCheck::Verified;
        log.add(
            ResiliencyEvent{now_us, EventKind::Frame, cfg_.streams[k].name, StreamState::Healthy,
                            StreamState::Healthy,
                            fmt("body frame verified: it turns as the IMU does (within %.1f deg)",
                                so3::angleOf(q) * kRadToDeg)});
      } else if (rel == Pair::Relation::Rotated) {
        nameRotated(k, q, "the IMU's frame", now_us, log, changes, changed);
      }
    }
    return;
  }

  // Without an IMU the body is the frame most streams share (ties: the best-ranked stream's):
  // components of the streams that turn alike.
  std::size_t taking_part = 0;
  for (std::size_t k = 0; k < n_; ++k) {
    component_[k] = static_cast<int>(k);
    taking_part += histories[k] != nullptr && providesPose(cfg_.streams[k]);
  }
  const auto find = [&](std::size_t k) {
    while (component_[k] != static_cast<int>(k)) k = static_cast<std::size_t>(component_[k]);
    return k;
  };
  bool all_resolved = true;
  for (std::size_t a = 0; a < n_; ++a) {
    for (std::size_t b = a + 1; b < n_; ++b) {
      const bool both = histories[a] != nullptr && histories[b] != nullptr &&
                        providesPose(cfg_.streams[a]) && providesPose(cfg_.streams[b]);
      const Pair& p = pair(a, b);
      if (both && p.relation == Pair::Relation::Unknown) all_resolved = false;
      if (p.relation == Pair::Relation::Same) component_[find(a)] = static_cast<int>(find(b));
    }
  }
  std::size_t best = n_, best_size = 0;
  for (std::size_t k = 0; k < n_; ++k) {
    if (histories[k] == nullptr || !providesPose(cfg_.streams[k])) continue;
    std::size_t size = 0;
    for (std::size_t j = 0; j < n_; ++j) size += find(j) == find(k) && histories[j] != nullptr;
    if (size > best_size ||
        (size == best_size && best < n_ && cfg_.streams[k].rank < cfg_.streams[best].rank)) {
      best = k;
      best_size = size;
    }
  }
  if (best == n_ || best_size < 2 || !(2 * best_size > taking_part || all_resolved)) return;
  const std::size_t reference = find(best);
  for (std::size_t k = 0; k < n_; ++k) {
    if (frames_[k].body != BodyFrameCheck::Unverified || histories[k] == nullptr) continue;
    if (find(k) == reference) {
      frames_[k].body = BodyFrameCheck::Verified;
      log.add(ResiliencyEvent{now_us, EventKind::Frame, cfg_.streams[k].name, StreamState::Healthy,
                              StreamState::Healthy,
                              "body frame verified: it turns as most streams do (no IMU)"});
      continue;
    }
    for (std::size_t r = 0; r < n_; ++r) {
      Eigen::Quaterniond q;
      if (r == k || find(r) != reference) continue;
      if (relationTo(k, r, q) != Pair::Relation::Rotated) continue;
      nameRotated(k, q, "the frame most streams share", now_us, log, changes, changed);
      break;
    }
  }
}

void FrameMonitor::nameRotated(std::size_t k, const Eigen::Quaterniond& q_body_stream,
                               const char* reference, TimeUs now_us, EventLog& log,
                               std::span<FrameChange> changes, std::size_t& changed) {
  StreamFrame& f = frames_[k];
  // Undo a levelling measured with the wrong attitudes; the world is checked again.
  const Eigen::Quaterniond undo_level = f.q_level.conjugate();
  f.body = BodyFrameCheck::Rotated;
  f.q_body_fix = q_body_stream;
  f.q_level = Eigen::Quaterniond::Identity();
  f.world = WorldFrameCheck::Unverified;
  f.ambiguous = false;
  level_start_us_[k] = -1;
  bad_windows_[k] = 0;
  addChange(changes, changed, static_cast<int>(k), undo_level, q_body_stream);
  for (std::size_t j = 0; j <= n_; ++j) {
    if (j == k) continue;
    Pair& p = j < k ? pair(j, k) : pair(k, j);
    p.rotation.reset();
    p.relation = Pair::Relation::Unknown;
  }
  const Eigen::Quaterniond as_rotated = q_body_stream.conjugate();  // R_B,reported
  const std::string what = fmt("moves as if its frame were rotated %.1f deg about ",
                               so3::angleOf(as_rotated) * kRadToDeg) +
                           describeRotationAxis(as_rotated) + " from the body (" + reference +
                           "): ";
  const std::string advice =
      cfg_.streams[k].has_sensor_to_body
          ? "its declared sensor_to_body is off by that much; compared through that rotation "
            "meanwhile, never the output"
          : "declare sensor_to_body; compared through that rotation meanwhile, never the output";
  log.add(ResiliencyEvent{now_us, EventKind::Frame, cfg_.streams[k].name, StreamState::Healthy,
                          StreamState::Healthy, what + advice});
}

void FrameMonitor::checkWorld(std::size_t k, TimeUs now_us,
                              std::span<const PoseHistory* const> histories, EventLog& log,
                              std::span<FrameChange> changes, std::size_t& changed,
                              std::span<CheckResult> failures) {
  StreamFrame& f = frames_[k];
  if (f.world != WorldFrameCheck::Unverified) return;
  const PoseHistory& h = *histories[k];
  if (h.empty()) return;
  TimeUs& start = level_start_us_[k];
  if (start < h.oldest().pose.stamp_us) start = h.oldest().pose.stamp_us;
  const TimeUs window_us = fromSeconds(s_.level_window_s);
  const TimeUs end = start + window_us;
  if (h.latest().pose.stamp_us < end) return;
  const StreamConfig& c = cfg_.streams[k];
  // Only a stream whose body frame is known can have its tilt told from another sensor's pose.
  const bool body_evidence = bodyKnown(static_cast<int>(k));
  GravityEstimate g;
  std::string how;
  if (imu_enabled_) {
    if (!imu_ok_) return;
    g = gravityFromImu(h, imu_, start, end, kVelocitySpanS);
    how = "the accelerometer";
  } else {
    // Voters: other streams with a known body frame (declared, or verified by turning alike)
    // declared or found gravity-aligned; the largest group of them whose up directions agree at
    // the window's middle. (Streams of unknown body frames cannot vote: a camera's "up" is not
    // the body's, and a majority of cameras would out-vote the bodies.)
    const TimeUs mid = (start + end) / 2;
    std::size_t candidates = 0;
    for (std::size_t j = 0; j < n_; ++j) {
      voters_[j] = nullptr;
      if (j == k || histories[j] == nullptr || !providesPose(cfg_.streams[j])) continue;
      const StreamFrame& fj = frames_[j];
      const bool gravity = fj.world == WorldFrameCheck::Aligned ||
                           fj.world == WorldFrameCheck::Levelled ||
                           (fj.world == WorldFrameCheck::Unverified &&
                            cfg_.streams[j].world == WorldFrame::GravityAligned && !fj.ambiguous);
      if (!gravity || fj.body == BodyFrameCheck::Rotated || !bodyKnown(static_cast<int>(j)) ||
          !histories[j]->covers(mid))
        continue;
      voters_[j] = histories[j];
      ++candidates;
    }
    std::size_t best = n_, best_count = 0;
    const auto up = [&](std::size_t j) {
      return Eigen::Vector3d(voters_[j]->at(mid)->pose.q.conjugate() * Eigen::Vector3d::UnitZ());
    };
    for (std::size_t i = 0; i < n_; ++i) {
      if (voters_[i] == nullptr) continue;
      std::size_t count = 0;
      for (std::size_t j = 0; j < n_; ++j) {
        if (voters_[j] != nullptr &&
            std::acos(std::clamp(up(i).dot(up(j)), -1.0, 1.0)) <= 2.0 * s_.max_tilt_rad)
          ++count;
      }
      if (count > best_count ||
          (count == best_count && best < n_ && cfg_.streams[i].rank < cfg_.streams[best].rank)) {
        best = i;
        best_count = count;
      }
    }
    const bool enough =
        candidates == 1 ? best_count == 1 : (best_count >= 2 && 2 * best_count > candidates);
    if (!enough) return;
    const Eigen::Vector3d reference = up(best);
    how = "the attitudes of";
    for (std::size_t j = 0; j < n_; ++j) {
      if (voters_[j] == nullptr) continue;
      if (std::acos(std::clamp(reference.dot(up(j)), -1.0, 1.0)) > 2.0 * s_.max_tilt_rad) {
        voters_[j] = nullptr;
        continue;
      }
      how += " " + cfg_.streams[j].name;
    }
    g = gravityFromPeers(h, voters_, start, end, kPeerStepUs);
  }
  start = end;  // an undecided window is followed by the next one
  if (!g.valid) return;
  const bool fits =
      g.halves_angle_rad <= s_.level_agreement_rad &&
      (!imu_enabled_ || std::abs(g.magnitude_m_s2 - 9.81) <= s_.gravity_tolerance_m_s2);
  if (!fits) {
    if (!body_evidence) return;  // first tell whose frame is off
    if (++bad_windows_[k] < kUnreconcilableWindows) return;
    f.world = WorldFrameCheck::Unreconcilable;
    const std::string detail =
        imu_enabled_ ? fmt("the accelerometer puts gravity at %.2f m/s^2 and its direction moved "
                           "%.1f deg within %.1f s",
                           g.magnitude_m_s2, g.halves_angle_rad * kRadToDeg, s_.level_window_s)
                     : fmt("the gravity direction its peers imply moved %.1f deg within %.1f s",
                           g.halves_angle_rad * kRadToDeg, s_.level_window_s);
    failures[k] = CheckResult::fail("frame", g.halves_angle_rad, s_.level_agreement_rad,
                                    "attitude cannot be reconciled with gravity");
    log.add(ResiliencyEvent{
        now_us, EventKind::Frame, c.name, StreamState::Healthy, StreamState::Healthy,
        "attitude cannot be reconciled with gravity in " + std::to_string(kUnreconcilableWindows) +
            " windows in a row: " + detail});
    return;
  }
  bad_windows_[k] = 0;
  f.tilt_rad = g.tilt_rad;
  const double tilt_deg = g.tilt_rad * kRadToDeg;
  if (g.tilt_rad <= s_.max_tilt_rad && c.world != WorldFrame::Tilted) {
    f.world = WorldFrameCheck::Aligned;
    f.ambiguous = false;
    if (c.world == WorldFrame::Auto) {
      log.add(ResiliencyEvent{now_us, EventKind::Frame, c.name, StreamState::Healthy,
                              StreamState::Healthy,
                              fmt("world within %.1f deg of gravity: used as it is", tilt_deg) +
                                  " (measured with " + how + ")"});
    }
    return;
  }
  if (c.world == WorldFrame::GravityAligned && !body_evidence) {
    if (!f.ambiguous) {
      f.ambiguous = true;
      log.add(ResiliencyEvent{
          now_us, EventKind::Frame, c.name, StreamState::Healthy, StreamState::Healthy,
          fmt("its attitude is %.1f deg from gravity (measured with ", tilt_deg) + how +
              "): its world is tilted, or it publishes another sensor's pose; declare world: "
              "tilted or sensor_to_body. Not the output until that is known"});
    }
    return;
  }
  f.ambiguous = false;
  f.world = WorldFrameCheck::Levelled;
  f.q_level = g.q_level;
  addChange(changes, changed, static_cast<int>(k), g.q_level, Eigen::Quaterniond::Identity());
  const std::string found = fmt("world tilted %.1f deg from gravity (measured with ", tilt_deg) +
                            how + fmt(" over %.1f s): levelled", s_.level_window_s);
  log.add(
      ResiliencyEvent{now_us, EventKind::Frame, c.name, StreamState::Healthy, StreamState::Healthy,
                      c.world == WorldFrame::GravityAligned
                          ? "declared gravity_aligned, but its " + found + "; declare world: tilted"
                          : found});
}

}  // namespace hero::estimation
