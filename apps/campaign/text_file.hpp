#pragma once
// Whole text files in and out for the campaign's readers and writers, failing loudly with the
// path (CampaignError), so no output of a campaign is silently missing or truncated.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/campaign/campaign_spec.hpp"

namespace hero::campaign {

inline std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw CampaignError(path.string() + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void writeTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw CampaignError(path.string() + ": cannot write");
}

}  // namespace hero::campaign
