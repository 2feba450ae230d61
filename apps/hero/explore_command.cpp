#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "apps/explore/explore_mission.hpp"
#include "apps/explore/explore_report.hpp"
#include "apps/explore/explore_runner.hpp"
#include "apps/hero/arguments.hpp"
#include "apps/hero/commands.hpp"
#include "apps/hero/stop_signal.hpp"
#include "mobility_services/service_requirements.hpp"

namespace hero::app {

int exploreCommand(const std::vector<std::string>& args) {
  const auto parsed = runArguments("explore", args);
  if (!parsed) return 2;
  // From here SIGINT / SIGTERM end the run at its next step with a complete run folder.
  const StopOnSignal stop;
  const bool quiet = parsed->quiet;
  const std::string& out = parsed->out;
  explore::ExploreMission mission = explore::loadExploreMission(parsed->mission);
  if (parsed->seed) mission.sim.seed = *parsed->seed;
  if (!quiet)
    std::fprintf(stderr, "hero explore: loading world %s\n", mission.sim.world_path.c_str());
  const sim::MineWorld world = sim::MineWorld::load(mission.sim.world_path);
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);

  // The only wall clock of a run: how long it took, for the user.
  const auto wall_start = std::chrono::steady_clock::now();
  explore::ExploreRun run(mission, world, {dir / "tree.btlog", dir / "run.lcmlog"});
  run.runToEnd(
      [&](const explore::ExploreRun& r) {
        if (quiet) return;
        const estimation::HeroState& hero = r.estimate();
        const std::string action = r.runningAction();
        std::fprintf(
            stderr, "\rhero explore: %6.1f s  best %-12s  %-14s  map %7.1f m3 free   ",
            static_cast<double>(r.now()) * 1e-6,
            std::string(mobility::toString(mobility::availableServices(hero.quality).best)).c_str(),
            action.empty() ? "-" : action.c_str(),
            static_cast<double>(r.stack().map().counts().free_voxels) * 0.008);
      },
      stop.flag());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!quiet) std::fputs("\n", stderr);
  const explore::ExploreResult result = run.result();
  explore::writeExploreReport(mission, result, out);
  run.saveMap((dir / "map.bt").string());

  if (!quiet) {
    std::printf("%s: %.1f s simulated in %.2f s (%.0fx real time), %llu ticks\n",
                mission.sim.name.c_str(), result.sim_time_s, wall_s,
                wall_s > 0 ? result.sim_time_s / wall_s : 0.0,
                static_cast<unsigned long long>(result.ticks));
    std::printf(
        "tree %s%s, crashed: %s, landed: %s, take-offs %d, touchdowns %zu, recoveries %d\n",
        result.tree_status.c_str(),
        result.tree_end_s ? (" at " + std::to_string(*result.tree_end_s) + " s").c_str() : "",
        result.crashed ? "YES" : "no", result.landed ? "yes" : "no", result.takeoffs,
        result.touchdowns.size(), result.recoveries);
    for (const auto& [action, seconds] : result.action_seconds) {
      std::printf("  %-16s %7.1f s\n", action.c_str(), seconds);
    }
    std::printf(
        "map: %.1f m3 free (%.1f%% of it truly free), flown %.1f m, farthest %.1f m from "
        "the start, max position error %.3f m\n",
        result.map_free_m3, 100.0 * result.map_free_true_fraction, result.path_length_m,
        result.max_distance_from_start_m, result.max_position_error_m);
    std::printf(
        "switches %d, re-init requests %d (%d from the tree); wrote "
        "%s/{summary.json,state.csv,events.csv,report.svg,map.bt,tree.btlog,run.lcmlog}\n",
        result.switches, result.reinit_requests, result.tree_reinit_requests, out.c_str());
  }
  if (!result.tree_error.empty()) {
    std::fprintf(stderr, "hero explore: the tree stopped with an error: %s\n",
                 result.tree_error.c_str());
  }
  if (result.stop_request != 0) {
    std::fprintf(stderr, "hero explore: stopped by %s at %.1f s; the run folder %s is complete\n",
                 stopRequestName(result.stop_request).c_str(), result.sim_time_s, out.c_str());
    return 128 + result.stop_request;
  }
  if (result.crashed) return 1;
  return result.tree_status == "SUCCESS" ? 0 : 3;
}

}  // namespace hero::app
