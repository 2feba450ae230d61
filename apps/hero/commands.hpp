#pragma once
// The subcommands of `hero`; each parses its own arguments and returns the process exit code
// (0 success, 1 failure of the run, 2 bad usage).
#include <string>
#include <vector>

namespace hero::app {

int replayCommand(const std::vector<std::string>& args);
int exportMapCommand(const std::vector<std::string>& args);
int flyCommand(const std::vector<std::string>& args);
int exploreCommand(const std::vector<std::string>& args);
int campaignCommand(const std::vector<std::string>& args);

}  // namespace hero::app
