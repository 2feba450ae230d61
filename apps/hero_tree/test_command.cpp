#include <cstdio>
#include <optional>

#include "apps/hero_tree/commands.hpp"
#include "apps/hero_tree/mission_registry.hpp"
#include "executive/bt/testing/scenario.hpp"

namespace hero::tree_app {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int testCommand(const std::vector<std::string>& args) {
  const char* usage = "test [TREE.xml] SCENARIO.yaml...";
  bt::testing::ScenarioRunOptions options;
  std::vector<std::string> files;
  for (const std::string& a : args) {
    if (!a.empty() && a[0] == '-') return usageError(usage);
    if (endsWith(a, ".xml")) {
      if (options.tree_override || !files.empty()) return usageError(usage);
      options.tree_override = a;
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) return usageError(usage);
  options.tester.registry = missionRegistry();
  options.tester.load = missionLoadOptions();
  attachExecutive(options.tester);

  int passed = 0;
  int failed = 0;
  for (const std::string& file : files) {
    try {
      for (const bt::testing::ScenarioResult& r : bt::testing::runScenarioFile(file, options)) {
        if (r.passed) {
          ++passed;
          std::printf("PASS %s\n", r.name.c_str());
        } else {
          ++failed;
          std::printf("FAIL %s: %s\n", r.name.c_str(), r.failure.c_str());
        }
      }
    } catch (const std::exception& e) {  // the file or its tree: no scenario of it ran
      ++failed;
      std::printf("FAIL %s: the scenario file did not run\n", file.c_str());
      std::fprintf(stderr, "%s\n", e.what());
    }
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

}  // namespace hero::tree_app
