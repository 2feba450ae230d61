#include <cstdio>
#include <cstdlib>
#include <optional>

#include "apps/hero/arguments.hpp"
#include "apps/hero/commands.hpp"
#include "apps/hero/stop_signal.hpp"
#include "apps/replay/replay_config.hpp"
#include "apps/replay/replay_report.hpp"
#include "apps/replay/replay_runner.hpp"

namespace hero::app {

int replayCommand(const std::vector<std::string>& args) {
  const Arguments parsed("replay", args, {"--out", "--data-dir"}, {"--quiet"});
  if (!parsed.ok()) {
    std::fprintf(stderr, "%s\n", parsed.error().c_str());
    return 2;
  }
  const std::optional<std::string> config_path = parsed.positional();
  const std::optional<std::string> out_dir = parsed.value("--out");
  std::optional<std::string> data_dir = parsed.value("--data-dir");
  const bool quiet = parsed.has("--quiet");
  if (!config_path || !out_dir) {
    std::fputs("usage: hero replay CONFIG.yaml --out DIR [--data-dir DIR] [--quiet]\n", stderr);
    return 2;
  }
  if (!data_dir) {
    if (const char* env = std::getenv("HERO_DATA_DIR"); env != nullptr && *env != '\0')
      data_dir = env;
  }

  // From here SIGINT / SIGTERM end the replay at its next message with a complete run folder.
  const StopOnSignal stop;
  const replay::ReplayConfig config = replay::loadReplayConfig(*config_path, data_dir);
  if (!quiet) std::fprintf(stderr, "hero replay: reading %zu streams\n", config.streams.size());
  const replay::ReplayInputs inputs = replay::loadReplayInputs(config);
  for (std::size_t i = 0; i < inputs.files.size(); ++i) {
    const std::string note = estimation::duplicatesNote(inputs.files[i], config.streams[i].file);
    if (!quiet && !note.empty()) std::fprintf(stderr, "hero replay: %s\n", note.c_str());
  }
  const replay::ReplayResult result = replay::runReplay(
      config, inputs,
      [&](double f) {
        if (!quiet) std::fprintf(stderr, "\rhero replay: %3.0f%%", 100.0 * f);
      },
      stop.flag());
  if (!quiet) std::fputs("\n", stderr);
  replay::writeReplayReport(config, result, *out_dir);
  replay::writeDerivedRecordings(config, inputs, *out_dir);

  if (!quiet) {
    int detected = 0;
    for (const auto& d : result.detections) detected += d.latency_s().has_value();
    std::printf(
        "output: %zu poses, ATE %s m, %d switches, %d re-init requests, max switch jump %.4f m\n",
        result.output.size(),
        result.output_ate_rmse_m ? std::to_string(*result.output_ate_rmse_m).c_str() : "n/a",
        result.switches, result.reinit_requests, result.max_switch_jump_m);
    std::printf("faults: %d of %zu detected\n", detected, result.detections.size());
    if (result.followed_stream >= 0 && result.followed_ate_rmse_m &&
        result.median_stream_ate_rmse_m) {
      std::printf(
          "followed %s longest; the followed streams' ATE %.6f m, median stream ATE %.6f m\n",
          result.streams[static_cast<std::size_t>(result.followed_stream)].name.c_str(),
          *result.followed_ate_rmse_m, *result.median_stream_ate_rmse_m);
    }
    std::printf("wrote %s/{output.tum,events.csv,summary.json}\n", out_dir->c_str());
  }
  if (result.stop_request != 0) {
    std::fprintf(stderr, "hero replay: stopped by %s; the run folder %s is complete\n",
                 stopRequestName(result.stop_request).c_str(), out_dir->c_str());
    return 128 + result.stop_request;
  }
  return 0;
}

}  // namespace hero::app
