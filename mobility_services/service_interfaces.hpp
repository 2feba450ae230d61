#pragma once
// The mobility services as the executive commands them: four small interfaces the behavior-tree
// actions talk to, so a tree runs the same against the real planners and controllers (onboard, in
// the simulator) and against fakes (tick-level tests). An implementation is stepped by the runtime
// loop between ticks; the tree only starts, polls and stops commands.
//
// Contract shared by every interface:
// - Starting a command replaces the command that interface was running and returns its id
//   (never 0; increasing per interface).
// - status(id) reports that command: Running until it succeeds or fails; Idle once it was stopped
//   or replaced by a later command (and for an id the interface never gave out).
// - stop(id) ends that command safely if it is still the current one (a navigation brakes and
//   holds where it is, a local behavior holds zero velocity, a landing keeps the vehicle level);
//   for any other id it does nothing. So a node halted after another node already started the
//   next command of the same service never stops that next command.
// - Several services share one vehicle: the runtime flies the command started most recently, so a
//   tree may start one service and stop another in either order within a tick.
// - Calls come from the executive's thread, between (or during) ticks; nothing here blocks.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hero::mobility {

enum class CommandStatus : std::uint8_t { Idle = 0, Running, Succeeded, Failed };
using CommandId = std::uint64_t;

const char* toString(CommandStatus s);

// Global: waypoint navigation and frontier exploration in the map (needs a good position).
class GlobalNavigator {
 public:
  virtual ~GlobalNavigator() = default;
  // Explore: visit frontiers, chosen by information gain against path cost, until nothing is left
  // or the exploration budget is spent (then Succeeded). Failed: no frontier can be reached.
  virtual CommandId explore() = 0;
  // Fly to a world position (m); Succeeded on arrival, Failed when no path exists.
  virtual CommandId navigateTo(const Eigen::Vector3d& goal_world) = 0;
  // Fly back to where the mission started.
  virtual CommandId returnHome() = 0;
  virtual CommandStatus status(CommandId id) const = 0;
  virtual void stop(CommandId id) = 0;
  // True once exploration has nothing left to visit or its budget is spent; kept across stops,
  // landings and re-initialisations (the map and the frontiers are kept).
  virtual bool explorationDone() const = 0;
};

// Which wall a wall-following run keeps its distance to.
enum class WallSide : std::uint8_t { Centre = 0, Left, Right };

// The one spelling of the sides (trees, mission files, logs), indexed by the enum's value.
inline constexpr std::array<std::string_view, 3> kWallSideNames{"centre", "left", "right"};
std::string_view toString(WallSide side);
// The inverse of toString (exact); nothing for any other text.
std::optional<WallSide> parseWallSide(std::string_view text);

// Local: behaviors that need velocities but no position — and the altitude hold of ZHold, which
// needs only height and vertical velocity.
class LocalBehavior {
 public:
  virtual ~LocalBehavior() = default;
  // Follow the tunnel at speed_m_s (> 0) from the LiDAR ranges, centred or along one wall. Running
  // while it makes progress; Failed at a dead end or when no walls are seen.
  virtual CommandId wallFollow(double speed_m_s, WallSide side) = 0;
  // Hold zero velocity where the vehicle is. Runs until stopped.
  virtual CommandId hover() = 0;
  // Hold the height above ground height_m (a NaN holds the current height), level. Runs until
  // stopped.
  virtual CommandId altitudeHold(double height_m) = 0;
  virtual CommandStatus status(CommandId id) const = 0;
  virtual void stop(CommandId id) = 0;
};

// Take-off and the landings.
class Lander {
 public:
  virtual ~Lander() = default;
  // Climb to height_m above ground and hold it; Succeeded when reached.
  virtual CommandId takeoff(double height_m) = 0;
  // Level attitude, thrust ramped down to touchdown (needs only attitude); Succeeded on touchdown.
  virtual CommandId attitudeLand() = 0;
  // A fixed thrust profile to the floor, for when the IMU itself is bad; Succeeded on touchdown.
  virtual CommandId openLoopLand() = 0;
  virtual CommandStatus status(CommandId id) const = 0;
  virtual void stop(CommandId id) = 0;
  // On the floor with the motors off (after a touchdown, or never airborne).
  virtual bool landed() const = 0;
};

// Which odometry streams a re-initialisation request addresses.
struct ReinitSelection {
  bool failed = true;              // every stream not Healthy now
  std::vector<std::string> names;  // and these, by configured name
};

// Asks odometry streams to re-initialise (the estimator's re-init requests).
class ReinitRequester {
 public:
  virtual ~ReinitRequester() = default;
  // Returns how many streams were asked; throws std::invalid_argument for a name no stream has.
  virtual int requestReinit(const ReinitSelection& selection) = 0;
};

}  // namespace hero::mobility
