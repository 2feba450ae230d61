#include <chrono>
#include <cstdio>

#include "apps/fly/fly_mission.hpp"
#include "apps/fly/fly_report.hpp"
#include "apps/fly/fly_runner.hpp"
#include "apps/hero/arguments.hpp"
#include "apps/hero/commands.hpp"
#include "apps/hero/stop_signal.hpp"

namespace hero::app {

int flyCommand(const std::vector<std::string>& args) {
  const auto parsed = runArguments("fly", args);
  if (!parsed) return 2;
  // From here SIGINT / SIGTERM end the flight at its next step with a complete run folder.
  const StopOnSignal stop;
  const bool quiet = parsed->quiet;
  const std::string& out = parsed->out;
  fly::FlyMission mission = fly::loadFlyMission(parsed->mission);
  if (parsed->seed) mission.seed = *parsed->seed;
  if (!quiet) std::fprintf(stderr, "hero fly: loading world %s\n", mission.world_path.c_str());
  const sim::MineWorld world = sim::MineWorld::load(mission.world_path);

  // The only wall clock of a run: how long it took, for the user.
  const auto wall_start = std::chrono::steady_clock::now();
  fly::FlyRun run(mission, world);
  run.runToEnd(
      [&](double f) {
        if (!quiet) {
          std::fprintf(stderr, "\rhero fly: %5.1f s simulated (%3.0f%% of max_duration_s)",
                       static_cast<double>(run.now()) * 1e-6, 100.0 * f);
        }
      },
      stop.flag());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!quiet) std::fputs("\n", stderr);
  const fly::FlyResult result = run.result();
  fly::writeFlyReport(mission, result, out);

  if (!quiet) {
    std::printf("%s: %.1f s simulated in %.2f s (%.0fx real time)\n", mission.name.c_str(),
                result.sim_time_s, wall_s, wall_s > 0 ? result.sim_time_s / wall_s : 0.0);
    for (const auto& s : result.segments) {
      std::printf("  %-20s %6.1f-%6.1f s  %s", s.label.c_str(), s.start_s, s.end_s,
                  s.completed ? "done     " : "NOT DONE ");
      if (!s.tracked.empty()) {
        std::printf("  %s error rms %.3f max %.3f", s.tracked.c_str(), s.rms_error, s.max_error);
      }
      std::printf("\n");
    }
    std::printf("crashed: %s, landed: %s, touchdown %s, max position error %.3f m\n",
                result.crashed ? "YES" : "no", result.landed ? "yes" : "no",
                result.last_touchdown
                    ? (std::to_string(result.last_touchdown->vertical_speed_m_s) + " m/s").c_str()
                    : "none",
                result.max_position_error_m);
    std::printf("switches %d, re-init requests %d; wrote %s/{summary.json,state.csv,events.csv}\n",
                result.switches, result.reinit_requests, out.c_str());
  }
  if (result.stop_request != 0) {
    std::fprintf(stderr, "hero fly: stopped by %s at %.1f s; the run folder %s is complete\n",
                 stopRequestName(result.stop_request).c_str(), result.sim_time_s, out.c_str());
    return 128 + result.stop_request;
  }
  return result.crashed ? 1 : 0;
}

}  // namespace hero::app
