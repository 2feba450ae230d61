#include "apps/replay/replay_report.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "estimation/recorded/tum.hpp"

namespace hero::replay {
namespace {

nlohmann::json optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string csvQuoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::ofstream openForWrite(const std::filesystem::path& p) {
  std::ofstream out(p);
  if (!out) throw std::runtime_error(p.string() + ": cannot write");
  return out;
}

}  // namespace

std::string summaryJson(const ReplayConfig& config, const ReplayResult& r) {
  nlohmann::json j;
  j["config"] = config.source;
  // Only a replay stopped early has the key: what stopped it.
  if (r.stop_request != 0) j["interrupted"] = stopRequestName(r.stop_request);
  j["duration_s"] = toSeconds(r.end_us - r.start_us);
  j["output"] = {
      {"ate_rmse_m", optional(r.output_ate_rmse_m)},
      {"max_switch_jump_m",
       config.ground_truth ? nlohmann::json(r.max_switch_jump_m) : nlohmann::json(nullptr)},
      {"max_switch_step_error_vs_gt_m", config.ground_truth
                                            ? nlohmann::json(r.max_switch_step_error_vs_gt_m)
                                            : nlohmann::json(nullptr)},
      {"step_error_p99_m",
       config.ground_truth ? nlohmann::json(r.step_error_p99_m) : nlohmann::json(nullptr)},
      {"anchor_steps", r.anchor_steps},
      {"switches", r.switches},
      {"reinit_requests", r.reinit_requests},
      {"samples", r.output.size()},
      {"followed_stream",
       r.followed_stream >= 0
           ? nlohmann::json(r.streams[static_cast<std::size_t>(r.followed_stream)].name)
           : nlohmann::json(nullptr)},
      {"followed_streams_ate_rmse_m", optional(r.followed_ate_rmse_m)},
      {"median_stream_ate_rmse_m", optional(r.median_stream_ate_rmse_m)},
  };
  j["streams"] = nlohmann::json::array();
  for (const auto& s : r.streams) {
    j["streams"].push_back({{"name", s.name},
                            {"ate_rmse_m", optional(s.ate_rmse_m)},
                            {"ate_over_output_m", optional(s.ate_over_output_m)},
                            {"healthy_fraction", s.healthy_fraction},
                            {"samples", s.samples},
                            {"delivered", s.delivered},
                            {"resets", s.resets},
                            {"reinit_requests", s.reinit_requests},
                            {"final_state", s.final_state},
                            {"selected_s", s.selected_s},
                            {"file_format", s.format},
                            {"time_unit", s.time_unit},
                            {"duplicates_dropped", s.duplicates_dropped},
                            {"body_frame", s.body_frame},
                            {"world_frame", s.world_frame},
                            {"tilt_deg", s.tilt_deg},
                            {"body_rotation_deg", s.body_rotation_deg}});
  }
  j["detections"] = nlohmann::json::array();
  for (const auto& d : r.detections) {
    j["detections"].push_back(
        {{"stream", d.stream},
         {"type", toString(d.fault.type)},
         {"start_s", d.fault.start_s},
         {"duration_s", d.fault.duration_s},
         {"magnitude", d.fault.magnitude},
         {"detected", d.latency_s().has_value()},
         {"latency_s", optional(d.latency_s())},
         {"check", d.check.empty() ? nlohmann::json(nullptr) : nlohmann::json(d.check)}});
  }
  return j.dump(2) + "\n";
}

void writeDerivedRecordings(const ReplayConfig& config, const ReplayInputs& inputs,
                            const std::string& dir) {
  namespace fs = std::filesystem;
  for (std::size_t i = 0; i < config.streams.size() && i < inputs.derived_text.size(); ++i) {
    if (!config.streams[i].derive) continue;
    const fs::path folder = fs::path(dir) / "derived";
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw std::runtime_error(folder.string() + ": cannot create: " + ec.message());
    const fs::path file =
        folder / (config.resiliency.streams[i].name + derivedExtension(*config.streams[i].derive));
    auto out = openForWrite(file);
    out << inputs.derived_text[i];
    if (!out) throw std::runtime_error(file.string() + ": write failed");
  }
}

void writeReplayReport(const ReplayConfig& config, const ReplayResult& r, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create output folder: " + ec.message());
  {
    auto out = openForWrite(fs::path(dir) / "output.tum");
    out << "# timestamp[s] x y z qx qy qz qw  (HeRO output, frame of the first selected stream)\n";
    estimation::writeTum(out, r.output);
  }
  {
    auto out = openForWrite(fs::path(dir) / "events.csv");
    out << "t_s,kind,stream,from,to,reason\n" << std::fixed << std::setprecision(6);
    for (const auto& e : r.events) {
      out << toSeconds(e.stamp_us) << ',' << estimation::toString(e.kind) << ',' << e.stream << ','
          << estimation::toString(e.from) << ',' << estimation::toString(e.to) << ','
          << csvQuoted(e.reason) << '\n';
    }
  }
  auto out = openForWrite(fs::path(dir) / "summary.json");
  out << summaryJson(config, r);
  if (!out) throw std::runtime_error((fs::path(dir) / "summary.json").string() + ": write failed");
}

}  // namespace hero::replay
