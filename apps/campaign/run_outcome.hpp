#pragma once
// The outcome of one campaign run, computed from its run folder's files (summary.json, state.csv,
// events.csv, and the frame-break counter of HERO_STATE in run.lcmlog). Every figure's exact
// definition is in docs/hero_campaign.md ("Metrics"). evaluateRun is pure: it takes the files'
// text, so tests feed it hand-made folders.
#include <optional>
#include <string>
#include <vector>

#include "apps/campaign/campaign_plan.hpp"

namespace hero::campaign {

// A landing the flight's fail-safes chose: OpenLoopLand, or an AttitudeLand other than the
// mission's own landings at the end (instances LandAtHome and LandAwayFromHome).
struct FailsafeLanding {
  std::string action;  // node type
  double start_s = 0.0, end_s = 0.0;
  std::optional<double> touchdown_vertical_speed_m_s;  // the hardest touchdown while it ran
};

// How a run's resiliency logic met one applied fault.
struct FaultDetection {
  std::string fault;  // DrawnFault::name
  // The stack's streams the fault is expected to make lose tracking (at its full strength), and
  // of those, which were tracking at the onset and which were down already (not detectable).
  std::vector<std::string> affected;
  std::vector<std::string> up_at_onset, down_at_onset;
  std::optional<double> onset_s;  // the vehicle met the fault (null: never did)
  // A regional fault: when the vehicle left its region after the onset, before the fault ended.
  std::optional<double> left_s;
  // The first failure of a stream of up_at_onset from the onset to 5 s after the fault's end.
  std::optional<double> detected_s;
  std::string detected_by;
};

struct RunOutcome {
  std::string tree_status;
  bool crashed = false;
  bool landed = false;
  bool landed_safely = false;     // landed and not crashed
  bool mission_complete = false;  // tree_status SUCCESS
  double sim_time_s = 0.0;
  int takeoffs = 0;
  std::vector<FailsafeLanding> failsafe_landings;
  // After a fail-safe landing: a successful take-off, then a Global action (ExploreGlobal or
  // ReturnHome) started; recovered_global also needs the mission complete.
  bool resumed_global = false;
  bool recovered_global = false;
  double home_distance_m = 0.0;  // true final position to the true start
  // The largest estimate error while the position was Good, per position frame (the frame after
  // a frame break aligned by its first Good sample, position and yaw).
  double max_good_position_error_m = 0.0;
  double summary_max_position_error_m = 0.0;  // summary.json's, every frame against the first
  int frame_breaks = 0;
  std::vector<std::pair<double, std::string>> stream_failures;  // (t_s, stream), in time order
  std::vector<FaultDetection> detections;                       // one per applied fault
  // Whether the run's faults leave HeRO a way back to Global, judged from the faults drawn and
  // where the vehicle met them, not from what the stack did: not when, by the faults' expected
  // effects (FaultDetection::affected, from the onset to the fault's end or to the vehicle leaving
  // a regional one), every stream of the stack was blind at once for longer than kMaxUntrackedS.
  // The position frame then breaks by design, the map and home are dropped, and the mission cannot
  // finish at home: after the fault a stream still needs its re-initialisation and probation (2-3
  // s) before it is selected, about what the output's dead-reckoning decay (2 s) counts as tracked,
  // so an overlap beyond HeRO's untracked limit is what breaks the frame. An approximation: the
  // report lists the reason; `unrecoverable_because` says it.
  bool recoverable = true;
  std::string unrecoverable_because;
};

// HeRO's limit on a time with nothing tracking the motion before a re-selected stream breaks
// the position frame (estimation/resiliency_logic.cpp, kMaxUntrackedS).
inline constexpr double kMaxUntrackedS = 1.0;

// The text of a finished run folder's files, and the frame-break times read from its LCM log.
struct RunFiles {
  std::string summary_json;
  std::string state_csv;
  std::string events_csv;
  std::vector<double> frame_break_s;  // when HERO_STATE's frame_breaks went up, in time order
};

// A run folder is finished when map.bt is there: `hero explore` writes it last, after
// summary.json, state.csv, events.csv and run.lcmlog.
bool runFinished(const std::string& run_dir);
// The files of a finished run folder; nullopt when it is not finished.
std::optional<RunFiles> readRunFolder(const std::string& run_dir);
// The times (s) at which HERO_STATE's frame_breaks counter went up in an LCM log.
std::vector<double> frameBreakTimes(const std::string& lcm_log);

// Throws CampaignError (naming `label`) when a file is malformed.
RunOutcome evaluateRun(const RunFiles& files, const CampaignPlan& plan, const PlannedRun& run,
                       const std::string& label);

}  // namespace hero::campaign
