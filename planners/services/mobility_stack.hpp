#pragma once
// The real mobility services behind the behavior tree's actions: one MobilityStack per vehicle
// owns the occupancy map, the frontier tracker, the global and exploration planners, the wall
// follower and the landing profiles, and implements GlobalNavigator, LocalBehavior and Lander
// (mobility_services/service_interfaces.hpp) on them (docs/mobility_stack.md).
//
// The runtime loop feeds it scans (onScan) and steps it (step), which returns the setpoint for the
// flight controller. Arbitration: the command started most recently across the three services
// flies; a stopped (or finished) command keeps its hold setpoint until another command starts. A
// command of another service that is no longer the most recent is not advanced (its status stays
// what it was until the tree stops it).
//
// Pure: time comes in as arguments, no clock is read here (GlobalPlanner's anytime time budget
// is the one exception, inside its plan() call) and no thread is started. Not thread-safe: the
// executive's calls (commands, status, stop) and the runtime's (onScan, step) must come from one
// thread or be serialised by the caller. Frames: world (HeRO's), metres, radians, microseconds.
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/control_output.hpp"
#include "controllers/control_setpoint.hpp"
#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"
#include "maps/collision/collision_world.hpp"
#include "maps/occupancy/frontiers.hpp"
#include "maps/occupancy/occupancy_map.hpp"
#include "mobility_services/service_interfaces.hpp"
#include "planners/exploration/exploration_planner.hpp"
#include "planners/global/global_planner.hpp"
#include "planners/landing/attitude_landing.hpp"
#include "planners/landing/open_loop_landing.hpp"
#include "planners/local/corridor_estimator.hpp"
#include "planners/local/near_rock.hpp"
#include "planners/local/wall_follower.hpp"

namespace hero::planners {

struct MobilityStackParams {
  maps::OccupancyMapParams map;
  // vehicle_radius_m is replaced by the collision world's vehicle reach (sphere radius or largest
  // half extent, plus margin): a viewpoint must be a place the planner accepts.
  maps::FrontierParams frontiers;
  // The vehicle's shape and margin for every plan and re-check; free_bubble_center_m is set to the
  // vehicle's position for each snapshot (a given value is ignored).
  maps::CollisionWorldParams collision;
  GlobalPlannerParams global;
  ExplorationParams exploration;
  // wallFollow() replaces speed_m_s and mode with the command's.
  WallFollowParams wall_follow;
  CorridorParams corridor;
  AttitudeLandingParams attitude_landing;
  OpenLoopLandingParams open_loop_landing;
  // The LiDAR's pose in the body frame (for the corridor estimate's levelling).
  Eigen::Isometry3d T_body_sensor = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.1));

  // Path following (Global): the reference moves along the path at cruise_speed_m_s, (0, 5], but
  // never more than max_lead_m, (0, 5], ahead of the vehicle; arrival when it has reached the end
  // and the vehicle is within acceptance_radius_m, (0, 5], of the goal.
  double cruise_speed_m_s = 0.5;
  double max_lead_m = 1.0;
  double acceptance_radius_m = 0.3;
  // The reference yaw turns towards the path direction at most this fast, (0, 10].
  double max_yaw_rate_rad_s = 0.5;
  // The remaining path is re-checked against a fresh snapshot this often, (0, 60] s.
  double recheck_period_s = 1.0;
  // A leg whose reference has not advanced for this long has stalled, (0, 600] s: navigateTo and
  // returnHome fail, explore marks the target unreachable and decides again.
  double stall_timeout_s = 15.0;
  // wallFollow fails once its status stays DeadEnd or NoWalls this long, [0, 60] s.
  double wall_follow_grace_s = 2.0;
  // Takeoff climb rate, (0, 5] m/s.
  double takeoff_climb_rate_m_s = 0.5;
  // A take-off from the floor is refused (Failed) when the vehicle lies tilted more than this,
  // (0, pi/2] rad: after a hard landing on its side, spinning up skids it along the floor.
  double max_takeoff_tilt_rad = 0.35;
  // A take-off that has not reached its height this long after h / takeoff_climb_rate_m_s has
  // passed fails (the tree then lands), [1, 600] s.
  double takeoff_timeout_margin_s = 15.0;
  // A blind attitude landing (no Good horizontal velocity) keeps off the rock each LiDAR scan sees
  // within near_rock.reach_m (NearRock; the push: attitude_landing's keep_off_*); false: level.
  bool landing_keep_off_rock = true;
  NearRockParams near_rock;
};

// Throws std::invalid_argument naming the field and the expected range (the nested structs by
// their own validate()).
void validate(const MobilityStackParams& params);

// What the stack did, for logs, tests and benchmarks.
struct MobilityStackStats {
  std::size_t scans_inserted = 0;    // scans put into the map (position Good)
  std::size_t scans_not_mapped = 0;  // scans kept for Local only (position not Good)
  std::size_t plans = 0;             // GlobalPlanner::plan calls by the navigator (not exploration)
  std::size_t replans = 0;           // of which after a re-check found the path invalidated
  std::size_t rechecks = 0;          // re-checks of a flown path against a fresh snapshot
  std::size_t decisions = 0;         // ExplorationPlanner::next calls
  std::size_t unreachable_marked = 0;  // targets given up
  std::size_t map_restarts = 0;        // new maps begun after a break of HeRO's frame
  double last_plan_time_s = 0.0;       // wall time of the last navigator plan
  std::string last_reason;             // why the last command failed, or the last decision's reason
};

class MobilityStack {
 public:
  // Throws std::invalid_argument on invalid params.
  explicit MobilityStack(const MobilityStackParams& params = {});
  ~MobilityStack();
  MobilityStack(const MobilityStack&) = delete;
  MobilityStack& operator=(const MobilityStack&) = delete;

  mobility::GlobalNavigator& global() { return global_; }
  mobility::LocalBehavior& local() { return local_; }
  mobility::Lander& lander() { return lander_; }
  const mobility::GlobalNavigator& global() const { return global_; }
  const mobility::LocalBehavior& local() const { return local_; }
  const mobility::Lander& lander() const { return lander_; }

  // One LiDAR scan (sensor frame, NaN = no return) with the sensor's pose at now_us (the scan's
  // time; the cloud's header stamp is not read). The map and the frontiers are updated only when
  // position_good (the map is built at HeRO's pose); the attitude of T_world_sensor levels the
  // corridor estimate a running wallFollow uses either way.
  void onScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
              const Eigen::Isometry3d& T_world_sensor, TimeUs now_us, bool position_good);

  // Advances the command that flies and returns its setpoint (Idle before any command).
  // `controller`: the flight controller's status after its previous update. When
  // state.frame_breaks has grown (HeRO's position lost its tie to the one the map was built in),
  // the map, the frontiers, home and the exploration's targets are dropped and a new map begins:
  // a running Global command fails, exploration starts again from the next Global command (its
  // time budget still counted from the first start).
  controllers::ControlSetpoint step(TimeUs now_us, const estimation::HeroState& state,
                                    const controllers::ControllerStatus& controller);

  // Where returnHome flies and exploration's budget counts home: by default the position at the
  // first step of the first explore or navigateTo (after take-off, at flight height).
  void setHome(const Eigen::Vector3d& home_world);
  std::optional<Eigen::Vector3d> home() const { return home_; }

  const maps::OccupancyMap& map() const { return map_; }
  // The frontier set of the current map (examines what scans changed since it was last asked).
  const maps::FrontierTracker& frontiers() const;
  const MobilityStackParams& params() const { return params_; }
  const MobilityStackStats& stats() const { return stats_; }
  // The path the navigator is following (empty when none).
  const std::vector<Eigen::Vector3d>& path() const { return leg_.plan.waypoints_m; }

 private:
  enum class Service : std::uint8_t { Global, Local, Lander };
  enum class Kind : std::uint8_t {
    None,
    NavigateTo,
    ReturnHome,
    Explore,
    WallFollow,
    Hover,
    AltitudeHold,
    Takeoff,
    AttitudeLand,
    OpenLoopLand,
  };

  // One service's current command.
  struct Command {
    mobility::CommandId id = 0;
    std::uint64_t seq = 0;  // global start order: the highest flies
    Kind kind = Kind::None;
    mobility::CommandStatus status = mobility::CommandStatus::Idle;
    bool stopped = false;  // stopped by stop(id): status Idle, the hold flies
    bool begun = false;    // its first step ran
    // Hold setpoint (after a stop, a success or a failure), taken at the next step.
    bool hold_pending = false;
    controllers::ControlSetpoint hold;
    // Command arguments.
    Eigen::Vector3d goal = Eigen::Vector3d::Zero();
    double value = 0.0;  // wallFollow speed, altitudeHold / takeoff height
    mobility::WallSide side = mobility::WallSide::Centre;
    TimeUs bad_since_us = 0;  // wallFollow: since when DeadEnd / NoWalls (0: not now)
    bool bad = false;
    bool takeoff_position = false;  // takeoff holds position (else level)
    double start_z_m = 0.0;         // takeoff: the height (heightOf) where it began
    TimeUs begun_us = 0;            // when its first step ran
  };

  // The leg the navigator flies: a plan and the reference moving along it.
  struct Leg {
    GlobalPlan plan;
    std::vector<double> cumulative_m;  // arc length at each waypoint
    double s_m = 0.0;                  // reference arc length
    double yaw_rad = 0.0;              // reference yaw (rate limited)
    TimeUs last_us = 0;
    TimeUs last_recheck_us = 0;
    TimeUs last_progress_us = 0;
    bool active = false;
  };
  enum class LegResult : std::uint8_t { Flying, Arrived, Stalled, Blocked };

  class GlobalImpl final : public mobility::GlobalNavigator {
   public:
    explicit GlobalImpl(MobilityStack& s) : s_(s) {}
    mobility::CommandId explore() override;
    mobility::CommandId navigateTo(const Eigen::Vector3d& goal_world) override;
    mobility::CommandId returnHome() override;
    mobility::CommandStatus status(mobility::CommandId id) const override;
    void stop(mobility::CommandId id) override;
    bool explorationDone() const override { return s_.exploration_done_; }

   private:
    MobilityStack& s_;
  };
  class LocalImpl final : public mobility::LocalBehavior {
   public:
    explicit LocalImpl(MobilityStack& s) : s_(s) {}
    mobility::CommandId wallFollow(double speed_m_s, mobility::WallSide side) override;
    mobility::CommandId hover() override;
    mobility::CommandId altitudeHold(double height_m) override;
    mobility::CommandStatus status(mobility::CommandId id) const override;
    void stop(mobility::CommandId id) override;

   private:
    MobilityStack& s_;
  };
  class LanderImpl final : public mobility::Lander {
   public:
    explicit LanderImpl(MobilityStack& s) : s_(s) {}
    mobility::CommandId takeoff(double height_m) override;
    mobility::CommandId attitudeLand() override;
    mobility::CommandId openLoopLand() override;
    mobility::CommandStatus status(mobility::CommandId id) const override;
    void stop(mobility::CommandId id) override;
    bool landed() const override { return s_.landed_; }

   private:
    MobilityStack& s_;
  };

  Command& start(Service service, Kind kind);
  Command& command(Service service);
  const Command& command(Service service) const;
  mobility::CommandStatus statusOf(Service service, mobility::CommandId id) const;
  void stopCommand(Service service, mobility::CommandId id);

  controllers::ControlSetpoint stepGlobal(Command& c, TimeUs now_us,
                                          const estimation::HeroState& state);
  controllers::ControlSetpoint stepExplore(Command& c, TimeUs now_us,
                                           const estimation::HeroState& state);
  controllers::ControlSetpoint stepLocal(Command& c, TimeUs now_us,
                                         const estimation::HeroState& state);
  controllers::ControlSetpoint stepLander(Command& c, TimeUs now_us,
                                          const estimation::HeroState& state,
                                          const controllers::ControllerStatus& controller);
  void finish(Command& c, mobility::CommandStatus status, const std::string& reason);
  // A new, empty map after a frame break (see step()).
  void startNewMap();

  // A collision world over a fresh snapshot with the free bubble at p_world.
  std::unique_ptr<maps::CollisionWorld> world(const Eigen::Vector3d& p_world) const;
  // Plans from p to goal and starts flying it; false (reason in stats) when no plan.
  bool planLeg(const Eigen::Vector3d& p, const Eigen::Vector3d& goal, TimeUs now_us,
               double yaw_now_rad);
  void beginLeg(GlobalPlan plan, TimeUs now_us, double yaw_now_rad);
  LegResult advanceLeg(TimeUs now_us, const Eigen::Vector3d& p, controllers::ControlSetpoint& sp);
  std::size_t legSegment(double s_m) const;

  MobilityStackParams params_;
  maps::OccupancyMap map_;
  // The frontier set follows the map lazily: scans only grow frontier_dirty_box_, and the tracker
  // examines that box when the frontiers are next asked for (an exploration decision), once
  // instead of once per scan. A voxel's status depends only on the map within the tracker's reach,
  // so the set is the same as examining after every scan.
  mutable maps::FrontierTracker tracker_;
  mutable Eigen::AlignedBox3d frontier_dirty_box_;
  GlobalPlanner planner_;
  ExplorationPlanner exploration_;
  CorridorEstimator corridor_estimator_;
  CorridorEstimate corridor_;
  WallFollower wall_follower_;
  AttitudeLanding attitude_landing_;
  OpenLoopLanding open_loop_landing_;
  // The rock beside the vehicle in the latest scan taken during an attitude landing.
  NearRock near_rock_;
  RockAround rock_around_;

  GlobalImpl global_{*this};
  LocalImpl local_{*this};
  LanderImpl lander_{*this};
  Command commands_[3];
  mobility::CommandId next_id_[3] = {1, 1, 1};
  std::uint64_t next_seq_ = 1;

  Leg leg_;
  // Explore: whether a leg flies home (the budget's decision) rather than to a frontier.
  bool leg_home_ = false;
  Eigen::Vector3d leg_target_ = Eigen::Vector3d::Zero();
  bool exploration_done_ = false;
  // The frame the map is built in (HeroState::frame_breaks), and when exploration first started.
  std::uint32_t frame_breaks_ = 0;
  std::optional<TimeUs> exploration_start_us_;
  bool landed_ = true;
  std::optional<Eigen::Vector3d> home_;
  // A frame break dropped the home: where the vehicle takes off again is not home, so the next
  // Global mission does not take it for one and a return home fails (until setHome).
  bool home_lost_ = false;
  MobilityStackStats stats_;
};

}  // namespace hero::planners
