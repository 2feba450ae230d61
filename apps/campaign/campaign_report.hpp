#pragma once
// The campaign's report: every run's outcome and, per stack, the figures side by side on the same
// seeds. campaign.json holds data only (no wall times, no absolute paths, runs in plan order,
// numbers rounded to 1e-4), so it is byte-identical however the runs were made (`hero campaign -j
// N`, GNU parallel, a job array); campaign.md is the same as tables for people, plus the wall time
// when the runner recorded one. Definitions: docs/hero_campaign.md.
#include <optional>
#include <string>
#include <vector>

#include "apps/campaign/campaign_plan.hpp"
#include "apps/campaign/run_outcome.hpp"

namespace hero::campaign {

// One entry per planned run, in plan order: its outcome when it has finished.
using Outcomes = std::vector<std::optional<RunOutcome>>;

// What `hero campaign` itself measured (absent when the runs were made by other means).
struct WallTime {
  double wall_s = 0.0;
  int jobs = 1;
  int runs_made = 0;  // by this invocation (finished runs found in place are not made again)
  bool interrupted = false;
};

std::string campaignJson(const CampaignPlan& plan, const Outcomes& outcomes);
std::string campaignMarkdown(const CampaignPlan& plan, const Outcomes& outcomes,
                             const std::optional<WallTime>& wall);

// Reads DIR/plan.json, evaluates every finished run folder and writes DIR/campaign.json and
// DIR/campaign.md (with DIR/wall_time.json's figures when present). Returns how many runs had
// finished. Throws CampaignError.
std::size_t writeCampaignReport(const std::string& dir);
// DIR/wall_time.json, read by the report for campaign.md.
void writeWallTime(const std::string& dir, const WallTime& wall);

}  // namespace hero::campaign
