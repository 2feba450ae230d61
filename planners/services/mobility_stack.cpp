#include "planners/services/mobility_stack.hpp"
#include "estimation/imu/so3.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace hero::planners {
namespace {

using controllers::ControlMode;
using controllers::ControlSetpoint;
using mobility::CommandId;
using mobility::CommandStatus;

void require(bool ok, const char* field, const char* expected, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("MobilityStackParams.") + field + " must be " +
                                expected + ", got " + std::to_string(value));
  }
}

double seconds(TimeUs from_us, TimeUs to_us) {
  return to_us > from_us ? static_cast<double>(to_us - from_us) * 1e-6 : 0.0;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// The estimate's heading (world z), 0 when the attitude is unusable.
double yawOf(const estimation::HeroState& s) {
  if (!s.q_world_body.coeffs().allFinite() || s.q_world_body.norm() < 1e-6) return 0.0;
  return estimation::so3::headingOf(s.q_world_body);
}

bool positionGood(const estimation::HeroState& s) {
  return s.valid && s.quality.p && s.p_world.allFinite();
}

// The height the setpoints' height_m is compared with (ControlSetpoint::height_m).
double heightOf(const estimation::HeroState& s) {
  return std::isfinite(s.height_m) ? s.height_m : s.p_world.z();
}

ControlSetpoint positionHold(const Eigen::Vector3d& p, double yaw_rad) {
  ControlSetpoint sp;
  sp.mode = ControlMode::Position;
  sp.position_m = p;
  sp.yaw_rad = yaw_rad;
  return sp;
}

ControlSetpoint altitudeHoldAt(double height_m) {
  ControlSetpoint sp;
  sp.mode = ControlMode::AltitudeHold;
  sp.height_m = height_m;
  return sp;
}

// Largest distance from the vehicle's centre its collision shape (with margin) reaches.
double vehicleReach(const maps::CollisionWorldParams& c) {
  const double shape = c.vehicle.kind == maps::VehicleShape::Kind::Sphere
                           ? c.vehicle.radius_m
                           : c.vehicle.half_extents_m.maxCoeff();
  return shape + c.margin_m;
}

maps::FrontierParams frontierParams(const MobilityStackParams& p) {
  maps::FrontierParams f = p.frontiers;
  f.vehicle_radius_m = vehicleReach(p.collision);
  return f;
}

}  // namespace

void validate(const MobilityStackParams& p) {
  maps::validate(p.map);
  maps::validate(frontierParams(p));
  maps::validate(p.collision);
  validate(p.global);
  validate(p.exploration);
  validate(p.wall_follow);
  validate(p.corridor);
  validate(p.attitude_landing);
  validate(p.open_loop_landing);
  require(p.T_body_sensor.matrix().allFinite(), "T_body_sensor", "finite", 0.0);
  require(p.cruise_speed_m_s > 0.0 && p.cruise_speed_m_s <= 5.0, "cruise_speed_m_s", "in (0, 5]",
          p.cruise_speed_m_s);
  require(p.max_lead_m > 0.0 && p.max_lead_m <= 5.0, "max_lead_m", "in (0, 5]", p.max_lead_m);
  require(p.acceptance_radius_m > 0.0 && p.acceptance_radius_m <= 5.0, "acceptance_radius_m",
          "in (0, 5]", p.acceptance_radius_m);
  require(p.max_yaw_rate_rad_s > 0.0 && p.max_yaw_rate_rad_s <= 10.0, "max_yaw_rate_rad_s",
          "in (0, 10]", p.max_yaw_rate_rad_s);
  require(p.recheck_period_s > 0.0 && p.recheck_period_s <= 60.0, "recheck_period_s", "in (0, 60]",
          p.recheck_period_s);
  require(p.stall_timeout_s > 0.0 && p.stall_timeout_s <= 600.0, "stall_timeout_s", "in (0, 600]",
          p.stall_timeout_s);
  require(p.wall_follow_grace_s >= 0.0 && p.wall_follow_grace_s <= 60.0, "wall_follow_grace_s",
          "in [0, 60]", p.wall_follow_grace_s);
  require(p.takeoff_climb_rate_m_s > 0.0 && p.takeoff_climb_rate_m_s <= 5.0,
          "takeoff_climb_rate_m_s", "in (0, 5]", p.takeoff_climb_rate_m_s);
  require(p.max_takeoff_tilt_rad > 0.0 && p.max_takeoff_tilt_rad <= std::numbers::pi / 2.0,
          "max_takeoff_tilt_rad", "in (0, pi/2]", p.max_takeoff_tilt_rad);
  require(p.takeoff_timeout_margin_s >= 1.0 && p.takeoff_timeout_margin_s <= 600.0,
          "takeoff_timeout_margin_s", "in [1, 600]", p.takeoff_timeout_margin_s);
  validate(p.near_rock);
}

MobilityStack::MobilityStack(const MobilityStackParams& params)
    : params_((validate(params), params)),
      map_(params.map),
      tracker_(frontierParams(params)),
      planner_(params.global),
      exploration_(params.exploration, GlobalPlanner(params.global)),
      corridor_estimator_(params.corridor),
      wall_follower_(params.wall_follow),
      attitude_landing_(params.attitude_landing),
      open_loop_landing_(params.open_loop_landing),
      near_rock_(params.near_rock) {
  params_.frontiers = tracker_.params();
  params_.collision.free_bubble_center_m.reset();
}

MobilityStack::~MobilityStack() = default;

// --- commands -------------------------------------------------------------------------------

MobilityStack::Command& MobilityStack::command(Service service) {
  return commands_[static_cast<int>(service)];
}
const MobilityStack::Command& MobilityStack::command(Service service) const {
  return commands_[static_cast<int>(service)];
}

MobilityStack::Command& MobilityStack::start(Service service, Kind kind) {
  Command& c = command(service);
  c = Command{};
  c.id = next_id_[static_cast<int>(service)]++;
  c.seq = next_seq_++;
  c.kind = kind;
  c.status = CommandStatus::Running;
  if (service == Service::Global) leg_.active = false;
  return c;
}

CommandStatus MobilityStack::statusOf(Service service, CommandId id) const {
  const Command& c = command(service);
  if (id == 0 || id != c.id || c.stopped) return CommandStatus::Idle;
  return c.status;
}

void MobilityStack::stopCommand(Service service, CommandId id) {
  Command& c = command(service);
  if (id == 0 || id != c.id || c.stopped) return;
  c.stopped = true;
  if (c.status == CommandStatus::Running) c.hold_pending = true;
  if (service == Service::Global) leg_.active = false;
}

void MobilityStack::finish(Command& c, CommandStatus status, const std::string& reason) {
  c.status = status;
  if (!reason.empty()) stats_.last_reason = reason;
}

void MobilityStack::setHome(const Eigen::Vector3d& home_world) {
  if (!home_world.allFinite()) {
    throw std::invalid_argument("MobilityStack::setHome: home_world must be finite");
  }
  home_ = home_world;
  home_lost_ = false;
}

CommandId MobilityStack::GlobalImpl::explore() {
  return s_.start(Service::Global, Kind::Explore).id;
}

CommandId MobilityStack::GlobalImpl::navigateTo(const Eigen::Vector3d& goal_world) {
  if (!goal_world.allFinite()) {
    throw std::invalid_argument("GlobalNavigator::navigateTo: goal_world must be finite");
  }
  Command& c = s_.start(Service::Global, Kind::NavigateTo);
  c.goal = goal_world;
  return c.id;
}

CommandId MobilityStack::GlobalImpl::returnHome() {
  return s_.start(Service::Global, Kind::ReturnHome).id;
}

CommandStatus MobilityStack::GlobalImpl::status(CommandId id) const {
  return s_.statusOf(Service::Global, id);
}
void MobilityStack::GlobalImpl::stop(CommandId id) {
  s_.stopCommand(Service::Global, id);
}

CommandId MobilityStack::LocalImpl::wallFollow(double speed_m_s, mobility::WallSide side) {
  WallFollowParams p = s_.params_.wall_follow;
  p.speed_m_s = speed_m_s;
  validate(p);  // speed outside (0, 5]: std::invalid_argument naming speed_m_s
  Command& c = s_.start(Service::Local, Kind::WallFollow);
  c.value = speed_m_s;
  c.side = side;
  return c.id;
}

CommandId MobilityStack::LocalImpl::hover() {
  return s_.start(Service::Local, Kind::Hover).id;
}

CommandId MobilityStack::LocalImpl::altitudeHold(double height_m) {
  if (!std::isnan(height_m) && !(std::isfinite(height_m) && height_m > 0.0)) {
    throw std::invalid_argument("LocalBehavior::altitudeHold: height_m must be > 0 or NaN, got " +
                                std::to_string(height_m));
  }
  Command& c = s_.start(Service::Local, Kind::AltitudeHold);
  c.value = height_m;
  return c.id;
}

CommandStatus MobilityStack::LocalImpl::status(CommandId id) const {
  return s_.statusOf(Service::Local, id);
}
void MobilityStack::LocalImpl::stop(CommandId id) {
  s_.stopCommand(Service::Local, id);
}

CommandId MobilityStack::LanderImpl::takeoff(double height_m) {
  if (!(std::isfinite(height_m) && height_m > 0.0)) {
    throw std::invalid_argument("Lander::takeoff: height_m must be finite and > 0, got " +
                                std::to_string(height_m));
  }
  Command& c = s_.start(Service::Lander, Kind::Takeoff);
  c.value = height_m;
  return c.id;
}

CommandId MobilityStack::LanderImpl::attitudeLand() {
  return s_.start(Service::Lander, Kind::AttitudeLand).id;
}
CommandId MobilityStack::LanderImpl::openLoopLand() {
  return s_.start(Service::Lander, Kind::OpenLoopLand).id;
}
CommandStatus MobilityStack::LanderImpl::status(CommandId id) const {
  return s_.statusOf(Service::Lander, id);
}
void MobilityStack::LanderImpl::stop(CommandId id) {
  s_.stopCommand(Service::Lander, id);
}

const maps::FrontierTracker& MobilityStack::frontiers() const {
  if (!frontier_dirty_box_.isEmpty()) {
    tracker_.update(map_, frontier_dirty_box_);
    frontier_dirty_box_.setEmpty();
  }
  return tracker_;
}

// --- runtime --------------------------------------------------------------------------------

void MobilityStack::onScan(const pcl::PointCloud<estimation::LidarPoint>& cloud_sensor,
                           const Eigen::Isometry3d& T_world_sensor, TimeUs now_us,
                           bool position_good) {
  if (position_good) {
    const maps::ScanInsertStats inserted = map_.insertScan(cloud_sensor, T_world_sensor);
    if (!inserted.updated_box_world.isEmpty()) {
      frontier_dirty_box_.extend(inserted.updated_box_world);
    }
    ++stats_.scans_inserted;
  } else {
    ++stats_.scans_not_mapped;
  }
  const Command& lander = command(Service::Lander);
  if (params_.landing_keep_off_rock && lander.kind == Kind::AttitudeLand && !lander.stopped &&
      lander.status == CommandStatus::Running) {
    rock_around_ = near_rock_.observe(cloud_sensor, T_world_sensor, params_.T_body_sensor, now_us);
  }
  // The corridor is estimated only for a flying wallFollow (it costs a Hough search per scan).
  const Command* flying = nullptr;
  for (const Command& c : commands_) {
    if (c.kind != Kind::None && (flying == nullptr || c.seq > flying->seq)) flying = &c;
  }
  if (flying == nullptr || flying->kind != Kind::WallFollow || flying->stopped ||
      flying->status != CommandStatus::Running) {
    return;
  }
  if (!T_world_sensor.matrix().allFinite()) {
    corridor_ = CorridorEstimate{};
    corridor_.reason = "scan pose not finite";
    return;
  }
  estimation::HeroState attitude;
  attitude.valid = true;
  attitude.quality.att = true;
  attitude.q_world_body =
      Eigen::Quaterniond((T_world_sensor * params_.T_body_sensor.inverse()).rotation());
  corridor_ = corridor_estimator_.estimate(cloud_sensor, params_.T_body_sensor, attitude);
  corridor_.stamp_us = now_us;
}

void MobilityStack::startNewMap() {
  map_ = maps::OccupancyMap(params_.map);
  tracker_ = maps::FrontierTracker(params_.frontiers);
  frontier_dirty_box_.setEmpty();
  exploration_ = ExplorationPlanner(params_.exploration, GlobalPlanner(params_.global));
  exploration_done_ = false;
  home_lost_ = home_lost_ || home_.has_value();
  home_.reset();
  leg_ = Leg{};
  Command& global = command(Service::Global);
  if (global.kind != Kind::None && global.status == CommandStatus::Running && !global.stopped) {
    finish(global, CommandStatus::Failed, "HeRO's position frame broke: the map was dropped");
  }
  ++stats_.map_restarts;
  stats_.last_reason = "HeRO's position frame broke: a new map begins";
}

ControlSetpoint MobilityStack::step(TimeUs now_us, const estimation::HeroState& state,
                                    const controllers::ControllerStatus& controller) {
  landed_ = !controller.motors_armed && (controller.landed || !controller.airborne);
  if (state.frame_breaks != frame_breaks_) {
    frame_breaks_ = state.frame_breaks;
    startNewMap();
  }

  int flying = -1;
  for (int i = 0; i < 3; ++i) {
    if (commands_[i].kind != Kind::None && (flying < 0 || commands_[i].seq > commands_[flying].seq))
      flying = i;
  }
  if (flying < 0) return ControlSetpoint{};  // nothing commanded yet: motors off
  const auto service = static_cast<Service>(flying);
  Command& c = commands_[flying];

  if (c.hold_pending) {  // stopped while running: hold here
    c.hold_pending = false;
    switch (service) {
      case Service::Global:
        // At the estimate; without a Good position, at the last reference (c.hold's).
        c.hold = positionHold(positionGood(state) ? Eigen::Vector3d(state.p_world)
                                                  : Eigen::Vector3d(c.hold.position_m),
                              yawOf(state));
        break;
      case Service::Local:
        c.hold = hoverSetpoint();
        break;
      case Service::Lander:
        c.hold = altitudeHoldAt(heightOf(state));
        break;
    }
  }
  if (c.stopped || c.status != CommandStatus::Running) return c.hold;

  switch (service) {
    case Service::Global:
      return c.kind == Kind::Explore ? stepExplore(c, now_us, state) : stepGlobal(c, now_us, state);
    case Service::Local:
      return stepLocal(c, now_us, state);
    case Service::Lander:
      return stepLander(c, now_us, state, controller);
  }
  return c.hold;
}

// --- Global ---------------------------------------------------------------------------------

std::unique_ptr<maps::CollisionWorld> MobilityStack::world(const Eigen::Vector3d& p_world) const {
  if (stats_.scans_inserted == 0) return nullptr;  // nothing known: every state is unknown
  maps::CollisionWorldParams cp = params_.collision;
  cp.free_bubble_center_m = p_world;
  return std::make_unique<maps::CollisionWorld>(
      std::shared_ptr<const octomap::OcTree>(map_.snapshot()), cp);
}

void MobilityStack::beginLeg(GlobalPlan plan, TimeUs now_us, double yaw_now_rad) {
  leg_.plan = std::move(plan);
  leg_.cumulative_m.assign(leg_.plan.waypoints_m.size(), 0.0);
  for (std::size_t i = 1; i < leg_.plan.waypoints_m.size(); ++i) {
    leg_.cumulative_m[i] =
        leg_.cumulative_m[i - 1] + (leg_.plan.waypoints_m[i] - leg_.plan.waypoints_m[i - 1]).norm();
  }
  leg_.s_m = 0.0;
  leg_.yaw_rad = yaw_now_rad;
  leg_.last_us = now_us;
  leg_.last_recheck_us = now_us;
  leg_.last_progress_us = now_us;
  leg_.active = true;
}

bool MobilityStack::planLeg(const Eigen::Vector3d& p, const Eigen::Vector3d& goal, TimeUs now_us,
                            double yaw_now_rad) {
  const std::unique_ptr<maps::CollisionWorld> w = world(p);
  if (!w) {
    stats_.last_reason = "no path: the map is empty (no scan at a Good position yet)";
    return false;
  }
  GlobalPlan plan = planner_.plan(*w, p, goal);
  ++stats_.plans;
  stats_.last_plan_time_s = plan.planning_time_s;
  if (plan.status != PlanStatus::Solved) {
    stats_.last_reason =
        std::string("no path (") + std::string(toString(plan.status)) + "): " + plan.reason;
    return false;
  }
  beginLeg(std::move(plan), now_us, yaw_now_rad);
  return true;
}

std::size_t MobilityStack::legSegment(double s_m) const {
  const std::size_t n = leg_.cumulative_m.size();
  if (n < 2) return 0;
  const auto it = std::upper_bound(leg_.cumulative_m.begin(), leg_.cumulative_m.end(), s_m);
  const std::size_t i = it == leg_.cumulative_m.begin()
                            ? 0
                            : static_cast<std::size_t>(it - leg_.cumulative_m.begin()) - 1;
  return std::min(i, n - 2);
}

MobilityStack::LegResult MobilityStack::advanceLeg(TimeUs now_us, const Eigen::Vector3d& p,
                                                   ControlSetpoint& sp) {
  const std::vector<Eigen::Vector3d>& w = leg_.plan.waypoints_m;
  const double dt = std::min(seconds(leg_.last_us, now_us), 0.5);
  leg_.last_us = now_us;

  // Re-check the rest of the path against what the map knows now.
  if (seconds(leg_.last_recheck_us, now_us) >= params_.recheck_period_s && w.size() >= 2) {
    leg_.last_recheck_us = now_us;
    ++stats_.rechecks;
    const std::unique_ptr<maps::CollisionWorld> fresh = world(p);
    const std::size_t from = legSegment(std::max(0.0, leg_.s_m - params_.max_lead_m));
    if (fresh && planner_.firstInvalidSegment(*fresh, leg_.plan, from)) {
      const Eigen::Vector3d goal = w.back();
      const double yaw = leg_.yaw_rad;
      ++stats_.replans;
      if (!planLeg(p, goal, now_us, yaw)) return LegResult::Blocked;
      // planLeg restarted the leg from p (its reference at the vehicle).
    }
  }

  auto pointAt = [&](double s) {
    const std::size_t i = legSegment(s);
    const double len = leg_.cumulative_m[i + 1] - leg_.cumulative_m[i];
    const double t = len > 0.0 ? std::clamp((s - leg_.cumulative_m[i]) / len, 0.0, 1.0) : 1.0;
    return Eigen::Vector3d(w[i] + t * (w[i + 1] - w[i]));
  };

  const double length = leg_.cumulative_m.empty() ? 0.0 : leg_.cumulative_m.back();
  Eigen::Vector3d ref = w.size() >= 2 ? pointAt(leg_.s_m) : w.back();
  double s_new = leg_.s_m;
  if (w.size() >= 2 && (ref - p).norm() <= params_.max_lead_m) {
    s_new = std::min(length, leg_.s_m + params_.cruise_speed_m_s * dt);
  }
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  if (s_new > leg_.s_m) {
    leg_.last_progress_us = now_us;
    const std::size_t i = legSegment(s_new);
    const Eigen::Vector3d tangent = (w[i + 1] - w[i]).normalized();
    velocity = tangent * ((s_new - leg_.s_m) / dt);
    ref = pointAt(s_new);
    leg_.s_m = s_new;
  }
  // Yaw along the path, turned at a bounded rate.
  const double yaw_target = w.size() >= 2 ? leg_.plan.yaw_rad[legSegment(leg_.s_m)] : leg_.yaw_rad;
  const double max_turn = params_.max_yaw_rate_rad_s * dt;
  const double turn = std::clamp(wrapAngle(yaw_target - leg_.yaw_rad), -max_turn, max_turn);
  leg_.yaw_rad = wrapAngle(leg_.yaw_rad + turn);

  sp = positionHold(ref, leg_.yaw_rad);
  sp.velocity_m_s = velocity;
  sp.yaw_rate_rad_s = dt > 0.0 ? turn / dt : 0.0;

  if (leg_.s_m >= length - 1e-9 && (p - w.back()).norm() <= params_.acceptance_radius_m) {
    sp.velocity_m_s.setZero();
    sp.yaw_rate_rad_s = 0.0;
    return LegResult::Arrived;
  }
  if (seconds(leg_.last_progress_us, now_us) > params_.stall_timeout_s) return LegResult::Stalled;
  return LegResult::Flying;
}

ControlSetpoint MobilityStack::stepGlobal(Command& c, TimeUs now_us,
                                          const estimation::HeroState& state) {
  const Eigen::Vector3d p = state.p_world;
  if (!c.begun) {
    c.begun = true;
    c.hold = positionHold(p, yawOf(state));
    if (!positionGood(state)) {
      finish(c, CommandStatus::Failed, "no Good position to navigate from");
      return c.hold;
    }
    // Where the Global mission starts, unless a frame break lost the real one.
    if (!home_ && !home_lost_ && c.kind != Kind::ReturnHome) home_ = p;
    if (c.kind == Kind::ReturnHome) {
      if (!home_) {
        finish(c, CommandStatus::Failed,
               home_lost_ ? "home was lost when HeRO's position frame broke" : "no home known");
        return c.hold;
      }
      c.goal = *home_;
    }
    if (!planLeg(p, c.goal, now_us, yawOf(state))) {
      finish(c, CommandStatus::Failed, stats_.last_reason);
      return c.hold;
    }
  }
  if (!positionGood(state)) return c.hold;  // wait at the last reference for the position
  ControlSetpoint sp;
  switch (advanceLeg(now_us, p, sp)) {
    case LegResult::Flying:
      c.hold = positionHold(sp.position_m, sp.yaw_rad);
      return sp;
    case LegResult::Arrived:
      c.hold = sp;
      leg_.active = false;
      finish(c, CommandStatus::Succeeded, "");
      return sp;
    case LegResult::Stalled:
      leg_.active = false;
      c.hold = positionHold(p, yawOf(state));
      finish(c, CommandStatus::Failed, "no progress along the path (stalled)");
      return c.hold;
    case LegResult::Blocked:
      leg_.active = false;
      c.hold = positionHold(p, yawOf(state));
      finish(c, CommandStatus::Failed, "path blocked and " + stats_.last_reason);
      return c.hold;
  }
  return c.hold;
}

ControlSetpoint MobilityStack::stepExplore(Command& c, TimeUs now_us,
                                           const estimation::HeroState& state) {
  const Eigen::Vector3d p = state.p_world;
  if (!c.begun) {
    c.begun = true;
    c.hold = positionHold(p, yawOf(state));
    if (!positionGood(state)) {
      finish(c, CommandStatus::Failed, "no Good position to explore from");
      return c.hold;
    }
    if (!home_ && !home_lost_) home_ = p;  // where the Global mission starts
    if (!exploration_.started()) {
      if (!exploration_start_us_) exploration_start_us_ = now_us;
      // With the home lost, the budget is reckoned from here (the flight home cannot be).
      exploration_.start(home_ ? *home_ : p, *exploration_start_us_);
    }
    if (exploration_done_) {
      finish(c, CommandStatus::Succeeded, "exploration already done");
      return c.hold;
    }
    leg_.active = false;
  }
  if (!positionGood(state)) return c.hold;

  if (!leg_.active) {
    c.hold = positionHold(p, yawOf(state));
    const std::unique_ptr<maps::CollisionWorld> w = world(p);
    if (!w) {
      finish(c, CommandStatus::Failed, "nothing mapped to explore from");
      return c.hold;
    }
    const std::vector<maps::FrontierCluster> clusters = frontiers().clusters(map_);
    ExplorationDecision d = exploration_.next(now_us, p, clusters, *w);
    ++stats_.decisions;
    stats_.last_reason = d.reason;
    switch (d.kind) {
      case ExplorationDecision::Kind::Frontier:
        leg_home_ = false;
        leg_target_ = d.target_world;
        beginLeg(std::move(d.plan), now_us, yawOf(state));
        break;
      case ExplorationDecision::Kind::ReturnHome:
        exploration_done_ = true;  // the budget is spent
        if (!home_) {
          finish(c, CommandStatus::Failed,
                 "time to go home, but home was lost when HeRO's position frame broke");
          return c.hold;
        }
        leg_home_ = true;
        leg_target_ = d.target_world;
        if (d.plan.status == PlanStatus::Solved) {
          beginLeg(std::move(d.plan), now_us, yawOf(state));
        } else if (!planLeg(p, d.target_world, now_us, yawOf(state))) {
          finish(c, CommandStatus::Failed, "cannot return home: " + stats_.last_reason);
          return c.hold;
        }
        break;
      case ExplorationDecision::Kind::Done:
        exploration_done_ = true;
        finish(c, CommandStatus::Succeeded, d.reason);
        return c.hold;
      case ExplorationDecision::Kind::NoneReachable:
        finish(c, CommandStatus::Failed, d.reason);
        return c.hold;
    }
  }

  // The budget is checked while a frontier leg is flown, not only when it is chosen: once the
  // time left no longer covers the flight home from here, the leg ends and the next decision
  // turns home.
  if (!leg_home_ && !exploration_.budgetCovers(now_us, p)) {
    leg_.active = false;
    stats_.last_reason = "time budget: the frontier leg is cut short to fly home";
    c.hold = positionHold(p, yawOf(state));
    return c.hold;
  }
  ControlSetpoint sp;
  switch (advanceLeg(now_us, p, sp)) {
    case LegResult::Flying:
      c.hold = positionHold(sp.position_m, sp.yaw_rad);
      return sp;
    case LegResult::Arrived:
      leg_.active = false;
      c.hold = positionHold(sp.position_m, sp.yaw_rad);
      if (leg_home_) finish(c, CommandStatus::Succeeded, "explored and returned home");
      return c.hold;
    case LegResult::Stalled:
    case LegResult::Blocked:
      leg_.active = false;
      c.hold = positionHold(p, yawOf(state));
      if (leg_home_) {
        finish(c, CommandStatus::Failed, "cannot return home: " + stats_.last_reason);
      } else {
        exploration_.markUnreachable(leg_target_, now_us);
        ++stats_.unreachable_marked;
      }
      return c.hold;
  }
  return c.hold;
}

// --- Local ----------------------------------------------------------------------------------

ControlSetpoint MobilityStack::stepLocal(Command& c, TimeUs now_us,
                                         const estimation::HeroState& state) {
  switch (c.kind) {
    case Kind::WallFollow: {
      if (!c.begun) {
        c.begun = true;
        WallFollowParams p = params_.wall_follow;
        p.speed_m_s = c.value;
        p.mode = c.side;
        wall_follower_ = WallFollower(p);
      }
      const LocalCommand cmd = wall_follower_.update(corridor_, state, now_us);
      const bool bad = cmd.status == LocalStatus::DeadEnd || cmd.status == LocalStatus::NoWalls;
      if (!bad) {
        c.bad = false;
      } else if (!c.bad) {
        c.bad = true;
        c.bad_since_us = now_us;
      }
      if (c.bad && seconds(c.bad_since_us, now_us) >= params_.wall_follow_grace_s) {
        c.hold = hoverSetpoint();
        finish(c, CommandStatus::Failed,
               std::string("wall following: ") + toString(cmd.status) + " for " +
                   std::to_string(params_.wall_follow_grace_s) + " s (" + corridor_.reason + ")");
        return c.hold;
      }
      return cmd.setpoint;
    }
    case Kind::AltitudeHold:
      if (!c.begun) {
        c.begun = true;
        c.hold = altitudeHoldAt(std::isnan(c.value) ? heightOf(state) : c.value);
      }
      return c.hold;
    case Kind::Hover:
    default:
      c.begun = true;
      c.hold = hoverSetpoint();
      return c.hold;
  }
}

// --- Lander ---------------------------------------------------------------------------------

ControlSetpoint MobilityStack::stepLander(Command& c, TimeUs now_us,
                                          const estimation::HeroState& state,
                                          const controllers::ControllerStatus& controller) {
  switch (c.kind) {
    case Kind::Takeoff: {
      if (!c.begun) {
        c.begun = true;
        c.takeoff_position = positionGood(state);
        c.goal = state.p_world;
        c.start_z_m = heightOf(state);
        c.begun_us = now_us;
        c.hold.yaw_rad = yawOf(state);
        // The body's z axis against the vertical, while still on the floor.
        const double up = (state.q_world_body.normalized() * Eigen::Vector3d::UnitZ()).z();
        const double tilt_rad = std::acos(std::clamp(up, -1.0, 1.0));
        if (landed_ && state.valid && state.quality.att &&
            tilt_rad > params_.max_takeoff_tilt_rad) {
          c.hold = ControlSetpoint{};  // motors stay off
          finish(c, CommandStatus::Failed,
                 "the vehicle lies tilted " + std::to_string(tilt_rad * 180.0 / std::numbers::pi) +
                     " deg on the floor: no take-off");
          return c.hold;
        }
      }
      if (c.takeoff_position && !positionGood(state)) c.takeoff_position = false;  // stay level
      ControlSetpoint sp;
      sp.mode = ControlMode::Takeoff;
      // h above the floor when a height source measures it; else h above where it began (the
      // position frame need not have its floor at z = 0: after a frame break, or on another level).
      sp.height_m = state.height_measured ? c.value : c.start_z_m + c.value;
      sp.climb_rate_m_s = params_.takeoff_climb_rate_m_s;
      if (c.takeoff_position) {
        sp.takeoff_lateral = controllers::TakeoffLateral::Position;
        sp.position_m = c.goal;
        sp.yaw_rad = c.hold.yaw_rad;
      } else {
        sp.takeoff_lateral = controllers::TakeoffLateral::Level;
      }
      c.hold = sp;  // Takeoff holds the height once reached
      if (controller.takeoff_complete && controller.mode == ControlMode::Takeoff) {
        finish(c, CommandStatus::Succeeded, "");
      } else if (toSeconds(now_us - c.begun_us) >
                 c.value / params_.takeoff_climb_rate_m_s + params_.takeoff_timeout_margin_s) {
        finish(c, CommandStatus::Failed,
               "the take-off did not reach its height within " +
                   std::to_string(c.value / params_.takeoff_climb_rate_m_s +
                                  params_.takeoff_timeout_margin_s) +
                   " s");
      }
      return sp;
    }
    case Kind::AttitudeLand:
    case Kind::OpenLoopLand:
    default: {
      const bool attitude = c.kind == Kind::AttitudeLand;
      if (!c.begun) {
        c.begun = true;
        if (attitude) {
          attitude_landing_.start(now_us);
          rock_around_ = RockAround{};  // what a scan saw before the landing began is elsewhere
        } else {
          open_loop_landing_.start(now_us);
        }
      }
      const ControlSetpoint sp =
          attitude ? attitude_landing_.step(state, now_us, controller,
                                            params_.landing_keep_off_rock ? &rock_around_ : nullptr)
                   : open_loop_landing_.step(state, now_us, controller);
      const LandingStatus ls = attitude ? attitude_landing_.status() : open_loop_landing_.status();
      if (ls == LandingStatus::Landed) {
        c.hold = ControlSetpoint{};  // on the floor: motors stay off
        finish(c, CommandStatus::Succeeded, "");
        return c.hold;
      }
      if (ls == LandingStatus::Failed) {
        c.hold = sp;
        finish(c, CommandStatus::Failed,
               attitude ? attitude_landing_.reason() : open_loop_landing_.reason());
        return sp;
      }
      return sp;
    }
  }
}

}  // namespace hero::planners
