#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/hero_tree/commands.hpp"
#include "apps/hero_tree/mission_registry.hpp"
#include "executive/bt/observers/btlog_writer.hpp"
#include "executive/bt/observers/status_logger.hpp"
#include "executive/bt/testing/tree_tester.hpp"

namespace hero::tree_app {
namespace {

constexpr const char* kUsage =
    "run TREE.xml --ticks N [--tick-ms 100] [--log] [--btlog FILE.btlog] [--fake ID=BEHAVIOUR]... "
    "[--set KEY=VALUE]... [--entry KEY:TYPE]...";

std::optional<long> count(const std::string& text, long min) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < min) return std::nullopt;
  return v;
}

// KEY=VALUE typed like the blackboard entry when it exists (true/false, integers, numbers, text).
bt::Value valueFor(const std::string& text, const bt::Entry* existing) {
  const auto type = existing != nullptr ? std::optional(existing->type) : std::nullopt;
  if (type == bt::ValueType::String) return bt::Value::ofString(text);
  if (text == "true" || text == "false") return bt::Value::ofBool(text == "true");
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if (!text.empty() && *end == '\0') return bt::Value::ofInt(i);
  const double d = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0') return bt::Value::ofDouble(d);
  return bt::Value::ofString(text);
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  std::optional<std::string> tree_path, btlog_path;
  std::optional<long> ticks;
  long tick_ms = 100;
  bool log = false;
  bt::testing::TesterOptions options;
  options.registry = missionRegistry();
  options.load = missionLoadOptions();
  attachExecutive(options);
  options.fake_unknown_actions = true;
  std::vector<std::pair<std::string, std::string>> sets;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--ticks" && has_value) {
      if (!(ticks = count(args[++i], 1))) return usageError(kUsage);
    } else if (a == "--tick-ms" && has_value) {
      const auto ms = count(args[++i], 0);
      if (!ms) return usageError(kUsage);
      tick_ms = *ms;
    } else if (a == "--log") {
      log = true;
    } else if (a == "--btlog" && has_value) {
      btlog_path = args[++i];
    } else if (a == "--entry" && has_value) {
      if (!addEntryOption(options.load, args[++i])) return usageError(kUsage);
    } else if ((a == "--fake" || a == "--set") && has_value) {
      const std::string& kv = args[++i];
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) return usageError(kUsage);
      if (a == "--set") {
        sets.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      } else {
        const auto b = bt::testing::parseFakeBehaviour(kv.substr(eq + 1));
        if (!b) {
          std::fprintf(stderr,
                       "hero-tree run: fake behaviour '%s' is not running, success, failure, "
                       "succeed_after N or fail_after N\n",
                       kv.substr(eq + 1).c_str());
          return 2;
        }
        options.fakes[kv.substr(0, eq)] = *b;
      }
    } else if (!a.empty() && a[0] != '-' && !tree_path) {
      tree_path = a;
    } else {
      return usageError(kUsage);
    }
  }
  if (!tree_path || !ticks) return usageError(kUsage);
  // A --set key the tree does not declare becomes a root entry typed by its value, so scripts
  // can read it.
  for (const auto& [key, text] : sets) {
    if (options.load.root_entries.count(key) == 0)
      options.load.root_entries[key] = valueFor(text, nullptr).type;
  }

  bt::testing::TreeTester t = bt::testing::TreeTester::fromFile(*tree_path, options);
  for (const auto& [key, text] : sets) t.setValue(key, valueFor(text, t.entry(key)));
  bt::StatusLogger logger(std::cout, false);
  if (log) t.tree().addObserver(&logger);
  std::unique_ptr<bt::BtlogWriter> btlog;
  if (btlog_path) {
    btlog = std::make_unique<bt::BtlogWriter>(t.tree(), t.registry(), *btlog_path);
    t.tree().addObserver(btlog.get());
  }
  bt::NodeStatus root = bt::NodeStatus::Idle;
  long ticked = 0;
  while (ticked < *ticks) {
    if (ticked > 0) t.advance(tick_ms);
    root = t.tick();
    ++ticked;
    if (bt::isCompleted(root)) break;
  }
  if (btlog) {
    btlog->flush();
    t.tree().removeObserver(btlog.get());
  }
  t.tree().removeObserver(&logger);
  std::cout << "root " << bt::toString(root) << " after " << ticked << " tick"
            << (ticked == 1 ? "" : "s") << std::endl;
  return 0;
}

}  // namespace hero::tree_app
