#include "apps/replay/replay_runner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "apps/replay/replayed_stream.hpp"
#include "estimation/frames/sensor_to_body.hpp"
#include "estimation/recorded/euroc_imu.hpp"
#include "estimation/recorded/recorded_data_error.hpp"
#include "estimation/recorded/trajectory_evaluation.hpp"
#include "estimation/recorded/tum.hpp"
#include "estimation/resiliency_logic.hpp"

namespace hero::replay {

using namespace hero::estimation;

ReplayInputs loadReplayInputs(const ReplayConfig& config) {
  ReplayInputs in;
  for (std::size_t i = 0; i < config.streams.size(); ++i) {
    const ReplayStreamSpec& s = config.streams[i];
    TrajectoryFile file = readTrajectoryFile(s.file, s.read);
    in.recordings.push_back(file.poses);
    std::string derived;
    if (s.derive) {
      // Read back what the derived algorithm wrote, through the same reader as any file.
      derived = deriveRecordingText(file.poses, *s.derive);
      std::istringstream text(derived);
      file = readTrajectory(
          text, s.file + " (as stream '" + config.resiliency.streams[i].name + "' publishes it)",
          s.read);
    }
    if (file.poses.size() < 2) throw RecordedDataError(s.file, "fewer than two poses");
    in.streams.push_back(file.poses);
    in.derived_text.push_back(std::move(derived));
    in.files.push_back(std::move(file));
  }
  if (config.imu) in.imu = readEurocImuFile(*config.imu);
  if (config.ground_truth) in.ground_truth = readTrajectoryFile(*config.ground_truth).poses;
  return in;
}

namespace {

constexpr TimeUs kGtMaxGapUs = 20'000;
constexpr TimeUs kDetectionGraceUs =
    5'000'000;  // a detection must come within this of the fault's end

struct Message {
  TimeUs stamp_us;
  int source;  // stream index, or -1 for the IMU
  std::size_t index;
};

bool isDetection(const ResiliencyEvent& e) {
  return e.kind == EventKind::CheckFailed || e.kind == EventKind::Rejected;
}

std::string checkName(const std::string& reason) {
  const auto colon = reason.find(':');
  return colon == std::string::npos ? reason : reason.substr(0, colon);
}

// The motion the stream published between t0 and the output pose `out` (its sample at out's stamp),
// mapped into the output frame; nothing when it has no pose at t0 in the same frame.
template <typename Published>
std::optional<Eigen::Vector3d> sourceMotion(const std::vector<Published>& pub, TimeUs t0,
                                            const StampedPose& out) {
  const auto after = std::lower_bound(pub.begin(), pub.end(), out.stamp_us,
                                      [](const Published& p, TimeUs t) { return p.stamp_us < t; });
  if (after == pub.end() || after->stamp_us != out.stamp_us) return std::nullopt;
  const auto hi = std::lower_bound(pub.begin(), after, t0,
                                   [](const Published& p, TimeUs t) { return p.stamp_us < t; });
  if (hi == pub.begin() && hi->stamp_us != t0) return std::nullopt;
  const auto lo = hi->stamp_us == t0 ? hi : hi - 1;
  if (lo->reset != after->reset || hi->reset != after->reset) return std::nullopt;
  const StampedPose a = interpolatePose(StampedPose{lo->stamp_us, lo->p, lo->q},
                                        StampedPose{hi->stamp_us, hi->p, hi->q}, t0);
  const Eigen::Quaterniond to_out = out.q * after->q.conjugate();
  return to_out * (after->p - a.p);
}

}  // namespace

ReplayResult runReplay(const ReplayConfig& config, const ReplayInputs& inputs,
                       const std::function<void(double)>& progress, const StopFlag* stop) {
  if (inputs.streams.size() != config.resiliency.streams.size()) {
    throw std::invalid_argument("runReplay: inputs do not match the configured streams");
  }
  const std::size_t n = inputs.streams.size();
  ReplayResult r;

  // The replay spans the recorded odometry; IMU messages outside it are left out.
  std::vector<Message> messages;
  TimeUs start = inputs.streams[0].front().stamp_us;
  TimeUs end = inputs.streams[0].back().stamp_us;
  for (std::size_t i = 0; i < n; ++i) {
    start = std::min(start, inputs.streams[i].front().stamp_us);
    end = std::max(end, inputs.streams[i].back().stamp_us);
    for (std::size_t k = 0; k < inputs.streams[i].size(); ++k) {
      messages.push_back(Message{inputs.streams[i][k].stamp_us, static_cast<int>(i), k});
    }
  }
  if (config.resiliency.imu.enabled) {
    for (std::size_t k = 0; k < inputs.imu.size(); ++k) {
      const TimeUs t = inputs.imu[k].stamp_us;
      if (t >= start && t <= end) messages.push_back(Message{t, -1, k});
    }
  }
  std::stable_sort(messages.begin(), messages.end(), [](const Message& a, const Message& b) {
    return a.stamp_us != b.stamp_us ? a.stamp_us < b.stamp_us : a.source < b.source;
  });
  r.start_us = start;
  r.end_us = messages.back().stamp_us;

  std::vector<ReplayedStream> streams;
  for (std::size_t i = 0; i < n; ++i) {
    streams.emplace_back(inputs.streams[i], config.streams[i].faults, start, config.reinit_delay_s,
                         config.pose_sigma_m, config.pose_sigma_rad);
  }

  ResiliencyLogic logic(config.resiliency);
  std::vector<double> healthy_s(n, 0.0);
  std::vector<double> selected_s(n, 0.0);
  std::vector<std::size_t> delivered(n, 0);
  std::vector<std::uint32_t> requests(n, 0);
  std::vector<bool> anchor_step;  // parallel to r.output
  std::vector<int> source;        // selected stream of each output pose
  // What each stream published, in its own frame, to measure the motion it saw at a switch.
  struct Published {
    TimeUs stamp_us;
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    std::uint32_t reset;
  };
  std::vector<std::vector<Published>> published(n);
  std::uint32_t reanchors = 0;
  TimeUs last_update = start;

  for (std::size_t m = 0; m < messages.size(); ++m) {
    if (stop != nullptr && *stop != 0) {
      // Stopped early: the figures cover the messages replayed so far.
      r.stop_request = *stop;
      r.end_us = m > 0 ? messages[m - 1].stamp_us : start;
      break;
    }
    const Message& msg = messages[m];
    if (msg.source < 0) {
      logic.addImu(inputs.imu[msg.index]);
    } else {
      const auto i = static_cast<std::size_t>(msg.source);
      if (const auto sample = streams[i].deliver(msg.index)) {
        ++delivered[i];
        if (logic.addOdometry(msg.source, *sample)) {
          // The body's motion as the stream saw it (its declared sensor pose converted).
          OdometrySample body = *sample;
          const StreamConfig& sc = config.resiliency.streams[i];
          if (sc.has_sensor_to_body) expressInBody(sc.sensor_to_body, body);
          published[i].push_back(
              Published{body.stamp_us, body.p_world, body.q_world_body, body.reset_counter});
        }
      }
    }
    const HeroState& st = logic.update(msg.stamp_us);

    const double dt = toSeconds(msg.stamp_us - last_update);
    for (std::size_t i = 0; i < n; ++i) {
      if (st.streams[i].state == StreamState::Healthy) healthy_s[i] += dt;
    }
    if (st.selected >= 0) selected_s[static_cast<std::size_t>(st.selected)] += dt;
    last_update = msg.stamp_us;

    for (const auto& e : logic.events()) {
      r.events.push_back(e);
    }
    logic.clearEvents();
    for (const auto& q : logic.reinitRequests()) {
      const int i = logic.streamIndex(q.stream);
      streams[static_cast<std::size_t>(i)].requestReinit(q.stamp_us);
      ++requests[static_cast<std::size_t>(i)];
      r.requests.push_back(q);
    }
    logic.clearReinitRequests();

    if (st.valid && (r.output.empty() || st.stamp_us > r.output.back().stamp_us)) {
      r.output.push_back(StampedPose{st.stamp_us, st.p_world, st.q_world_body});
      anchor_step.push_back(st.reanchors != reanchors && r.output.size() > 1);
      // The output pose comes from the sample just given, when its stamp is that sample's.
      source.push_back(msg.source >= 0 && st.stamp_us == msg.stamp_us ? msg.source : st.selected);
      reanchors = st.reanchors;
    }
    if (progress && (m % 20000 == 0 || m + 1 == messages.size())) {
      progress(static_cast<double>(m + 1) / static_cast<double>(messages.size()));
    }
  }

  // Streams.
  const HeroState& final_state = logic.state();
  std::vector<std::optional<PositionYawAlignment>> alignments(n);
  for (std::size_t i = 0; i < n; ++i) {
    StreamFigures f;
    f.name = config.resiliency.streams[i].name;
    f.samples = inputs.streams[i].size();
    f.delivered = delivered[i];
    f.resets = streams[i].resets();
    f.reinit_requests = requests[i];
    f.final_state = toString(final_state.streams[i].state);
    const double span =
        toSeconds(inputs.streams[i].back().stamp_us - inputs.streams[i].front().stamp_us);
    f.healthy_fraction = span > 0 ? std::min(1.0, healthy_s[i] / span) : 0.0;
    f.selected_s = selected_s[i];
    const auto& recording = i < inputs.recordings.size() ? inputs.recordings[i] : inputs.streams[i];
    if (!inputs.ground_truth.empty()) {
      f.ate_rmse_m = ateRmse(recording, inputs.ground_truth, kGtMaxGapUs).rmse_m;
      if (r.output.size() >= 3) {
        std::vector<StampedPose> during;
        for (const StampedPose& p : recording) {
          if (p.stamp_us >= r.output.front().stamp_us && p.stamp_us <= r.output.back().stamp_us)
            during.push_back(p);
        }
        if (during.size() >= 3) {
          const AteResult ate = ateRmse(during, inputs.ground_truth, kGtMaxGapUs);
          f.ate_over_output_m = ate.rmse_m;
          alignments[i] = ate.alignment;
        }
      }
    }
    if (i < inputs.files.size()) {
      f.format = std::string(formatName(inputs.files[i].format));
      f.time_unit = std::string(timeUnitName(inputs.files[i].time_unit));
      f.duplicates_dropped = inputs.files[i].duplicates_dropped;
    }
    const StreamFrame& frame = logic.streamFrame(static_cast<int>(i));
    f.body_frame = toString(frame.body);
    f.world_frame = toString(frame.world);
    f.tilt_deg = frame.tilt_rad * 180.0 / M_PI;
    f.body_rotation_deg = Eigen::AngleAxisd(frame.q_body_fix).angle() * 180.0 / M_PI;
    r.streams.push_back(f);
  }
  // The stream followed longest, and the median stream, by the ATE of their recordings.
  std::vector<double> ates;
  for (std::size_t i = 0; i < n; ++i) {
    if (r.streams[i].ate_over_output_m) ates.push_back(*r.streams[i].ate_over_output_m);
    if (selected_s[i] > 0.0 &&
        (r.followed_stream < 0 ||
         selected_s[i] > selected_s[static_cast<std::size_t>(r.followed_stream)]))
      r.followed_stream = static_cast<int>(i);
  }
  // What the selection alone would have given: at each output pose, the error of the recording of
  // the stream it followed then (each aligned as for its own ATE).
  double sum2 = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < r.output.size(); ++k) {
    if (source[k] < 0 || !alignments[static_cast<std::size_t>(source[k])]) continue;
    const auto i = static_cast<std::size_t>(source[k]);
    const auto& recording = i < inputs.recordings.size() ? inputs.recordings[i] : inputs.streams[i];
    const auto own = sampleTrajectory(recording, r.output[k].stamp_us, kGtMaxGapUs);
    const auto gt = sampleTrajectory(inputs.ground_truth, r.output[k].stamp_us, kGtMaxGapUs);
    if (!own || !gt) continue;
    sum2 += (alignments[i]->apply(own->p) - gt->p).squaredNorm();
    ++count;
  }
  if (count > 0) r.followed_ate_rmse_m = std::sqrt(sum2 / static_cast<double>(count));
  if (!ates.empty()) {
    std::sort(ates.begin(), ates.end());
    const std::size_t h = ates.size() / 2;
    r.median_stream_ate_rmse_m = ates.size() % 2 ? ates[h] : 0.5 * (ates[h - 1] + ates[h]);
  }

  // Detections: the first failed check on the stream after the fault first acted.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < streams[i].faults().size(); ++k) {
      Detection d;
      d.stream = config.resiliency.streams[i].name;
      d.fault = streams[i].faults()[k];
      d.first_affected_us = streams[i].firstAffected(k);
      if (d.first_affected_us) {
        const TimeUs fault_end = start + fromSeconds(d.fault.start_s + d.fault.duration_s);
        for (const auto& e : r.events) {
          if (e.stream == d.stream && isDetection(e) && e.stamp_us >= *d.first_affected_us &&
              e.stamp_us <= fault_end + kDetectionGraceUs) {
            d.detected_us = e.stamp_us;
            d.check = checkName(e.reason);
            break;
          }
        }
      }
      r.detections.push_back(d);
    }
  }

  // Output: ATE, switch continuity against the true motion in the same step.
  int selections = 0;
  for (const auto& e : r.events) selections += (e.kind == EventKind::Switch && !e.stream.empty());
  r.switches = std::max(0, selections - 1);
  r.reinit_requests = static_cast<int>(r.requests.size());
  if (!inputs.ground_truth.empty() && r.output.size() >= 3) {
    const AteResult ate = ateRmse(r.output, inputs.ground_truth, kGtMaxGapUs);
    r.output_ate_rmse_m = ate.rmse_m;
    const Eigen::Matrix3d R = ate.alignment.R();
    std::vector<double> ordinary;
    for (std::size_t k = 1; k < r.output.size(); ++k) {
      const auto g0 = sampleTrajectory(inputs.ground_truth, r.output[k - 1].stamp_us, kGtMaxGapUs);
      const auto g1 = sampleTrajectory(inputs.ground_truth, r.output[k].stamp_us, kGtMaxGapUs);
      if (!g0 || !g1) continue;
      const double err = (R * (r.output[k].p - r.output[k - 1].p) - (g1->p - g0->p)).norm();
      if (anchor_step[k]) {
        r.max_switch_step_error_vs_gt_m = std::max(r.max_switch_step_error_vs_gt_m, err);
        const auto own = source[k] < 0
                             ? std::nullopt
                             : sourceMotion(published[static_cast<std::size_t>(source[k])],
                                            r.output[k - 1].stamp_us, r.output[k]);
        r.max_switch_jump_m = std::max(
            r.max_switch_jump_m, own ? (r.output[k].p - r.output[k - 1].p - *own).norm() : err);
        ++r.anchor_steps;
      } else {
        ordinary.push_back(err);
      }
    }
    if (!ordinary.empty()) {
      const std::size_t at =
          static_cast<std::size_t>(0.99 * static_cast<double>(ordinary.size() - 1));
      std::nth_element(ordinary.begin(), ordinary.begin() + static_cast<long>(at), ordinary.end());
      r.step_error_p99_m = ordinary[at];
    }
  }
  return r;
}

}  // namespace hero::replay
