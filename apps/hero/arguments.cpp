#include "apps/hero/arguments.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace hero::app {

Arguments::Arguments(const std::string& command, const std::vector<std::string>& args,
                     const std::set<std::string>& valued, const std::set<std::string>& switches)
    : command_(command) {
  for (std::size_t i = 0; i < args.size() && ok(); ++i) {
    const std::string& a = args[i];
    if (valued.count(a) != 0) {
      if (i + 1 >= args.size()) {
        error_ = "hero " + command_ + ": " + a + " needs a value";
      } else {
        values_[a] = args[++i];
      }
    } else if (switches.count(a) != 0) {
      switches_.insert(a);
    } else if (!a.empty() && a[0] == '-') {
      error_ = "hero " + command_ + ": unknown option '" + a + "'";
    } else if (!positional_) {
      positional_ = a;
    } else {
      error_ =
          "hero " + command_ + ": more than one input given ('" + *positional_ + "', '" + a + "')";
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Arguments::number(const std::string& flag) {
  const auto text = value(flag);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(v)) {
    error_ = "hero " + command_ + ": " + flag + " '" + *text + "' is not a number";
    return std::nullopt;
  }
  return v;
}

std::optional<RunArguments> runArguments(const std::string& command,
                                         const std::vector<std::string>& args) {
  const Arguments parsed(command, args, {"--out", "--seed"}, {"--quiet"});
  if (!parsed.ok()) {
    std::fprintf(stderr, "%s\n", parsed.error().c_str());
    return std::nullopt;
  }
  const auto mission = parsed.positional();
  const auto out = parsed.value("--out");
  if (!mission || !out) {
    std::fprintf(stderr, "usage: hero %s MISSION.yaml --out DIR [--seed N] [--quiet]\n",
                 command.c_str());
    return std::nullopt;
  }
  RunArguments r;
  r.mission = *mission;
  r.out = *out;
  r.quiet = parsed.has("--quiet");
  if (const auto seed = parsed.value("--seed")) {
    std::size_t used = 0;
    try {
      r.seed = std::stoull(*seed, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != seed->size()) {
      std::fprintf(stderr, "hero %s: --seed '%s' is not a whole number\n", command.c_str(),
                   seed->c_str());
      return std::nullopt;
    }
  }
  return r;
}

}  // namespace hero::app
