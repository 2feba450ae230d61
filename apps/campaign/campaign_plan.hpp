#pragma once
// The expansion of a campaign into runs: one per (mission, seed, stack), each an ordinary
// `hero explore` run of a generated mission file (the base mission with only the stack's streams
// and the seed's faults merged into its environment, every path absolute), so that a run is
// exactly one command line. The plan is written as DIR/plan.json, DIR/runs/<id>/mission.yaml and
// DIR/commands.txt (docs/hero_campaign.md) and read back by the report.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "apps/campaign/campaign_spec.hpp"
#include "apps/campaign/fault_draw.hpp"
#include "sim/odometry/emulated_stream.hpp"

namespace hero::campaign {

// What the plan and the report need of one emulated stream of a base mission.
struct StreamInfo {
  std::string name;
  std::string kind;  // vio, lio, flow
  // How the emulated stream degrades and fails (docs/sim_odometry.md): the report derives from it
  // which faults a stream is expected to lose tracking in. Only the thresholds plan.json keeps
  // are read back (dust, light, texture, the qualities, max_sensor_gap_s).
  sim::EmulatedFailure failure;
  std::string
      imu;  // vio, lio: the IMU it integrates (an IMU outage hits it when it stops that one)
};

// One base mission, as far as the campaign cares.
struct MissionInfo {
  std::string file;   // absolute
  std::string name;   // its `name`
  std::string world;  // absolute
  std::string tree;   // absolute
  // The world pose of the mission frame's origin (the body origin resting at the start).
  Eigen::Vector3d start_world = Eigen::Vector3d::Zero();
  double start_yaw_rad = 0.0;
  std::vector<StreamInfo> streams;
  // The IMUs HeRO's vote reads (resiliency.imu.sources; the vehicle's first IMU when it names
  // none): with all of them stopped HeRO has no attitude, so a velocity-only stream is blind too.
  std::vector<std::string> hero_imus;
  std::vector<DriftPolyline> drifts;  // the world's segments
};

// Loads the base mission and its world (for the start's floor height and the drifts). Throws
// CampaignError or the mission's own MissionError.
MissionInfo describeMission(const std::string& mission_file);

struct PlannedRun {
  std::string id;  // <mission>_s<seed>_<stack>
  std::size_t mission = 0, stack = 0;
  std::uint64_t seed = 0;
  std::vector<DrawnFault> faults;  // drawn for (mission, seed): the same for every stack
  std::vector<bool> applied;       // per fault: it acts in this stack (a crash needs its stream)
  std::string run_dir;             // absolute
  std::string mission_file;        // run_dir/mission.yaml
};

struct CampaignPlan {
  CampaignSpec spec;
  std::vector<MissionInfo> missions;
  std::vector<PlannedRun> runs;  // mission-major, then seed, then stack (the file's order)
  std::string out_dir;           // absolute
  std::string hero;              // the hero binary the commands call, absolute
};

// Pure. Throws CampaignError naming the campaign file's line when a stack or a stream crash names
// a stream the mission lacks, or two missions share a name.
CampaignPlan expandCampaign(const CampaignSpec& spec, const std::vector<MissionInfo>& missions,
                            const std::string& out_dir, const std::string& hero);

// The sensor a stream crash takes away (the stream's primary sensor, docs/sim_odometry.md):
// stereo_camera (vio), lidar (lio), range_finder (flow).
std::string crashSensor(const std::string& kind);

// The generated mission of a run, from the base mission's text. Pure.
std::string runMissionYaml(const std::string& base_text, const CampaignPlan& plan,
                           const PlannedRun& run);
// The run's command: hero explore MISSION --out RUNDIR --quiet --seed S (argv, and as one shell
// line with the paths quoted where needed).
std::vector<std::string> runArgv(const CampaignPlan& plan, const PlannedRun& run);
std::string commandLine(const std::vector<std::string>& argv);

std::string planJson(const CampaignPlan& plan);
// Reads plan.json back (the report's input). Throws CampaignError.
CampaignPlan parsePlanJson(const std::string& text, const std::string& file);

// Writes DIR/plan.json, DIR/commands.txt and DIR/runs/<id>/mission.yaml (each checked by the
// explore mission parser). A run folder whose mission.yaml changed is emptied first (its results
// belonged to another mission); one whose mission is unchanged keeps its results.
void writePlan(const CampaignPlan& plan);

}  // namespace hero::campaign
