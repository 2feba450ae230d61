// `hero`: the HeRO command-line program. This is the edge where files, clocks and processes are
// wired to the pure components.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "apps/hero/commands.hpp"

namespace {

void usage(std::FILE* to) {
  std::fputs(
      "usage: hero <command> [options]\n"
      "\n"
      "commands:\n"
      "  replay CONFIG.yaml --out DIR [--data-dir DIR] [--quiet]\n"
      "      Run the resiliency logic over recorded odometry (TUM files, EuRoC IMU) with the\n"
      "      configured faults; write DIR/output.tum, DIR/events.csv and DIR/summary.json.\n"
      "      --data-dir (or HERO_DATA_DIR) is where relative data paths of the config live.\n"
      "  fly MISSION.yaml --out DIR [--seed N] [--quiet]\n"
      "      Fly a scripted list of setpoints (take-off, waypoints, velocity, hover, altitude\n"
      "      hold, landings) in a simulated mine with emulated odometry and the resiliency logic\n"
      "      in the loop; write DIR/summary.json, DIR/state.csv and DIR/events.csv. Exit code 1\n"
      "      when the vehicle crashed.\n"
      "  explore MISSION.yaml --out DIR [--seed N] [--quiet]\n"
      "      Fly a mission tree (trees/mine_exploration.xml) in a simulated mine on the real\n"
      "      mobility services: LiDAR mapping, frontier exploration, local behaviors, landings,\n"
      "      re-initialisation and resume, with emulated odometry and the resiliency logic in\n"
      "      the loop; write DIR/summary.json, state.csv, events.csv, map.bt and tree.btlog.\n"
      "      Exit code 1 when the vehicle crashed, 3 when the tree did not succeed (landed\n"
      "      for good, max_duration_s reached, or a tick error).\n"
      "  campaign CAMPAIGN.yaml --out DIR [-j N] [--quiet]\n"
      "      Expand a campaign (explore missions x stacks x seeds, faults drawn per seed) into\n"
      "      runs, make them with N worker processes (each an ordinary `hero explore`), and\n"
      "      write DIR/campaign.json and DIR/campaign.md. Ctrl-C stops the runs and reports\n"
      "      the finished ones.\n"
      "  campaign plan CAMPAIGN.yaml --out DIR\n"
      "      Write the expansion only: DIR/plan.json, DIR/runs/<id>/mission.yaml and\n"
      "      DIR/commands.txt (one shell command per run, for GNU parallel or a job array).\n"
      "  campaign report DIR\n"
      "      Aggregate the finished run folders of DIR/plan.json into DIR/campaign.json and\n"
      "      DIR/campaign.md.\n"
      "  export-map WORLD.yaml --out MAP.bt [--resolution M] [--wall-thickness M] [--quiet]\n"
      "      Write the ground-truth occupancy of a simulated mine (missions/worlds/*.yaml) as an\n"
      "      OctoMap .bt file: free space free, a shell of rock occupied (default 0.2 m voxels,\n"
      "      0.4 m of wall), deeper rock unknown.\n"
      "  help\n"
      "      This text.\n",
      to);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    usage(stderr);
    return 2;
  }
  const std::string& command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "replay") return hero::app::replayCommand(rest);
    if (command == "fly") return hero::app::flyCommand(rest);
    if (command == "explore") return hero::app::exploreCommand(rest);
    if (command == "campaign") return hero::app::campaignCommand(rest);
    if (command == "export-map") return hero::app::exportMapCommand(rest);
    if (command == "help" || command == "--help" || command == "-h") {
      usage(stdout);
      return 0;
    }
    std::fprintf(stderr, "hero: unknown command '%s'\n\n", command.c_str());
    usage(stderr);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hero %s: %s\n", command.c_str(), e.what());
    return 1;
  }
}
