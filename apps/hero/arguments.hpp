#pragma once
// Command-line parsing shared by the `hero` subcommands: one positional input file, `--flag VALUE`
// options and `--switch` flags, with the messages a user needs when something is wrong.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hero::app {

class Arguments {
 public:
  // `valued` are the options that take a value, `switches` those that do not. Unknown options,
  // a missing value or a second positional argument are reported (ok() == false, error()).
  Arguments(const std::string& command, const std::vector<std::string>& args,
            const std::set<std::string>& valued, const std::set<std::string>& switches);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::optional<std::string>& positional() const { return positional_; }
  std::optional<std::string> value(const std::string& flag) const;
  bool has(const std::string& flag) const { return switches_.count(flag) != 0; }
  // The value parsed as a number; sets error() and returns nullopt when it does not parse.
  std::optional<double> number(const std::string& flag);

 private:
  std::string command_;
  std::string error_;
  std::optional<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
};

// What the simulated-run commands (fly, explore) take: MISSION.yaml --out DIR [--seed N]
// [--quiet].
struct RunArguments {
  std::string mission;
  std::string out;
  std::optional<std::uint64_t> seed;  // replaces the mission's
  bool quiet = false;
};
// nullopt, after printing the problem (or the usage) on stderr, when the arguments are wrong.
std::optional<RunArguments> runArguments(const std::string& command,
                                         const std::vector<std::string>& args);

}  // namespace hero::app
