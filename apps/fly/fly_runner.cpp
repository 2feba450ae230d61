#include "apps/fly/fly_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "apps/fly/sim_loop.hpp"
#include "estimation/imu/so3.hpp"
#include "planners/local/corridor_estimator.hpp"
#include "planners/local/wall_follower.hpp"
#include "sim/sensors/lidar_cloud.hpp"

namespace hero::fly {
namespace {

constexpr TimeUs kSettleUs = 1'000'000;     // segment errors are counted after this settling time
constexpr TimeUs kInitWaitUs = 15'000'000;  // longest wait for a valid estimate before take-off
constexpr TimeUs kStoppedUs = 1'000'000;    // a wall_follow stopped this long at an obstacle ends
constexpr double kStoppedSpeed_m_s = 0.1;   // "stopped": estimated horizontal speed below this

Eigen::Matrix3d yawRotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// Where p_world is across the nearest tunnel of the world: the signed horizontal offset from the
// centre line (positive to the left of the segment's polyline direction), the half width there and
// the polyline direction. Chambers and junction columns are not tunnels: the nearest segment wins.
struct CentreLineOffset {
  bool found = false;
  double offset_m = 0.0;
  double half_width_m = 0.0;
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

CentreLineOffset nearestCentreLine(const sim::MineDescription& d, const Eigen::Vector3d& p_world) {
  CentreLineOffset best;
  double best_distance = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d p = p_world.head<2>();
  for (const sim::SegmentSpec& seg : d.segments) {
    for (std::size_t i = 1; i < seg.points_m.size(); ++i) {
      const Eigen::Vector2d a = seg.points_m[i - 1].head<2>(), b = seg.points_m[i].head<2>();
      const Eigen::Vector2d ab = b - a;
      const double length = ab.norm();
      if (length < 1e-9) continue;
      const Eigen::Vector2d u = ab / length;
      const double f = std::clamp((p - a).dot(u) / length, 0.0, 1.0);
      const Eigen::Vector2d foot = a + f * ab;
      const double distance = (p - foot).norm();
      if (distance >= best_distance) continue;
      best_distance = distance;
      best.found = true;
      best.direction = u;
      best.offset_m = u.x() * (p - foot).y() - u.y() * (p - foot).x();
      const double w0 =
          seg.width_m.empty() ? 0.0 : seg.width_m[std::min(i - 1, seg.width_m.size() - 1)];
      const double w1 =
          seg.width_m.empty() ? 0.0 : seg.width_m[std::min(i, seg.width_m.size() - 1)];
      best.half_width_m = 0.5 * (w0 + f * (w1 - w0));
    }
  }
  return best;
}

// Only wall_follow needs the LiDAR (local_hover is zero velocity): other missions do not pay for
// the scans.
bool usesLidar(const FlyMission& m) {
  for (const Segment& s : m.segments) {
    if (s.type == SegmentType::WallFollow) return true;
  }
  return false;
}

// Running error statistics of one segment.
struct ErrorStats {
  double sum_sq = 0.0;
  double max = 0.0;
  long n = 0;
  void add(double e) {
    sum_sq += e * e;
    max = std::max(max, e);
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }
};

}  // namespace

struct FlyRun::Impl final : SimClient {
  Impl(const FlyMission& mission, const sim::MineWorld& w)
      : m(mission),
        world(w),
        stack(stackConfigOf(mission)),
        loop(mission, w, usesLidar(mission), stack) {
    for (const auto& sc : m.resiliency.streams) result.stream_names.push_back(sc.name);
    if (const sim::LidarModel* lidar = loop.lidar()) {
      corridor_estimator.reserve(static_cast<std::size_t>(lidar->params().rings) *
                                 static_cast<std::size_t>(lidar->params().columns));
    }
    result.rows.reserve(
        static_cast<std::size_t>(std::min(m.max_duration_s * m.csv_rate_hz, 200'000.0)) + 2);
  }

  // Truth in the mission frame.
  Eigen::Vector3d missionPosition() const { return loop.missionPosition(); }
  Eigen::Vector3d missionVelocity() const { return loop.missionVelocity(); }
  double missionYaw() const { return loop.missionYaw(); }
  double heightAboveFloor() const { return loop.heightAboveFloor(); }
  TimeUs now() const { return loop.now(); }
  controllers::ControllerStatus controllerStatus() const { return loop.controllerStatus(); }

  void step() {
    loop.step(*this);
    if (loop.crashed()) {
      result.crashed = true;
      result.crash = loop.truth().crash;
      done = true;
    }
    if (loop.timeUp()) done = true;
  }

  // The corridor from each scan with the estimate's attitude (the latest HeroState, at most one
  // controller period old).
  void onScan(const pcl::PointCloud<estimation::LidarPoint>& cloud) override {
    corridor =
        corridor_estimator.estimate(cloud, loop.lidar()->params().T_body_lidar, loop.estimate());
  }

  // The true lateral offset from the nearest tunnel centre line, + left of where the vehicle faces.
  CentreLineOffset trueOffset() const {
    CentreLineOffset c = nearestCentreLine(world.description(), loop.truth().p_world);
    const double yaw = estimation::so3::headingOf(loop.truth().q_world_body);
    if (c.direction.dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw))) < 0.0) {
      c.offset_m = -c.offset_m;
      c.direction = -c.direction;
    }
    return c;
  }

  // The segment script flies every setpoint (the stack has no mission half).
  std::optional<controllers::ControlSetpoint> setpoint(const estimation::HeroState& hero) override {
    controllers::ControlSetpoint sp;
    if (segment < 0) {
      // Before take-off the streams initialise on the floor; the motors stay off until HeRO has
      // an estimate (or the wait runs out and the first segment starts anyway).
      if (hero.valid || now() >= kInitWaitUs) enterSegment(0, hero);
    }
    if (segment >= 0 && segment < static_cast<int>(m.segments.size())) {
      sp = segmentSetpoint(hero);
    }
    return sp;
  }

  void enterSegment(int index, const estimation::HeroState& hero) {
    if (segment >= 0 && segment < static_cast<int>(m.segments.size())) closeSegment();
    segment = index;
    if (segment >= static_cast<int>(m.segments.size())) {
      done = true;
      return;
    }
    const Segment& s = m.segments[static_cast<std::size_t>(segment)];
    seg_start_us = now();
    stats = {};
    speed_sum = 0.0;
    speed_n = 0;
    seg_completed = false;
    local_status = nullptr;
    travelled_m = 0.0;
    stopped_since_us = -1;
    const Eigen::Vector3d p_est = hero.valid ? hero.p_world : Eigen::Vector3d::Zero();
    const double yaw_est = hero.valid ? estimation::so3::headingOf(hero.q_world_body) : 0.0;
    ref_yaw = s.yaw_rad.value_or(yaw_est);
    switch (s.type) {
      case SegmentType::Takeoff:
      case SegmentType::Hover:
        ref_p = s.position_m.value_or(p_est);
        break;
      case SegmentType::Waypoints:
        path.assign(1, p_est);
        path.insert(path.end(), s.points_m.begin(), s.points_m.end());
        path_s = 0.0;
        ref_p = p_est;
        break;
      case SegmentType::WallFollow: {
        planners::WallFollowParams p;
        p.speed_m_s = s.speed_m_s;
        p.mode = s.wall_mode;
        p.wall_distance_m = s.wall_distance_m;
        p.stop_distance_m = s.stop_distance_m;
        if (s.hold_height_m) p.height_m = *s.hold_height_m;
        follower = planners::WallFollower(p);
        break;
      }
      case SegmentType::LocalHover:
        ref_p = missionPosition();  // the truth, only to measure the drift
        break;
      default:
        break;
    }
  }

  void closeSegment() { result.segments.push_back(currentSegment()); }

  // The current segment's result as it stands now.
  SegmentResult currentSegment() const {
    const Segment& s = m.segments[static_cast<std::size_t>(segment)];
    SegmentResult r;
    r.label = s.label;
    r.type = s.type;
    r.start_s = static_cast<double>(seg_start_us) * 1e-6;
    r.end_s = static_cast<double>(now()) * 1e-6;
    r.completed = seg_completed;
    r.tracked = trackedQuantity(s.type);
    r.rms_error = r.tracked.empty() ? std::numeric_limits<double>::quiet_NaN() : stats.rms();
    r.max_error = r.tracked.empty() ? std::numeric_limits<double>::quiet_NaN() : stats.max;
    r.mean_speed_m_s = speed_n > 0 ? speed_sum / static_cast<double>(speed_n) : 0.0;
    if (local_status) r.local_status = local_status;
    return r;
  }

  static std::string trackedQuantity(SegmentType type) {
    switch (type) {
      case SegmentType::Takeoff:
        return "horizontal position (m)";
      case SegmentType::Hover:
      case SegmentType::Waypoints:
        return "position (m)";
      case SegmentType::Velocity:
        return "velocity (m/s)";
      case SegmentType::AltitudeHold:
        return "height (m)";
      case SegmentType::WallFollow:
        return "lateral offset from the followed line (m)";
      case SegmentType::LocalHover:
        return "horizontal drift (m)";
      default:
        return "";
    }
  }

  // The setpoint of the current segment, its goal test and its tracking error.
  controllers::ControlSetpoint segmentSetpoint(const estimation::HeroState& hero) {
    const Segment& s = m.segments[static_cast<std::size_t>(segment)];
    const TimeUs t = now();
    const double dt_s = static_cast<double>(loop.controlPeriodUs()) * 1e-6;
    const double elapsed_s = static_cast<double>(t - seg_start_us) * 1e-6;
    const bool settled = t - seg_start_us >= kSettleUs;
    controllers::ControlSetpoint sp;
    sp.yaw_rad = ref_yaw;
    bool goal = false;
    double error = 0.0;
    const Eigen::Vector3d p_true = missionPosition();
    switch (s.type) {
      case SegmentType::Takeoff:
        sp.mode = controllers::ControlMode::Takeoff;
        sp.position_m = ref_p;
        sp.height_m = s.height_m;
        sp.climb_rate_m_s = s.climb_rate_m_s;
        goal = controllerStatus().takeoff_complete;
        error = (p_true - ref_p).head<2>().norm();
        break;
      case SegmentType::Hover:
        sp.mode = controllers::ControlMode::Position;
        sp.position_m = ref_p;
        goal = elapsed_s >= s.duration_s;
        error = (p_true - ref_p).norm();
        break;
      case SegmentType::Waypoints: {
        advanceCarrot(s.speed_m_s * dt_s);
        sp.mode = controllers::ControlMode::Position;
        sp.position_m = ref_p;
        sp.velocity_m_s = ref_v;
        const bool at_end = path_s >= pathLength() - 1e-9;
        goal = at_end && hero.valid && (hero.p_world - path.back()).norm() <= s.tolerance_m;
        error = (p_true - ref_p).norm();
        break;
      }
      case SegmentType::Velocity: {
        sp.mode = controllers::ControlMode::Velocity;
        sp.velocity_m_s = s.velocity_m_s;
        sp.yaw_rate_rad_s = s.yaw_rate_rad_s;
        goal = elapsed_s >= s.duration_s;
        const Eigen::Vector3d v_heading = yawRotation(missionYaw()).transpose() * missionVelocity();
        error = (v_heading - s.velocity_m_s).norm();
        break;
      }
      case SegmentType::AltitudeHold: {
        sp.mode = controllers::ControlMode::AltitudeHold;
        sp.height_m = s.height_m;
        sp.yaw_rate_rad_s = s.yaw_rate_rad_s;
        goal = elapsed_s >= s.duration_s;
        const double h_true = std::isfinite(hero.height_m) ? heightAboveFloor() : p_true.z();
        error = std::abs(h_true - s.height_m);
        break;
      }
      case SegmentType::AttitudeLand:
        sp.mode = controllers::ControlMode::AttitudeLand;
        goal = controllerStatus().landed;
        break;
      case SegmentType::OpenLoopLand:
        sp.mode = controllers::ControlMode::OpenLoopLand;
        goal = controllerStatus().landed;
        break;
      case SegmentType::Wait:
        sp.mode = controllers::ControlMode::Idle;
        goal = elapsed_s >= s.duration_s;
        break;
      case SegmentType::WallFollow: {
        const planners::LocalCommand cmd = follower.update(corridor, hero, t);
        sp = cmd.setpoint;
        local_status = planners::toString(cmd.status);
        // Distance on the estimated velocity: Local has no position.
        double speed_est = std::numeric_limits<double>::quiet_NaN();
        if (hero.valid && hero.v_body.allFinite()) {
          speed_est = (hero.q_world_body * hero.v_body).head<2>().norm();
          travelled_m += speed_est * dt_s;
        }
        const bool stopped = (cmd.status == planners::LocalStatus::Blocked ||
                              cmd.status == planners::LocalStatus::DeadEnd) &&
                             speed_est < kStoppedSpeed_m_s;
        if (!stopped) {
          stopped_since_us = -1;
        } else if (stopped_since_us < 0) {
          stopped_since_us = t;
        }
        goal = (s.duration_s > 0.0 && elapsed_s >= s.duration_s) ||
               (s.distance_m > 0.0 && travelled_m >= s.distance_m) ||
               (stopped_since_us >= 0 && t - stopped_since_us >= kStoppedUs);
        const CentreLineOffset c = trueOffset();
        double reference = 0.0;
        if (s.wall_mode == planners::WallMode::Left) reference = c.half_width_m - s.wall_distance_m;
        if (s.wall_mode == planners::WallMode::Right)
          reference = s.wall_distance_m - c.half_width_m;
        error = std::abs(c.offset_m - reference);
        break;
      }
      case SegmentType::LocalHover:
        sp = planners::hoverSetpoint();
        local_status = planners::toString(planners::LocalStatus::Hovering);
        goal = elapsed_s >= s.duration_s;
        error = (p_true - ref_p).head<2>().norm();
        break;
    }
    if (settled) stats.add(error);
    speed_sum += missionVelocity().head<2>().norm();
    ++speed_n;
    if (goal) seg_completed = true;
    const bool timed_out = !isTimed(s.type) &&
                           !(s.type == SegmentType::WallFollow && s.duration_s > 0.0) &&
                           elapsed_s >= s.timeout_s;
    if (goal || timed_out) enterSegment(segment + 1, hero);
    return sp;
  }

  double pathLength() const {
    double l = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
    return l;
  }

  // Moves the waypoint reference `ds` metres along the path; its velocity is the cruise speed
  // along the current leg, zero at the end.
  void advanceCarrot(double ds) {
    const double length = pathLength();
    path_s = std::min(path_s + ds, length);
    ref_v.setZero();
    if (path_s >= length - 1e-9) {  // at the end: hold the last point, no feed-forward
      ref_p = path.back();
      return;
    }
    double s = path_s;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Eigen::Vector3d leg = path[i] - path[i - 1];
      const double len = leg.norm();
      if (s <= len || i + 1 == path.size()) {
        const double f = len > 1e-9 ? std::min(1.0, s / len) : 1.0;
        ref_p = path[i - 1] + f * leg;
        if (f < 1.0 && len > 1e-9)
          ref_v = leg / len * (ds / (static_cast<double>(loop.controlPeriodUs()) * 1e-6));
        return;
      }
      s -= len;
    }
  }

  void record() override {
    const estimation::HeroState& hero = loop.estimate();
    StateRow row;
    row.t_s = static_cast<double>(now()) * 1e-6;
    row.segment = segment;
    if (segment >= 0 && segment < static_cast<int>(m.segments.size())) {
      const SegmentType type = m.segments[static_cast<std::size_t>(segment)].type;
      if (type == SegmentType::Takeoff || type == SegmentType::Hover ||
          type == SegmentType::Waypoints) {
        row.p_ref = ref_p;
      }
    }
    row.p_true = missionPosition();
    row.v_true = missionVelocity();
    row.yaw_true_rad = std::remainder(missionYaw(), 2.0 * std::numbers::pi);
    row.height_true_m = heightAboveFloor();
    row.est_valid = hero.valid;
    row.p_est = hero.p_world;
    row.v_est = hero.q_world_body * hero.v_body;
    row.yaw_est_rad = estimation::so3::headingOf(hero.q_world_body);
    row.height_est_m = hero.height_m;
    row.quality = hero.quality;
    row.selected = hero.selected;
    row.dust_density = loop.dustHere();
    row.on_floor = loop.truth().on_floor;
    row.control_mode = controllers::toString(controllerStatus().active);
    row.input_fault = controllers::toString(controllerStatus().input_fault);
    if (loop.lidar() != nullptr) {
      row.local_status = local_status ? local_status : "";
      row.offset_est_m = corridor.offset_m;
      row.free_ahead_est_m = corridor.free_ahead_m;
      row.offset_true_m = trueOffset().offset_m;
    }
    result.rows.push_back(row);
  }

  FlyMission m;
  const sim::MineWorld& world;
  runtime::StackStep stack;
  SimLoop loop;
  bool done = false;

  int segment = -1;  // -1: waiting on the floor for the estimate
  TimeUs seg_start_us = 0;
  bool seg_completed = false;
  ErrorStats stats;
  Eigen::Vector3d ref_p = Eigen::Vector3d::Zero(), ref_v = Eigen::Vector3d::Zero();
  double ref_yaw = 0.0;
  std::vector<Eigen::Vector3d> path;
  double path_s = 0.0;
  double speed_sum = 0.0;
  long speed_n = 0;

  // Local segments: the corridor from the LiDAR (missions with wall_follow only).
  planners::CorridorEstimator corridor_estimator;
  planners::CorridorEstimate corridor;
  planners::WallFollower follower;
  const char* local_status = nullptr;  // the follower's, in a wall_follow segment
  double travelled_m = 0.0;
  TimeUs stopped_since_us = -1;

  FlyResult result;
};

FlyRun::FlyRun(const FlyMission& mission, const sim::MineWorld& world)
    : impl_(std::make_unique<Impl>(mission, world)) {}
FlyRun::~FlyRun() = default;

void FlyRun::advance(TimeUs dt_us) {
  const TimeUs end = impl_->now() + dt_us;
  while (!impl_->done && impl_->now() + SimLoop::kStepUs <= end) impl_->step();
}

void FlyRun::runToEnd(const std::function<void(double)>& progress, const StopFlag* stop) {
  int last_percent = -1;
  while (!impl_->done) {
    if (stop != nullptr && *stop != 0) {
      impl_->result.stop_request = *stop;
      break;
    }
    impl_->step();
    if (progress) {
      const TimeUs t = impl_->now(), max_us = impl_->loop.maxUs();
      const int percent = static_cast<int>(100 * t / std::max<TimeUs>(1, max_us));
      if (percent != last_percent && t % 1'000'000 == 0) {
        last_percent = percent;
        progress(static_cast<double>(t) / static_cast<double>(max_us));
      }
    }
  }
  if (progress && impl_->result.stop_request == 0) progress(1.0);
}

bool FlyRun::finished() const {
  return impl_->done;
}
TimeUs FlyRun::now() const {
  return impl_->now();
}
const sim::QuadrotorState& FlyRun::truth() const {
  return impl_->loop.truth();
}
const estimation::HeroState& FlyRun::estimate() const {
  return impl_->loop.estimate();
}

FlyResult FlyRun::result() const {
  FlyResult r = impl_->result;
  if (impl_->segment >= 0 && impl_->segment < static_cast<int>(impl_->m.segments.size())) {
    r.segments.push_back(impl_->currentSegment());  // the running one, as it stands
  }
  r.sim_time_s = static_cast<double>(impl_->now()) * 1e-6;
  const SimLoop& loop = impl_->loop;
  r.landed = loop.truth().landed && !loop.controllerStatus().motors_armed;
  r.last_touchdown = loop.truth().last_touchdown;
  r.max_position_error_m = loop.maxPositionErrorM();
  r.switches = loop.switches();
  r.reinit_requests = loop.reinitRequests();
  r.events = loop.events();
  r.event_log = loop.eventLog();
  return r;
}

}  // namespace hero::fly
