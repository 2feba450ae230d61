#pragma once
// The run folder of `hero explore`: summary.json (the figures), state.csv (truth vs estimate,
// quality, the tree's running action), events.csv (resiliency events and the tree's action
// transitions), report.svg (apps/explore/explore_plot.hpp); the run itself writes tree.btlog and
// run.lcmlog, the command map.bt. Columns and fields: docs/hero_explore.md.
#include <string>

#include "apps/explore/explore_mission.hpp"
#include "apps/explore/explore_runner.hpp"

namespace hero::explore {

// Creates `out_dir` when needed. Throws std::runtime_error when a file cannot be written.
void writeExploreReport(const ExploreMission& mission, const ExploreResult& result,
                        const std::string& out_dir);

// The summary as JSON text (what summary.json holds).
std::string summaryJson(const ExploreMission& mission, const ExploreResult& result);

}  // namespace hero::explore
