#include "apps/fly/sim_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "controllers/attitude_estimator.hpp"
#include "estimation/imu/so3.hpp"
#include "estimation/reinit_request.hpp"
#include "estimation/resiliency_event.hpp"
#include "estimation/stream_state.hpp"
#include "sim/environment/environment.hpp"
#include "sim/odometry/emulated_stream.hpp"
#include "sim/sensors/imu_model.hpp"
#include "sim/sensors/lidar_cloud.hpp"

namespace hero::fly {
namespace {

controllers::ControllerParams controllerParamsOf(const FlyMission& m) {
  controllers::ControllerParams p = m.controller;
  p.vehicle = vehicleModelOf(m.vehicle);
  p.nominal_dt_s = 1.0 / m.controller_rate_hz;
  return p;
}

TimeUs periodUs(double rate_hz) {
  return static_cast<TimeUs>(std::llround(1e6 / rate_hz));
}

}  // namespace

controllers::VehicleModel vehicleModelOf(const sim::QuadrotorParams& p) {
  controllers::VehicleModel v;
  v.mass_kg = p.mass_kg;
  v.inertia_kg_m2 = p.inertia_kg_m2;
  v.gravity_m_s2 = p.gravity_m_s2;
  v.max_total_thrust_n =
      4.0 * p.thrust_coeff_n_s2 * p.motor_speed_max_rad_s * p.motor_speed_max_rad_s;
  v.motor_time_constant_s = p.motor_time_constant_s;
  v.drag_n_s_m = p.drag_n_s_m;
  // Half of what the rotors give around hover, so a torque request never eats the collective.
  const double weight = p.mass_kg * p.gravity_m_s2;
  const double lever_m = p.arm_length_m / std::sqrt(2.0);
  v.max_torque_nm = {0.5 * lever_m * weight, 0.5 * lever_m * weight,
                     0.5 * p.torque_coeff_n_m_s2 / p.thrust_coeff_n_s2 * weight};
  return v;
}

runtime::StackConfig stackConfigOf(const FlyMission& mission) {
  runtime::StackConfig config;
  config.resiliency = mission.resiliency;
  config.controller = controllerParamsOf(mission);
  return config;
}

struct SimLoop::Impl {
  Impl(const FlyMission& mission, const sim::MineWorld& w, bool with_lidar,
       runtime::StackStep& stack_step)
      : m(mission),
        world(w),
        quad(m.vehicle,
             sim::VehicleWorld{[&w](double x, double y) { return w.floorHeightAt(x, y); },
                               [&w](const Eigen::Vector3d& p) { return w.isFree(p); }}),
        env(m.environment),
        stack(stack_step),
        autopilot_estimator(m.autopilot_estimator) {
    for (std::size_t i = 0; i < m.imus.size(); ++i) {
      sim::ImuNoiseParams noise = m.imu;
      noise.initial_gyro_bias_rad_s = m.imus[i].initial_gyro_bias_rad_s;
      noise.initial_accel_bias_m_s2 = m.imus[i].initial_accel_bias_m_s2;
      // The first IMU keeps the seed a single-IMU vehicle has always had.
      imus.emplace_back(noise, m.seed * 7919 + 1 + 104'723 * i);
      const auto& sources = m.resiliency.imu.sources;
      int source = -1;
      if (sources.empty()) {
        if (i == 0) source = 0;
      } else {
        source = stack.imuSourceIndex(m.imus[i].name);
      }
      hero_source.push_back(source);
      if (m.imus[i].name == m.autopilot_imu) autopilot_imu = static_cast<int>(i);
    }
    state = quad.restingAt(m.start_x_m, m.start_y_m, m.start_yaw_rad, 0);
    if (!world.isFree(state.p_world)) {
      throw MissionError(m.source + ": the start (" + std::to_string(m.start_x_m) + ", " +
                         std::to_string(m.start_y_m) + ") is not in free space of " +
                         world.description().name);
    }
    p0 = state.p_world;
    R0 = Eigen::AngleAxisd(m.start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (std::size_t i = 0; i < m.emulated_streams.size(); ++i) {
      streams.emplace_back(m.emulated_streams[i], m.seed * 1'000'003 + 17 * (i + 1));
      const int index = stack.streamIndex(m.emulated_streams[i].name);
      if (index < 0)
        throw MissionError("stream '" + m.emulated_streams[i].name + "' not configured");
      logic_index.push_back(index);
    }
    samples.reserve(64);
    control_period_us = periodUs(m.controller_rate_hz);
    imu_period_us = periodUs(m.imu.rate_hz);
    row_period_us = periodUs(m.csv_rate_hz);
    if (with_lidar) {
      lidar = std::make_unique<sim::LidarModel>(world, sim::LidarParams{}, m.seed * 104'729 + 3);
      lidar_period_us = periodUs(lidar->params().rate_hz);
    }
    max_us = static_cast<TimeUs>(m.max_duration_s * 1e6);
    if (m.battery) battery.emplace(*m.battery);
  }

  double heightAboveFloor() const {
    return state.p_world.z() - world.floorHeightAt(state.p_world.x(), state.p_world.y());
  }
  Eigen::Vector3d missionPosition() const { return R0.transpose() * (state.p_world - p0); }

  void step(SimClient& client) {
    if (crashed) return;
    t += kStepUs;
    state = quad.step(state, wrench, kStepUs);
    if (state.crash) {
      crashed = true;
      return;
    }
    const double thrust_n = quad.totalThrust(state.motor_speed_rad_s);
    const double thrust_over_weight = thrust_n / (m.vehicle.mass_kg * m.vehicle.gravity_m_s2);
    if (battery) battery->step(thrust_n, static_cast<double>(kStepUs) * 1e-6);
    const double height = heightAboveFloor();
    env.step(t, state.p_world, std::max(0.0, height), thrust_over_weight);
    const sim::EnvironmentConditions here = env.at(state.p_world);
    dust_here = here.dust_density;
    if (lidar && t >= next_scan_us) {
      next_scan_us += lidar_period_us;
      if (env.delivers(sim::SensorId::Lidar, t)) {
        Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
        T_world_body.linear() = state.q_world_body.normalized().toRotationMatrix();
        T_world_body.translation() = state.p_world;
        lidar->scan(T_world_body, t, here, scan);
        sim::toPointCloud(scan, cloud);
        stack.addScan(cloud, t);
        client.onScan(cloud);
      }
    }

    sim::EmulatedTruth truth;
    truth.stamp_us = t;
    truth.p_world = state.p_world;
    truth.v_world = state.v_world;
    truth.q_world_body = state.q_world_body;
    truth.omega_body = state.omega_body;
    truth.height_above_floor_m = std::max(0.0, height);
    truth.landed = state.landed;
    for (std::size_t i = 0; i < streams.size(); ++i) {
      samples.clear();
      streams[i].step(truth, here, env, samples);
      for (const auto& s : samples) {
        stack.addOdometry(logic_index[i], s);
        client.onOdometry(logic_index[i], s);
      }
    }
    // The IMU reports the mean of its period (as a real one filters and decimates internally),
    // so a touchdown's short deceleration spike is seen whatever its phase.
    imu_force_sum += quad.specificForceBody(state);
    imu_rate_sum += state.omega_body;
    ++imu_steps;
    if (t >= next_imu_us) {
      next_imu_us += imu_period_us;
      const Eigen::Vector3d force = imu_force_sum / imu_steps;
      const Eigen::Vector3d rate = imu_rate_sum / imu_steps;
      imu_force_sum.setZero();
      imu_rate_sum.setZero();
      imu_steps = 0;
      for (std::size_t i = 0; i < imus.size(); ++i) {
        if (!env.deliversImu(m.imus[i].name, i, t)) continue;
        const estimation::ImuSample reading = imus[i].measure(t, force, rate);
        if (hero_source[i] >= 0) stack.addImu(hero_source[i], reading);
        if (i == 0) client.onImu(reading);
        if (static_cast<int>(i) == autopilot_imu) autopilot_estimator.addImu(reading);
      }
    }
    if (t >= next_control_us) {
      next_control_us += control_period_us;
      control(client);
    }
    if (t >= next_row_us) {
      next_row_us += row_period_us;
      client.record();
    }
  }

  // What the stack's estimate reports: logged, counted, and the re-init requests routed to the
  // emulated streams by name.
  void drain(SimClient& client, const runtime::Estimate& estimate) {
    for (const auto& e : estimate.events) {
      client.onEvent(e);
      ++events;
      if (e.kind == estimation::EventKind::Switch) ++switches;
      char head[64];
      std::snprintf(head, sizeof head, "%.3f,", static_cast<double>(e.stamp_us) * 1e-6);
      event_log.push_back(std::string(head) + estimation::toString(e.kind) + "," + e.stream + "," +
                          estimation::toString(e.from) + "," + estimation::toString(e.to) + ",\"" +
                          e.reason + "\"");
    }
    for (const auto& r : estimate.reinit_requests) {
      client.onReinitRequest(r);
      ++reinit_requests;
      for (auto& stream : streams) {
        if (stream.spec().name == r.stream) stream.requestReinit(t);
      }
    }
  }

  void control(SimClient& client) {
    const runtime::Estimate& estimate = stack.estimate(t);
    drain(client, estimate);
    const estimation::HeroState& hero = *estimate.state;
    if (hero.valid && hero.quality.p) {
      // After a frame break HeRO's position lives in a new frame: it is aligned with the truth by
      // its first Good sample (position and heading) and measured within it.
      const Eigen::Vector3d truth = missionPosition();
      if (hero.frame_breaks != error_frame) {
        error_frame = hero.frame_breaks;
        error_R = estimation::so3::yawRotation(
                      estimation::so3::headingOf(hero.q_world_body) -
                      (estimation::so3::headingOf(state.q_world_body) - m.start_yaw_rad))
                      .toRotationMatrix();
        error_t = hero.p_world - error_R * truth;
      }
      const Eigen::Vector3d err = hero.p_world - (error_R * truth + error_t);
      max_position_error_m = std::max(max_position_error_m, err.norm());
    }
    const std::optional<controllers::ControlSetpoint> scripted = client.setpoint(hero);
    runtime::ActInputs inputs;
    // A landing-gear switch when the vehicle has one; else touchdowns come from the IMU.
    inputs.contact = {m.contact_sensor, state.on_floor};
    // The autopilot flies on its own estimate (and fuses HeRO's attitude while HeRO vouches for
    // it, from its next IMU reading on).
    if (autopilot_imu >= 0) inputs.autopilot = autopilot_estimator.output(t);
    inputs.scripted = scripted ? &*scripted : nullptr;
    // What the vehicle and the operator tell the tree (NaN: no battery model).
    inputs.outside.battery_fraction =
        battery ? battery->fraction() : std::numeric_limits<double>::quiet_NaN();
    inputs.outside.vehicle_armed = stack.controllerStatus().motors_armed;  // previous period's
    while (next_operator < m.operator_commands.size() &&
           static_cast<double>(t) * 1e-6 >= m.operator_commands[next_operator].at_s) {
      operator_command = m.operator_commands[next_operator].command;
      operator_command_us = t;
      ++next_operator;
    }
    inputs.outside.operator_command = operator_command;
    inputs.outside.operator_command_us = operator_command_us;
    const runtime::Command command = stack.act(t, inputs);
    if (autopilot_imu >= 0 && command.aid) autopilot_estimator.aid(*command.aid);
    wrench.thrust_n = command.output.thrust_n;
    wrench.torque_body_nm = command.output.torque_body_nm;
  }

  FlyMission m;
  const sim::MineWorld& world;
  sim::Quadrotor quad;
  sim::QuadrotorState state;
  sim::Environment env;
  std::vector<sim::ImuModel> imus;
  std::vector<int> hero_source;  // per IMU: HeRO's source index, or -1
  int autopilot_imu = -1;        // the IMU the autopilot's estimator reads, or -1
  runtime::StackStep& stack;
  controllers::AttitudeEstimator autopilot_estimator;
  std::vector<sim::EmulatedStream> streams;
  std::vector<int> logic_index;
  std::vector<estimation::OdometrySample> samples;
  sim::BodyWrench wrench;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();

  TimeUs t = 0;
  TimeUs control_period_us = 5000, imu_period_us = 5000, row_period_us = 20000, max_us = 0;
  TimeUs next_control_us = 0, next_imu_us = 0, next_row_us = 0;
  double dust_here = 0.0;
  bool crashed = false;
  Eigen::Vector3d imu_force_sum = Eigen::Vector3d::Zero(), imu_rate_sum = Eigen::Vector3d::Zero();
  int imu_steps = 0;

  std::unique_ptr<sim::LidarModel> lidar;
  TimeUs lidar_period_us = 100'000, next_scan_us = 0;
  sim::LidarScan scan;
  pcl::PointCloud<sim::LidarPoint> cloud;

  double max_position_error_m = 0.0;
  // The frame the error is measured in: HeRO's frame_breaks count and its pose in the mission
  // frame.
  std::uint32_t error_frame = 0;
  Eigen::Matrix3d error_R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d error_t = Eigen::Vector3d::Zero();
  std::vector<std::string> event_log;
  int switches = 0, reinit_requests = 0, events = 0;

  std::optional<sim::BatteryModel> battery;
  std::size_t next_operator = 0;
  bt::domain::OperatorCommand operator_command = bt::domain::OperatorCommand::None;
  TimeUs operator_command_us = 0;
};

SimLoop::SimLoop(const FlyMission& mission, const sim::MineWorld& world, bool with_lidar,
                 runtime::StackStep& stack)
    : impl_(std::make_unique<Impl>(mission, world, with_lidar, stack)) {}
SimLoop::~SimLoop() = default;

void SimLoop::step(SimClient& client) {
  impl_->step(client);
}
TimeUs SimLoop::now() const {
  return impl_->t;
}
bool SimLoop::crashed() const {
  return impl_->crashed;
}
bool SimLoop::timeUp() const {
  return impl_->t >= impl_->max_us;
}
TimeUs SimLoop::maxUs() const {
  return impl_->max_us;
}
TimeUs SimLoop::controlPeriodUs() const {
  return impl_->control_period_us;
}
const sim::MineWorld& SimLoop::world() const {
  return impl_->world;
}
const sim::QuadrotorState& SimLoop::truth() const {
  return impl_->state;
}
const estimation::HeroState& SimLoop::estimate() const {
  return impl_->stack.state();
}
controllers::ControllerStatus SimLoop::controllerStatus() const {
  return impl_->stack.controllerStatus();
}
const sim::LidarModel* SimLoop::lidar() const {
  return impl_->lidar.get();
}
Eigen::Vector3d SimLoop::missionPosition() const {
  return impl_->missionPosition();
}
Eigen::Vector3d SimLoop::missionVelocity() const {
  return impl_->R0.transpose() * impl_->state.v_world;
}
double SimLoop::missionYaw() const {
  return estimation::so3::headingOf(impl_->state.q_world_body) - impl_->m.start_yaw_rad;
}
double SimLoop::heightAboveFloor() const {
  return impl_->heightAboveFloor();
}
Eigen::Vector3d SimLoop::missionOrigin() const {
  return impl_->p0;
}
Eigen::Matrix3d SimLoop::missionRotation() const {
  return impl_->R0;
}
double SimLoop::dustHere() const {
  return impl_->dust_here;
}
double SimLoop::batteryFraction() const {
  return impl_->battery ? impl_->battery->fraction() : std::numeric_limits<double>::quiet_NaN();
}
double SimLoop::maxPositionErrorM() const {
  return impl_->max_position_error_m;
}
const std::vector<std::string>& SimLoop::eventLog() const {
  return impl_->event_log;
}
int SimLoop::switches() const {
  return impl_->switches;
}
int SimLoop::reinitRequests() const {
  return impl_->reinit_requests;
}
int SimLoop::events() const {
  return impl_->events;
}

}  // namespace hero::fly
