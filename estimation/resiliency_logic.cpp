#include "estimation/resiliency_logic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "estimation/checks/consistency_check.hpp"
#include "estimation/checks/divergence_check.hpp"
#include "estimation/checks/imu_vote.hpp"
#include "estimation/checks/jump_check.hpp"
#include "estimation/checks/metrics_check.hpp"
#include "estimation/checks/rate_check.hpp"
#include "estimation/checks/validity_check.hpp"
#include "estimation/consensus_anchors.hpp"
#include "estimation/event_log.hpp"
#include "estimation/frames/frame_monitor.hpp"
#include "estimation/frames/sensor_to_body.hpp"
#include "estimation/imu/pose_imu_filter.hpp"
#include "estimation/pose_history.hpp"
#include "estimation/stream_selector.hpp"
#include "estimation/stream_supervisor.hpp"
#include "estimation/transform_manager.hpp"

namespace hero::estimation {
namespace {

// Pose noise handed to the IMU filter for streams that report no covariance.
constexpr double kDefaultPoseSigmaM = 0.02;
constexpr double kDefaultPoseSigmaRad = 0.01;
// Filter output older than this is not used for velocity (it is dead reckoning by then).
constexpr double kFilterFreshS = 0.5;
// Longer than this with nothing tracking the motion, a stream selected again breaks the frame
// (HeroState::frame_breaks); the same second the transform manager extrapolates at most.
constexpr double kMaxUntrackedS = 1.0;
// Weight of one consistency round in the agreement score (about 10 s of memory at 0.1 s rounds).
constexpr double kAgreementGain = 0.01;

// What a stream's history spans: the consistency window plus room to anchor a switch after a
// gap, and the frame checks' levelling window.
double historySpanS(const ResiliencyConfig& c) {
  return std::max(2.0 * c.consistency.window_s + 2.0, c.frames.level_window_s + 1.0);
}

std::size_t historyCapacity(const StreamConfig& s, double span_s) {
  // At twice the nominal rate.
  return static_cast<std::size_t>(std::ceil(2.0 * s.nominal_rate_hz * span_s)) + 8;
}

void validateConfig(const ResiliencyConfig& c) {
  if (c.streams.empty()) throw ConfigError("resiliency: at least one stream must be configured");
  for (std::size_t i = 0; i < c.streams.size(); ++i) {
    for (std::size_t j = i + 1; j < c.streams.size(); ++j) {
      if (c.streams[i].name == c.streams[j].name) {
        throw ConfigError("resiliency: duplicate stream name '" + c.streams[i].name + "'");
      }
    }
  }
  const auto& imus = c.imu.sources;
  if (imus.size() > kMaxImuSources) {
    throw ConfigError("resiliency: imu.sources: at most " + std::to_string(kMaxImuSources) +
                      " IMUs, got " + std::to_string(imus.size()));
  }
  for (std::size_t i = 0; i < imus.size(); ++i) {
    if (imus[i].empty()) throw ConfigError("resiliency: imu.sources: an empty IMU name");
    for (std::size_t j = i + 1; j < imus.size(); ++j) {
      if (imus[i] == imus[j])
        throw ConfigError("resiliency: imu.sources: duplicate IMU name '" + imus[i] + "'");
    }
  }
}

std::size_t outputHistoryCapacity(const ResiliencyConfig& c) {
  std::size_t capacity = 0;
  for (const auto& s : c.streams)
    capacity = std::max(capacity, historyCapacity(s, historySpanS(c)));
  return capacity;
}

std::vector<ConsistencyNoise> noiseOf(const ResiliencyConfig& c) {
  std::vector<ConsistencyNoise> n;
  for (const auto& s : c.streams) n.push_back(s.consistency);
  return n;
}

// Poses are compared only where a stream's samples are at most this many nominal periods apart.
constexpr double kMaxBracketPeriods = 2.5;

std::vector<double> maxBracketOf(const ResiliencyConfig& c) {
  std::vector<double> b;
  for (const auto& s : c.streams) b.push_back(kMaxBracketPeriods / s.nominal_rate_hz);
  return b;
}

}  // namespace

struct StreamRuntime {
  StreamRuntime(const StreamConfig& c, double history_span_s)
      : cfg(c),
        sup(c),
        rate(c.nominal_rate_hz, c.rate),
        jump(c.jump),
        divergence(c.divergence),
        history(historyCapacity(c, history_span_s)) {}

  const StreamConfig& cfg;
  StreamSupervisor sup;
  RateCheck rate;
  JumpCheck jump;
  DivergenceCheck divergence;
  PoseHistory history;
  bool has_sample = false;
  bool last_rejected = false;
  TimeUs last_stamp_us = 0;
  std::uint32_t reset_counter = 0;
  OdometrySample last;
  bool vouched = false;       // passed a consistency comparison since it last restarted or failed
  double disagreement = 0.0;  // low-pass of its median squared distance to its peers
  bool has_disagreement = false;
  // Its frames changed (levelled, or a body rotation corrected) since its last output sample: the
  // output re-anchors on it as on a restart.
  bool frame_changed = false;
};

// Checks whose failure means the output may already carry the stream's error.
bool isGradual(const CheckResult& r) {
  const std::string_view name = r.name;
  return name == "consistency" || name == "divergence" || name == "metrics";
}

struct ResiliencyLogic::Impl {
  explicit Impl(ResiliencyConfig c)
      : cfg((validateConfig(c), std::move(c))),
        consistency(cfg.consistency, noiseOf(cfg), maxBracketOf(cfg)),
        imu_vote(cfg.imu),
        filter(PoseImuFilterConfig{}),
        tm(outputHistoryCapacity(cfg), cfg.correction_rate_m_s, cfg.correction_rate_rad_s,
           cfg.gravity_aligned_frames),
        consensus(cfg.streams.size()),
        frames(cfg, historySpanS(cfg)) {
    streams.reserve(cfg.streams.size());
    for (const auto& s : cfg.streams) streams.emplace_back(s, historySpanS(cfg));
    frame_changes.resize(cfg.streams.size());
    frame_failures.resize(cfg.streams.size());
    body_known.resize(cfg.streams.size());
    state.streams.resize(cfg.streams.size());
    candidates.resize(cfg.streams.size());
    eligible.resize(cfg.streams.size());
    verdicts.resize(cfg.streams.size());
    disagreement.resize(cfg.streams.size());
    for (const auto& s : cfg.streams) {
      if (providesPose(s) && (best_rank < 0 || s.rank < best_rank)) best_rank = s.rank;
    }
  }

  void failStream(StreamRuntime& s, TimeUs now, const CheckResult& r) {
    if (!s.sup.acceptsChecks()) return;
    s.vouched = false;
    if (&s == selectedRuntime() && isGradual(r) && !useConsensus()) {
      tm.rewindOnNextSwitch(now - fromSeconds(cfg.consistency.window_s));
    }
    s.sup.fail(now, r, log);
  }

  bool useConsensus() const { return cfg.consensus_correction && cfg.gravity_aligned_frames; }

  // Healthy pose streams join the jury, others leave it; the jury's residual becomes the output's
  // pending correction.
  void updateConsensus() {
    if (!useConsensus() || !tm.initialized()) return;
    for (std::size_t i = 0; i < streams.size(); ++i) {
      const StreamRuntime& s = streams[i];
      // A stream that may be in another frame than its peers stays off the jury until the frame
      // monitor has told: its heading is not the body's.
      const bool healthy = s.sup.state() == StreamState::Healthy && providesPose(s.cfg) &&
                           frames.eligible(static_cast<int>(i)) &&
                           (frames.bodyKnown(static_cast<int>(i)) || !consistency.frameSuspect(i));
      const int k = static_cast<int>(i);
      if (healthy && !consensus.joined(k)) consensus.join(k, s.history, tm.outputHistory());
      if (!healthy && consensus.joined(k)) consensus.leave(k);
      eligible[i] = healthy ? &s.history : nullptr;
    }
    for (std::size_t i = 0; i < streams.size(); ++i) disagreement[i] = streams[i].disagreement;
    Eigen::Vector3d dp;
    double dyaw = 0.0;
    if (consensus.residual(eligible, tm.outputHistory(), cfg.consensus_min_jurors, disagreement, dp,
                           dyaw))
      tm.setCorrection(dp, dyaw);
  }

  const StreamRuntime* selectedRuntime() const {
    return selected >= 0 ? &streams[static_cast<std::size_t>(selected)] : nullptr;
  }

  void emitOutput(int index, const OdometrySample& sample, bool restarted) {
    StreamRuntime& s = streams[static_cast<std::size_t>(index)];
    const StampedPose out =
        tm.update(index, StampedPose{sample.stamp_us, sample.p_world, sample.q_world_body},
                  restarted || s.frame_changed, s.history);
    s.frame_changed = false;
    if (tm.lastAnchor() != TransformManager::Anchor::None &&
        tm.lastAnchor() != TransformManager::Anchor::First) {
      ++state.reanchors;
    }
    // A return after a time in which nothing tracked the motion: the anchor is a guess.
    if (tm.lastAnchor() == TransformManager::Anchor::Predicted && tracked_us >= 0 &&
        (untracked_gap || toSeconds(out.stamp_us - tracked_us) > kMaxUntrackedS)) {
      ++state.frame_breaks;
      char buf[192];
      if (untracked_gap) {
        std::snprintf(buf, sizeof buf,
                      "position frame broke (%u so far): dead reckoning without a velocity source "
                      "outlasted its limit; the output goes on from the dead-reckoned pose",
                      state.frame_breaks);
      } else {
        std::snprintf(buf, sizeof buf,
                      "position frame broke (%u so far): nothing tracked the motion for %.1f s; "
                      "the output goes on from the dead-reckoned pose",
                      state.frame_breaks, toSeconds(out.stamp_us - tracked_us));
      }
      log.add(ResiliencyEvent{out.stamp_us, EventKind::Frame,
                              cfg.streams[static_cast<std::size_t>(index)].name,
                              StreamState::Healthy, StreamState::Healthy, buf});
    }
    untracked_gap = false;
    awaiting_output = false;
    tracked_us = out.stamp_us;
    state.stamp_us = out.stamp_us;
    state.valid = true;
    state.p_world = out.p;
    state.q_world_body = out.q;
    if (cfg.imu.enabled && imu_ok) {
      // The continuous output is the filter's pose measurement: it never resets, so the filter
      // needs no re-anchoring on switches, and it learns the IMU biases while a stream is trusted.
      Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
      cov.diagonal() << Eigen::Vector3d::Constant(kDefaultPoseSigmaM * kDefaultPoseSigmaM),
          Eigen::Vector3d::Constant(kDefaultPoseSigmaRad * kDefaultPoseSigmaRad);
      if (sample.has_pose_cov) {
        // Position block from the stream's frame into the output frame; rotation is body-frame.
        const Eigen::Matrix3d r = (out.q * sample.q_world_body.conjugate()).toRotationMatrix();
        cov = sample.pose_cov;
        cov.topLeftCorner<3, 3>() = r * sample.pose_cov.topLeftCorner<3, 3>() * r.transpose();
        cov.topRightCorner<3, 3>() = r * sample.pose_cov.topRightCorner<3, 3>();
        cov.bottomLeftCorner<3, 3>() = cov.topRightCorner<3, 3>().transpose();
      }
      filter.updatePose(out.stamp_us, out.p, out.q, cov, 0);
    }
    if (sample.has(kBodyVelocity)) {
      state.v_body = sample.v_body;
    } else if (filterFresh(out.stamp_us)) {
      state.v_body = filter.output().v_body;
    } else {
      state.v_body = out.q.conjugate() * tm.velocityWorld();
    }
    if (sample.has(kAngularRate)) {
      state.omega_body = sample.omega_body;
    } else if (!imu_ok) {
      state.omega_body = out.q.conjugate() * tm.angularVelocityWorld();
    }
  }

  bool filterFresh(TimeUs now) const {
    return filter.initialized() &&
           toSeconds(now - filter.output().last_pose_stamp_us) < kFilterFreshS;
  }

  ResiliencyConfig cfg;
  std::vector<StreamRuntime> streams;
  ConsistencyCheck consistency;
  ImuVote imu_vote;
  bool imu_ok = false;
  // The last time the output's motion was tracked (a selected stream's output, or dead reckoning);
  // -1 before the first output.
  TimeUs tracked_us = -1;
  // Since the last output sample, more than kMaxUntrackedS passed with nothing tracking the motion
  // (even if a velocity source tracks it again now).
  bool untracked_gap = false;
  // A stream was selected after none was: the position is not Good before its first output.
  bool awaiting_output = false;
  PoseImuFilter filter;
  bool inconsistent = false;
  TransformManager tm;
  ConsensusAnchors consensus;
  int selected = -1;
  HeroState state;
  EventLog log;
  std::vector<SelectionCandidate> candidates;
  std::vector<const PoseHistory*> eligible;
  std::vector<ConsistencyVerdict> verdicts;
  std::vector<double> disagreement;  // the streams' scores, handed to the consensus
  FrameMonitor frames;
  std::vector<FrameChange> frame_changes;
  std::vector<CheckResult> frame_failures;
  std::vector<char> body_known;
  TimeUs first_eligible_us = -1;  // the start-up window counts from the first selectable stream
  int best_rank = -1;             // the best rank of any pose stream
  TimeUs dead_reckoning_since_us = -1;  // when the output last lost its position source
  Eigen::Vector3d dead_reckoning_v0_world = Eigen::Vector3d::Zero();  // its velocity then
};

ResiliencyLogic::ResiliencyLogic(ResiliencyConfig config)
    : impl_(std::make_unique<Impl>(std::move(config))) {}
ResiliencyLogic::~ResiliencyLogic() = default;

const ResiliencyConfig& ResiliencyLogic::config() const {
  return impl_->cfg;
}
int ResiliencyLogic::streamCount() const {
  return static_cast<int>(impl_->streams.size());
}

int ResiliencyLogic::streamIndex(std::string_view name) const {
  for (std::size_t i = 0; i < impl_->cfg.streams.size(); ++i) {
    if (impl_->cfg.streams[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int ResiliencyLogic::requestReinit(bool failed, std::span<const std::string> names, TimeUs now_us,
                                   std::string_view reason) {
  Impl& m = *impl_;
  std::vector<bool> ask(m.streams.size(), false);
  for (const std::string& name : names) {
    const int i = streamIndex(name);
    if (i < 0) {
      throw std::invalid_argument("re-init request: no stream named '" + name + "'");
    }
    ask[static_cast<std::size_t>(i)] = true;
  }
  int asked = 0;
  for (std::size_t i = 0; i < m.streams.size(); ++i) {
    StreamRuntime& s = m.streams[i];
    if (!ask[i] && !(failed && s.sup.state() != StreamState::Healthy)) continue;
    s.sup.requestReinit(now_us, std::string(reason), m.log);
    ++asked;
  }
  return asked;
}

bool ResiliencyLogic::addOdometry(int index, const OdometrySample& sample) {
  Impl& m = *impl_;
  if (index < 0 || index >= streamCount()) {
    throw std::out_of_range("ResiliencyLogic::addOdometry: no stream with index " +
                            std::to_string(index));
  }
  StreamRuntime& s = m.streams[static_cast<std::size_t>(index)];
  const TimeUs now = sample.stamp_us;

  const CheckResult valid =
      checkValidity(sample, s.has_sample ? std::optional<TimeUs>(s.last_stamp_us) : std::nullopt,
                    s.cfg.provides, s.cfg.validity);
  if (!valid.pass) {
    if (!s.last_rejected) {
      m.log.add(ResiliencyEvent{now, EventKind::Rejected, s.cfg.name, s.sup.state(), s.sup.state(),
                                describe(valid)});
    }
    s.last_rejected = true;
    m.failStream(s, now, valid);
    return false;
  }
  s.last_rejected = false;

  // Into the body frame (the declared sensor), then the frames the checks found.
  OdometrySample body = sample;
  if (s.cfg.has_sensor_to_body) expressInBody(s.cfg.sensor_to_body, body);

  // A new frame: the stream bumped its reset counter, or it resumed after a re-init request
  // without being able to say so.
  bool restarted = s.has_sample && sample.reset_counter != s.reset_counter;
  restarted = restarted || s.sup.restartsByPublishing(now);
  if (restarted) {
    s.history.clear();
    s.vouched = false;
    m.consensus.leave(index);  // its anchor belonged to the old frame
    s.rate.restart(now);
    s.jump.restart();
    s.divergence.restart();
    s.sup.restarted(now, sample.reset_counter, m.log);
  }
  if (restarted || !s.has_sample) m.frames.restarted(index);
  m.frames.correct(index, body);
  s.rate.addStamp(now);
  s.sup.sampleArrived(now);
  s.has_sample = true;
  s.last_stamp_us = now;
  s.reset_counter = sample.reset_counter;
  s.last = body;

  const CheckResult jump = s.jump.evaluate(body);
  const CheckResult divergence = s.divergence.evaluate(body);
  const CheckResult metrics = checkMetrics(body.metrics, s.cfg.metrics);
  for (const CheckResult* r : {&jump, &divergence, &metrics}) {
    if (!r->pass) {
      m.failStream(s, now, *r);
      break;
    }
  }

  if (body.has(kPosition) && body.has(kAttitude)) {
    HistoryEntry e;
    e.pose = StampedPose{now, body.p_world, body.q_world_body};
    e.has_cov = body.has_pose_cov;
    if (e.has_cov) e.position_cov = body.pose_cov.topLeftCorner<3, 3>();
    s.history.push(e);
    if (index == m.selected && s.sup.state() == StreamState::Healthy)
      m.emitOutput(index, body, restarted);
  }
  return true;
}

void ResiliencyLogic::addImu(const ImuSample& sample) {
  addImu(0, sample);
}

void ResiliencyLogic::addImu(int source, const ImuSample& sample) {
  Impl& m = *impl_;
  if (!m.cfg.imu.enabled) return;
  if (source < 0 || static_cast<std::size_t>(source) >= m.imu_vote.size()) {
    throw std::invalid_argument("addImu: no IMU source " + std::to_string(source) + " (" +
                                std::to_string(m.imu_vote.size()) + " configured)");
  }
  if (m.imu_vote.addSample(source, sample)) {
    m.filter.addImu(sample);
    m.frames.addImu(sample);
  }
}

int ResiliencyLogic::imuSourceIndex(std::string_view name) const {
  const Impl& m = *impl_;
  for (std::size_t i = 0; i < m.imu_vote.size(); ++i) {
    if (m.imu_vote.name(static_cast<int>(i)) == name) return static_cast<int>(i);
  }
  return -1;
}

int ResiliencyLogic::imuSourceCount() const {
  return static_cast<int>(impl_->imu_vote.size());
}

const HeroState& ResiliencyLogic::update(TimeUs now_us) {
  Impl& m = *impl_;
  const std::size_t n = m.streams.size();

  for (auto& s : m.streams) {
    if (!s.has_sample || !s.sup.acceptsChecks()) continue;
    const CheckResult r = s.rate.evaluate(now_us);
    if (!r.pass) m.failStream(s, now_us, r);
  }

  const bool consistency_ran = m.consistency.due(now_us);
  if (consistency_ran) {
    for (std::size_t i = 0; i < n; ++i) {
      m.eligible[i] = m.streams[i].sup.acceptsChecks() ? &m.streams[i].history : nullptr;
    }
    // Frames first, so that the streams are compared in the frames they were found to have.
    const bool imu_good = m.cfg.imu.enabled && m.imu_ok;
    const std::size_t changes =
        m.frames.evaluate(now_us, m.eligible, imu_good, m.log, m.frame_changes, m.frame_failures);
    for (std::size_t c = 0; c < changes; ++c) {
      const FrameChange& f = m.frame_changes[c];
      StreamRuntime& s = m.streams[static_cast<std::size_t>(f.stream)];
      s.history.reexpress(f.q_world, f.q_body);
      s.jump.restart();
      // The output re-anchors on the new frame only when it follows this stream now; a later
      // switch anchors on the re-expressed history.
      s.frame_changed = f.stream == m.selected;
      m.consensus.leave(f.stream);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!m.frame_failures[i].pass) m.failStream(m.streams[i], now_us, m.frame_failures[i]);
      m.body_known[i] = m.frames.bodyKnown(static_cast<int>(i));
    }
    const bool undetermined = m.consistency.evaluate(now_us, m.eligible, m.verdicts, m.body_known);
    for (std::size_t i = 0; i < n; ++i) {
      StreamRuntime& s = m.streams[i];
      if (!m.verdicts[i].judged) {
        s.vouched |= m.verdicts[i].frames_differ;
        continue;
      }
      const double d2 = m.verdicts[i].median_d2;
      s.disagreement =
          s.has_disagreement ? (1.0 - kAgreementGain) * s.disagreement + kAgreementGain * d2 : d2;
      s.has_disagreement = true;
      if (m.verdicts[i].result.pass) {
        s.vouched |= m.verdicts[i].agrees;
      } else {
        m.failStream(m.streams[i], now_us, m.verdicts[i].result);
      }
    }
    if (undetermined != m.inconsistent) {
      m.inconsistent = undetermined;
      m.log.add(ResiliencyEvent{
          now_us, EventKind::Inconsistent, "", StreamState::Healthy, StreamState::Healthy,
          undetermined ? "the two streams disagree; no vote can tell which is wrong"
                       : "the two streams agree again"});
    }
  }

  if (consistency_ran) m.updateConsensus();

  // A pose stream is promoted only once its peers have compared it, when it has peers at all.
  int comparable = 0;
  for (const auto& s : m.streams)
    comparable += providesPose(s.cfg) && s.sup.acceptsChecks() && !s.history.empty();
  for (auto& s : m.streams) {
    const bool alone = comparable < 2;
    s.sup.step(now_us, s.vouched || alone || !providesPose(s.cfg), m.log);
  }

  for (std::size_t i = 0; i < n; ++i) {
    const StreamRuntime& s = m.streams[i];
    SelectionCandidate& c = m.candidates[i];
    c.eligible = s.sup.state() == StreamState::Healthy && providesPose(s.cfg) &&
                 !s.history.empty() && m.frames.eligible(static_cast<int>(i));
    c.rank = s.cfg.rank;
    // Better: a smaller own covariance, and closer agreement with the other streams over time.
    const double sigma2 =
        3.0 * s.cfg.consistency.increment_sigma_m * s.cfg.consistency.increment_sigma_m;
    const double cov =
        (s.last.has_pose_cov ? s.last.pose_cov.topLeftCorner<3, 3>().trace() : 0.0) + sigma2;
    c.score = 1.0 / (cov * (1.0 + s.disagreement));
    c.healthy_for_s = toSeconds(now_us - s.sup.healthySinceUs());
  }
  // Start-up: for startup_s after the first stream could be selected, wait for the best-ranked
  // pose stream of the whole configuration rather than take whichever turned Healthy first.
  if (m.first_eligible_us < 0) {
    for (const SelectionCandidate& c : m.candidates) {
      if (c.eligible) m.first_eligible_us = now_us;
    }
  }
  const bool starting = m.selected < 0 && m.first_eligible_us >= 0 &&
                        toSeconds(now_us - m.first_eligible_us) < m.cfg.startup_s;
  const int chosen = selectStream(SelectionRules{m.cfg.selection, m.cfg.quality_switch_margin,
                                                 m.cfg.return_hold_s, starting ? m.best_rank : -1},
                                  m.selected, m.candidates);
  if (chosen != m.selected) {
    const std::string from =
        m.selected >= 0 ? m.cfg.streams[static_cast<std::size_t>(m.selected)].name : "none";
    if (m.selected >= 0 && m.cfg.imu.enabled && m.cfg.imu.bias_rollback_s > 0.0 &&
        m.streams[static_cast<std::size_t>(m.selected)].sup.state() != StreamState::Healthy) {
      // The filter fused the failed stream's last window through the output: its biases go back
      // to before it.
      m.filter.restoreBiases(now_us - static_cast<TimeUs>(m.cfg.imu.bias_rollback_s * 1e6));
    }
    // Selected after a time without any stream: the output is still the dead-reckoned one, and
    // whether the frame broke is only known at the stream's first output (emitOutput).
    if (m.selected < 0 && chosen >= 0) m.awaiting_output = true;
    if (chosen >= 0) {
      m.log.add(ResiliencyEvent{
          now_us, EventKind::Switch, m.cfg.streams[static_cast<std::size_t>(chosen)].name,
          StreamState::Healthy, StreamState::Healthy, "selected instead of " + from});
    } else {
      m.log.add(ResiliencyEvent{now_us, EventKind::Switch, "", StreamState::Failed,
                                StreamState::Failed, "no healthy stream left (was " + from + ")"});
      m.tm.release();
    }
    m.selected = chosen;
  }

  // IMU health and the attitude group.
  if (m.cfg.imu.enabled) {
    const ImuVote::Change c = m.imu_vote.evaluate(now_us, m.log);
    // Another IMU from now on: the filter's biases move by the pair's difference.
    if (c.changed) m.filter.changeImu(c.gyro_delta_rad_s, c.accel_delta_m_s2);
    m.imu_ok = m.imu_vote.ok();
  }

  // Quality vector: which fields some Healthy source still vouches for.
  QualityVector q;
  bool any_attitude = false, any_velocity = false, any_vz = false, any_height = false;
  int height_src = -1, velocity_src = -1, vz_src = -1;
  // The best-ranked Healthy stream that provides `field` becomes its source.
  const auto consider = [&](int& src, std::size_t i, Field field) {
    const StreamRuntime& s = m.streams[i];
    if ((s.cfg.provides & field) == 0) return;
    if (src < 0 || s.cfg.rank < m.streams[static_cast<std::size_t>(src)].cfg.rank)
      src = static_cast<int>(i);
  };
  // A velocity the stream itself says is this uncertain is not one to fly or dead-reckon on.
  const double max_var = m.cfg.max_velocity_sigma_m_s * m.cfg.max_velocity_sigma_m_s;
  const auto velocity_trusted = [&](const StreamRuntime& s) {
    return m.cfg.max_velocity_sigma_m_s <= 0.0 || !s.last.has_v_cov ||
           s.last.v_cov.diagonal().maxCoeff() <= max_var;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const StreamRuntime& s = m.streams[i];
    if (s.sup.state() != StreamState::Healthy || !s.has_sample) continue;
    any_attitude |= (s.cfg.provides & kAttitude) != 0;
    if (velocity_trusted(s)) {
      consider(velocity_src, i, kBodyVelocity);
      consider(vz_src, i, kVerticalVelocity);
    }
    consider(height_src, i, kHeight);
  }
  any_velocity = velocity_src >= 0;
  any_vz = any_velocity || vz_src >= 0;
  any_height = height_src >= 0;
  q.p = m.selected >= 0 && m.tm.initialized() && !m.awaiting_output;
  q.att = m.cfg.imu.enabled ? m.imu_ok : (q.p || any_attitude);
  q.vxy = q.p || any_velocity;
  q.vz = q.p || any_vz;
  q.gpz = q.p || any_height;
  if (!q.att) q = QualityVector{};  // without attitude nothing else can be used either
  m.state.quality = q;

  if (!q.p) {
    if (velocity_src >= 0)
      m.state.v_body = m.streams[static_cast<std::size_t>(velocity_src)].last.v_body;
    if (vz_src >= 0 && velocity_src < 0) {
      const auto& s = m.streams[static_cast<std::size_t>(vz_src)].last;
      m.state.v_body = m.state.q_world_body.conjugate() * Eigen::Vector3d(0, 0, s.vz_m_s);
    }
  }
  if (height_src >= 0) {
    m.state.height_m = m.streams[static_cast<std::size_t>(height_src)].last.height_m;
  } else if (q.p) {
    m.state.height_m = m.state.p_world.z();
  }
  m.state.height_measured = height_src >= 0;
  // The IMU group: bias-corrected rates and accelerations; without a trusted pose, the filter's
  // attitude (and its dead-reckoned position, flagged Bad) carry on.
  if (m.imu_ok && m.filter.initialized()) {
    const PoseImuFilter::Output& f = m.filter.output();
    m.state.omega_body = f.omega_body;
    m.state.a_body = f.a_body;
    m.state.alpha_body = f.alpha_body;
    if (q.p && m.cfg.imu_rate_output && f.stamp_us > m.state.stamp_us &&
        m.filterFresh(f.stamp_us)) {
      // The trusted output, propagated with the IMU to its latest sample (the filter is fed the
      // output itself, so it stays on it; not before it has fused one again after a time without
      // poses, when its own dead reckoning may be far from the re-anchored output).
      m.state.q_world_body = f.q_world_body;
      m.state.p_world = f.p_world;
      m.state.v_body = f.v_body;
      m.state.stamp_us = f.stamp_us;
    } else if (!q.p && m.state.valid) {
      // Dead reckoning (flagged Bad); the transform manager follows it so that a stream selected
      // again continues from here rather than from where the output last was. At rest on the
      // ground the position is pinned and the velocity zero. Else, with a velocity source, the
      // position integrates its measured velocity (an error that grows linearly, and none while
      // the vehicle stands still); without one, the velocity it had when the position was lost
      // decays to zero with dead_reckoning_decay_s: nothing measures it any more, the IMU-only
      // velocity runs away with the accelerometer bias, and a vehicle that lost every velocity
      // source is being brought to a stop, so the position moves at most v x decay time.
      const TimeUs stamp_us = std::max(m.state.stamp_us, f.stamp_us);
      if (m.dead_reckoning_since_us < 0) {
        m.dead_reckoning_since_us = stamp_us;
        m.dead_reckoning_v0_world = m.state.q_world_body * m.state.v_body;
      }
      m.state.q_world_body = f.q_world_body;
      Eigen::Vector3d v_world = Eigen::Vector3d::Zero();
      const double dt_s = toSeconds(stamp_us - m.state.stamp_us);
      if (m.filter.atRest()) {
        m.state.v_body.setZero();
      } else if (velocity_src >= 0) {
        v_world = f.q_world_body * m.state.v_body;
        m.state.p_world += v_world * dt_s;
      } else {
        const double since_s = toSeconds(stamp_us - m.dead_reckoning_since_us);
        v_world = m.dead_reckoning_v0_world * std::exp(-since_s / m.cfg.dead_reckoning_decay_s);
        m.state.p_world += v_world * dt_s;
        m.state.v_body = f.q_world_body.conjugate() * v_world;
      }
      m.state.stamp_us = stamp_us;
      // The motion counts as tracked at rest, with a velocity source, and without one only while
      // the decaying velocity still means something: a stream selected again after longer blind
      // dead reckoning breaks the frame (HeroState::frame_breaks).
      const bool blind =
          !m.filter.atRest() && velocity_src < 0 &&
          toSeconds(stamp_us - m.dead_reckoning_since_us) > m.cfg.dead_reckoning_decay_s;
      if (!blind) {
        if (m.tracked_us >= 0 && toSeconds(stamp_us - m.tracked_us) > kMaxUntrackedS)
          m.untracked_gap = true;
        m.tracked_us = stamp_us;
      }
      m.tm.follow(StampedPose{stamp_us, m.state.p_world, f.q_world_body}, v_world);
    }
  }

  if (q.p) m.dead_reckoning_since_us = -1;
  m.state.selected = m.selected;
  for (std::size_t i = 0; i < n; ++i) m.state.streams[i] = m.streams[i].sup.status();
  if (!m.state.valid) m.state.stamp_us = now_us;
  return m.state;
}

const HeroState& ResiliencyLogic::state() const {
  return impl_->state;
}
void ResiliencyLogic::setAtRest(bool at_rest) {
  impl_->filter.setAtRest(at_rest);
}

const StreamFrame& ResiliencyLogic::streamFrame(int stream) const {
  return impl_->frames.frame(stream);
}
std::span<const ResiliencyEvent> ResiliencyLogic::events() const {
  return impl_->log.events;
}
void ResiliencyLogic::clearEvents() {
  impl_->log.events.clear();
}
std::span<const ReinitRequest> ResiliencyLogic::reinitRequests() const {
  return impl_->log.requests;
}
void ResiliencyLogic::clearReinitRequests() {
  impl_->log.requests.clear();
}

}  // namespace hero::estimation
