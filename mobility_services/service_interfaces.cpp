#include "mobility_services/service_interfaces.hpp"

namespace hero::mobility {

const char* toString(CommandStatus s) {
  switch (s) {
    case CommandStatus::Idle:
      return "Idle";
    case CommandStatus::Running:
      return "Running";
    case CommandStatus::Succeeded:
      return "Succeeded";
    case CommandStatus::Failed:
      return "Failed";
  }
  return "?";
}

std::string_view toString(WallSide side) {
  return kWallSideNames[static_cast<std::size_t>(side)];
}

std::optional<WallSide> parseWallSide(std::string_view text) {
  for (std::size_t i = 0; i < kWallSideNames.size(); ++i) {
    if (kWallSideNames[i] == text) return static_cast<WallSide>(i);
  }
  return std::nullopt;
}

}  // namespace hero::mobility
