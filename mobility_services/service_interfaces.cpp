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

}  // namespace hero::mobility
