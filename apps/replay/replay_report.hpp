#pragma once
// Writes a replay's results into its run folder: output.tum (the resilient trajectory),
// events.csv (every decision with its time and reason) and summary.json (the figures).
#include <string>

#include "apps/replay/replay_config.hpp"
#include "apps/replay/replay_runner.hpp"

namespace hero::replay {

// Creates `dir` if needed; throws std::runtime_error naming the file on any write failure.
void writeReplayReport(const ReplayConfig& config, const ReplayResult& result,
                       const std::string& dir);

// The files the derived streams would have written (`derive:`), as DIR/derived/NAME.tum|.csv.
void writeDerivedRecordings(const ReplayConfig& config, const ReplayInputs& inputs,
                            const std::string& dir);

// The summary.json document as text (also what writeReplayReport writes).
std::string summaryJson(const ReplayConfig& config, const ReplayResult& result);

}  // namespace hero::replay
