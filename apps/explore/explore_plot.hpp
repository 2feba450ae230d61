#pragma once
// report.svg of a hero explore run: what happened at a glance, with no tool to install. A top view
// (mission frame: the map's walls, the true path coloured by the tree's running action, the
// estimated path dashed, the start, every touchdown, a crash) over a timeline (the best service the
// quality vector allowed, the running action, the dust at the vehicle). Pure: text in, text out.
#include <string>

#include "apps/explore/explore_mission.hpp"
#include "apps/explore/explore_runner.hpp"

namespace hero::explore {

std::string reportSvg(const ExploreMission& mission, const ExploreResult& result);

}  // namespace hero::explore
