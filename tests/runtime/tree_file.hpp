#pragma once
// A one-tree mission file for the runtime tests: `body` inside <BehaviorTree ID="Main">, written to
// the temporary directory under `name`; returns its path.
#include <filesystem>
#include <fstream>
#include <string>

namespace hero::test {

inline std::string writeMainTree(const std::string& name, const std::string& body) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("hero_test_runtime_" + name + ".xml");
  std::ofstream(path) << "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n"
                      << "  <BehaviorTree ID=\"Main\">\n    " << body
                      << "\n  </BehaviorTree>\n</root>\n";
  return path.string();
}

}  // namespace hero::test
