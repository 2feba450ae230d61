#include "apps/explore/explore_runner.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <utility>

#include "apps/explore/run_lcm_log.hpp"
#include "apps/fly/sim_loop.hpp"
#include "estimation/imu/so3.hpp"
#include "executive/bt/observers/btlog_writer.hpp"
#include "executive/bt/tree.hpp"
#include "mobility_services/service_requirements.hpp"
#include "runtime/stack_step.hpp"
#include "sim/sensors/lidar_cloud.hpp"

namespace hero::explore {
namespace {

std::string csvHead(TimeUs t_us) {
  char head[32];
  std::snprintf(head, sizeof head, "%.3f,", static_cast<double>(t_us) * 1e-6);
  return head;
}

// Every action of the tree that runs: its span, and a "bt" event when it starts and ends.
// Instant actions (scripts, AlwaysSuccess) never run and are not recorded.
class ActionRecorder final : public bt::TreeObserver {
 public:
  explicit ActionRecorder(RunLcmLog* log) : log_(log) {}

  void onTransition(std::uint64_t, TimeUs now_us, const bt::TreeNode& node, bt::NodeStatus from,
                    bt::NodeStatus to) override {
    if (node.kind() != bt::NodeKind::Action) return;
    const double t_s = static_cast<double>(now_us) * 1e-6;
    const bool starts = to == bt::NodeStatus::Running && from != bt::NodeStatus::Running;
    const bool ends = from == bt::NodeStatus::Running && to != bt::NodeStatus::Running;
    if (log_ != nullptr && (starts || ends)) {
      log_->btTransition(now_us, node.uid(), node.id(), node.name(), node.path(), from, to);
    }
    if (starts) {
      open_.emplace_back(node.uid(), spans_.size());
      spans_.push_back({node.id(), node.name(), t_s, t_s, bt::toString(to)});
      events_.push_back(csvHead(now_us) + "bt," + node.name() + "," + bt::toString(from) + "," +
                        bt::toString(to) + ",\"" + node.id() + " " + node.path() + "\"");
    } else if (ends) {
      const auto it = std::find_if(open_.begin(), open_.end(),
                                   [&](const auto& o) { return o.first == node.uid(); });
      if (it == open_.end()) return;
      ActionSpan& span = spans_[it->second];
      span.end_s = t_s;
      span.status = bt::toString(to);
      open_.erase(it);
      events_.push_back(csvHead(now_us) + "bt," + node.name() + "," + bt::toString(from) + "," +
                        bt::toString(to) + ",\"" + node.id() + " " + node.path() + "\"");
    }
  }

  // The action started last among those still running ("" when none).
  std::string running() const {
    return open_.empty() ? std::string() : spans_[open_.back().second].action;
  }
  std::vector<ActionSpan> spans(double now_s) const {
    std::vector<ActionSpan> out = spans_;
    for (const auto& o : open_) out[o.second].end_s = now_s;
    return out;
  }
  const std::vector<std::string>& events() const { return events_; }

 private:
  RunLcmLog* log_;
  std::vector<std::pair<std::uint16_t, std::size_t>> open_;  // uid, index in spans_
  std::vector<ActionSpan> spans_;
  std::vector<std::string> events_;
};

// The stack of the mission: HeRO and the controller of its vehicle, its tree and mobility services.
runtime::StackConfig stackConfigOf(const ExploreMission& m) {
  runtime::StackConfig config = fly::stackConfigOf(m.sim);
  runtime::MissionConfig mission;
  mission.tree_path = m.tree_path;
  mission.tick_rate_hz = m.tick_rate_hz;
  mission.stack = m.stack;
  config.mission = std::move(mission);
  return config;
}

}  // namespace

struct ExploreRun::Impl final : fly::SimClient {
  Impl(const ExploreMission& mission, const sim::MineWorld& world, const ExploreOutputs& out)
      : m(mission),
        stack_step(stackConfigOf(m)),
        loop(m.sim, world, true, stack_step),
        stack(*stack_step.executive().mobility()),
        tree(*stack_step.executive().tree()),
        lcm_log(out.lcm_log.empty() ? nullptr
                                    : std::make_unique<RunLcmLog>(out.lcm_log, streamNames(m))),
        recorder(lcm_log.get()) {
    tree.addObserver(&recorder);
    if (!out.btlog.empty()) {
      btlog =
          std::make_unique<bt::BtlogWriter>(tree, *stack_step.executive().registry(), out.btlog);
      tree.addObserver(btlog.get());
    }
    rows.reserve(
        static_cast<std::size_t>(std::min(m.sim.max_duration_s * m.sim.csv_rate_hz, 200'000.0)) +
        2);
  }

  ~Impl() override {
    if (btlog) {
      btlog->flush();
      tree.removeObserver(btlog.get());
    }
    tree.removeObserver(&recorder);
  }

  void step() {
    loop.step(*this);
    const sim::QuadrotorState& s = loop.truth();
    if (s.last_touchdown &&
        (touchdowns.empty() || touchdowns.back().stamp_us != s.last_touchdown->stamp_us)) {
      touchdowns.push_back(*s.last_touchdown);
    }
    // A TickError stops the tree and the run; the vehicle kept the last command's setpoint.
    if (loop.crashed() || loop.timeUp() || stack_step.executive().tickFailed()) done = true;
    const std::optional<TimeUs> tree_end_us = stack_step.executive().treeEndUs();
    if (tree_end_us && loop.now() - *tree_end_us >= static_cast<TimeUs>(m.end_hold_s * 1e6)) {
      done = true;
    }
  }

  // Metrics of the flight (truth, once per controller period); the stack's tree and mobility
  // services pick the setpoint.
  std::optional<controllers::ControlSetpoint> setpoint(const estimation::HeroState&) override {
    const Eigen::Vector3d p = loop.missionPosition();
    if (have_last_p) {
      path_length_m += (p - last_p).norm();
    }
    last_p = p;
    have_last_p = true;
    max_distance_m = std::max(max_distance_m, p.norm());
    return std::nullopt;
  }

  void onOdometry(int stream, const estimation::OdometrySample& sample) override {
    if (lcm_log) lcm_log->odometry(stream, sample, loop.now());
  }
  void onImu(const estimation::ImuSample& sample) override {
    if (lcm_log) lcm_log->imu(sample);
  }
  void onEvent(const estimation::ResiliencyEvent& event) override {
    if (lcm_log) lcm_log->event(event);
  }
  void onReinitRequest(const estimation::ReinitRequest& request) override {
    if (lcm_log) lcm_log->reinit(request);
  }

  static std::vector<std::string> streamNames(const ExploreMission& m) {
    std::vector<std::string> names;
    for (const auto& sc : m.sim.resiliency.streams) names.push_back(sc.name);
    return names;
  }

  void record() override {
    const estimation::HeroState& hero = loop.estimate();
    if (lcm_log) lcm_log->state(hero, loop.now());
    ExploreRow row;
    row.t_s = static_cast<double>(loop.now()) * 1e-6;
    row.p_true = loop.missionPosition();
    row.p_est = hero.p_world;
    row.yaw_true_rad = std::remainder(loop.missionYaw(), 2.0 * std::numbers::pi);
    row.yaw_est_rad = estimation::so3::headingOf(hero.q_world_body);
    row.est_valid = hero.valid;
    row.quality = hero.quality;
    row.selected = hero.selected;
    row.best_service = mobility::toString(mobility::availableServices(hero.quality).best);
    row.action = recorder.running();
    row.dust_density = loop.dustHere();
    row.on_floor = loop.truth().on_floor;
    row.control_mode = controllers::toString(loop.controllerStatus().active);
    rows.push_back(std::move(row));
  }

  ExploreMission m;
  runtime::StackStep stack_step;
  fly::SimLoop loop;
  planners::MobilityStack& stack;
  bt::Tree& tree;
  std::unique_ptr<RunLcmLog> lcm_log;
  ActionRecorder recorder;
  std::unique_ptr<bt::BtlogWriter> btlog;

  bool done = false;
  int stop_request = 0;
  std::vector<sim::Touchdown> touchdowns;
  Eigen::Vector3d last_p = Eigen::Vector3d::Zero();
  bool have_last_p = false;
  double path_length_m = 0.0, max_distance_m = 0.0;
  std::vector<ExploreRow> rows;
};

ExploreRun::ExploreRun(const ExploreMission& mission, const sim::MineWorld& world,
                       const ExploreOutputs& outputs)
    : impl_(std::make_unique<Impl>(mission, world, outputs)) {}
ExploreRun::~ExploreRun() = default;

void ExploreRun::advance(TimeUs dt_us) {
  const TimeUs end = impl_->loop.now() + dt_us;
  while (!impl_->done && impl_->loop.now() + fly::SimLoop::kStepUs <= end) impl_->step();
}

void ExploreRun::runToEnd(const std::function<void(const ExploreRun&)>& progress,
                          const StopFlag* stop) {
  while (!impl_->done) {
    if (stop != nullptr && *stop != 0) {
      impl_->stop_request = *stop;
      break;
    }
    impl_->step();
    if (progress && impl_->loop.now() % 1'000'000 == 0) progress(*this);
  }
  if (progress) progress(*this);
}

bool ExploreRun::finished() const {
  return impl_->done;
}
TimeUs ExploreRun::now() const {
  return impl_->loop.now();
}
const sim::QuadrotorState& ExploreRun::truth() const {
  return impl_->loop.truth();
}
const estimation::HeroState& ExploreRun::estimate() const {
  return impl_->loop.estimate();
}
const planners::MobilityStack& ExploreRun::stack() const {
  return impl_->stack;
}
std::string ExploreRun::runningAction() const {
  return impl_->recorder.running();
}

void ExploreRun::saveMap(const std::string& path) const {
  impl_->stack.map().save(path);
}

ExploreResult ExploreRun::result() const {
  const Impl& d = *impl_;
  const fly::SimLoop& loop = d.loop;
  ExploreResult r;
  r.sim_time_s = static_cast<double>(loop.now()) * 1e-6;
  r.crashed = loop.crashed();
  r.crash = loop.truth().crash;
  r.landed = loop.truth().landed && !loop.controllerStatus().motors_armed;
  const runtime::ExecutiveStep& executive = d.stack_step.executive();
  r.tree_status = executive.tickFailed() ? "ERROR" : bt::toString(executive.treeStatus());
  r.tree_error = executive.tickError();
  if (const std::optional<TimeUs> end_us = executive.treeEndUs()) {
    r.tree_end_s = static_cast<double>(*end_us) * 1e-6;
  }
  r.ticks = executive.ticks();
  r.actions = d.recorder.spans(r.sim_time_s);
  for (const ActionSpan& a : r.actions) {
    r.action_seconds[a.action] += a.end_s - a.start_s;
    if (a.action == "Takeoff") ++r.takeoffs;
  }
  r.touchdowns = d.touchdowns;
  const bt::Entry* recoveries = d.tree.rootBlackboard().get("recoveries");
  r.recoveries =
      recoveries != nullptr && recoveries->has_value && recoveries->type == bt::ValueType::Int
          ? static_cast<int>(recoveries->value.i)
          : -1;
  r.tree_reinit_requests = executive.treeReinitRequests();

  // The map against the truth: every known-free leaf's centre in the world, weighted by its voxels.
  const maps::OccupancyMap& map = d.stack.map();
  const maps::MapCounts counts = map.counts();
  r.map_free_voxels = counts.free_voxels;
  r.map_occupied_voxels = counts.occupied_voxels;
  const double res = map.resolution();
  r.map_free_m3 = static_cast<double>(counts.free_voxels) * res * res * res;
  const octomap::OcTree& tree = map.tree();
  double free_true = 0.0, free_all = 0.0;
  // The walls at flight height: the mean height flown over each 5 m cell of the path, and the
  // occupied voxels within 0.4 m of it in that cell or a neighbour (floors, ceilings and walls
  // away from the flight stay out of the top view).
  constexpr double kPathCellM = 5.0, kWallCellM = 0.4, kBandM = 0.4;
  const auto cellOf = [](double v, double size) { return std::lround(std::floor(v / size)); };
  std::map<std::pair<long, long>, std::pair<double, int>> path_z;
  for (const ExploreRow& row : d.rows) {
    if (row.on_floor) continue;
    auto& [sum, n] =
        path_z[{cellOf(row.p_true.x(), kPathCellM), cellOf(row.p_true.y(), kPathCellM)}];
    sum += row.p_true.z();
    ++n;
  }
  const auto atFlightHeight = [&](double x, double y, double z) {
    const long cx = cellOf(x, kPathCellM), cy = cellOf(y, kPathCellM);
    for (long i = cx - 1; i <= cx + 1; ++i) {
      for (long j = cy - 1; j <= cy + 1; ++j) {
        const auto it = path_z.find({i, j});
        if (it != path_z.end() && std::abs(z - it->second.first / it->second.second) < kBandM)
          return true;
      }
    }
    return false;
  };
  std::set<std::pair<long, long>> wall_cells;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) {
      if (atFlightHeight(it.getX(), it.getY(), it.getZ())) {
        wall_cells.emplace(cellOf(it.getX(), kWallCellM), cellOf(it.getY(), kWallCellM));
      }
      continue;
    }
    const double voxels = std::pow(it.getSize() / res, 3.0);
    const Eigen::Vector3d p_mission(it.getX(), it.getY(), it.getZ());
    const Eigen::Vector3d p_world = loop.missionOrigin() + loop.missionRotation() * p_mission;
    free_all += voxels;
    if (loop.world().isFree(p_world)) free_true += voxels;
  }
  r.map_free_true_fraction = free_all > 0.0 ? free_true / free_all : 0.0;
  r.map_occupied_xy.reserve(wall_cells.size());
  for (const auto& [cx, cy] : wall_cells) {
    r.map_occupied_xy.emplace_back(
        static_cast<float>((static_cast<double>(cx) + 0.5) * kWallCellM),
        static_cast<float>((static_cast<double>(cy) + 0.5) * kWallCellM));
  }

  r.path_length_m = d.path_length_m;
  r.max_distance_from_start_m = d.max_distance_m;
  r.max_position_error_m = loop.maxPositionErrorM();
  r.switches = loop.switches();
  r.frame_breaks = loop.estimate().frame_breaks;
  r.reinit_requests = loop.reinitRequests();
  r.stack = d.stack.stats();
  r.event_log = loop.eventLog();
  const std::vector<std::string>& bt_events = d.recorder.events();
  r.event_log.insert(r.event_log.end(), bt_events.begin(), bt_events.end());
  std::stable_sort(
      r.event_log.begin(), r.event_log.end(), [](const std::string& a, const std::string& b) {
        return std::stod(a.substr(0, a.find(','))) < std::stod(b.substr(0, b.find(',')));
      });
  r.stream_names = Impl::streamNames(d.m);
  r.lcm_messages = d.lcm_log ? d.lcm_log->messages() : 0;
  r.rows = d.rows;
  r.stop_request = d.stop_request;
  r.battery_fraction = loop.batteryFraction();
  return r;
}

}  // namespace hero::explore
