#pragma once
// The mission's scripted environment: dust clouds, dust raised by the rotor wash, darkness,
// featureless walls, and sensor dropouts and rate drops. It turns the `environment:` key of a
// mission file into the EnvironmentConditions (conditions.hpp) that the sensor, camera and
// emulated-odometry models take as input. Model and YAML format: docs/sim_environment.md.
//
// Deterministic: the state depends only on the spec and the sequence of step() calls, never on a
// clock. step() and the queries do not allocate after construction. Not thread-safe while stepping;
// the const queries may be called from several threads between two steps.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "estimation/time.hpp"
#include "sim/environment/conditions.hpp"

namespace hero::sim {

// Thrown for any problem in the `environment:` key; what() reads "FILE:LINE: key.path: what was
// expected".
class EnvironmentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "For the rest of the run".
inline constexpr TimeUs kForeverUs = std::numeric_limits<TimeUs>::max() / 4;

// Where a fault acts, world frame. Everywhere when no shape is given. Inside the shape the fault
// acts fully; outside it fades linearly to nothing over edge_m (0: a hard boundary).
struct Region {
  enum class Shape : std::uint8_t { Everywhere, Sphere, Box };
  Shape shape = Shape::Everywhere;
  Eigen::Vector3d center_world = Eigen::Vector3d::Zero();  // sphere
  double radius_m = 0.0;                                   // sphere
  Eigen::Vector3d min_world = Eigen::Vector3d::Zero();     // box, axis-aligned
  Eigen::Vector3d max_world = Eigen::Vector3d::Zero();     // box
  double edge_m = 0.0;

  static Region sphere(const Eigen::Vector3d& center_world, double radius_m, double edge_m = 0.0);
  static Region box(const Eigen::Vector3d& min_world, const Eigen::Vector3d& max_world,
                    double edge_m = 0.0);

  // 1 inside, falling to 0 at edge_m outside the boundary.
  double weight(const Eigen::Vector3d& p_world) const;
};

// When a fault acts: from start_us for duration_us (sim time).
struct TimeWindow {
  TimeUs start_us = 0;
  TimeUs duration_us = kForeverUs;
  bool contains(TimeUs t_us) const { return t_us >= start_us && t_us - start_us < duration_us; }
};

// A dust cloud (a blast, a collapse, a passing vehicle): 0 before start, rises linearly to
// peak_density over rise_s, holds it for hold_s, then settles exponentially with time constant
// settle_s (below 5 % of the peak after 3 settle_s).
struct DustCloud {
  std::string name;
  Region region;
  TimeUs start_us = 0;
  double rise_s = 1.0;
  double hold_s = 10.0;
  double settle_s = 5.0;
  double peak_density = 0.8;  // 0 .. 1

  double densityAt(TimeUs t_us) const;
};

// Dust the rotors raise from the floor when the vehicle flies low. The source strength is
// floor_dust x height factor x min(thrust/weight, 1.5), clamped to 1: the height factor is 1 at or
// below full_height_m, 0 at or above onset_height_m, linear in between. The density follows a
// stronger source with time constant rise_s and settles towards a weaker one (motors stopped after
// landing: 0) with time constant settle_s. The cloud is centred on the point under the vehicle
// while it raises dust, is uniform within radius_m and fades out to 2 radius_m. floor_dust 0 (the
// default) is a clean floor: no rotor-wash dust.
struct RotorWash {
  double floor_dust = 0.0;  // 0 clean floor .. 1 thick dust
  double onset_height_m = 1.5;
  double full_height_m = 0.5;
  double rise_s = 1.0;
  double settle_s = 4.0;
  double radius_m = 2.5;
};

// A darkness region (lamps failed or blocked, black walls): light_scale < 1 while active.
struct DarknessRegion {
  std::string name;
  Region region;
  TimeWindow window;
  double light_scale = 0.0;
};

// A featureless-wall region (shotcrete, smooth rock): texture_scale < 1 while active.
struct FeaturelessRegion {
  std::string name;
  Region region;
  TimeWindow window;
  double texture_scale = 0.1;
};

// A sensor delivering only a fraction of its samples while active (0: a dropout).
struct SensorFault {
  SensorId sensor = SensorId::Imu;
  TimeWindow window;
  double rate_factor = 0.0;
  // sensor imu only: the IMUs it hits, by name (a vehicle with several; a shared bus or power
  // rail takes several at once); empty: every IMU.
  std::vector<std::string> imus;
};

// The parsed `environment:` key. A default-constructed spec is calm air: nothing happens.
struct EnvironmentSpec {
  std::uint64_t seed = 0;  // for the decimation of rate drops
  RotorWash rotor_wash;
  std::vector<DustCloud> dust_clouds;
  std::vector<DarknessRegion> darkness;
  std::vector<FeaturelessRegion> featureless;
  std::vector<SensorFault> sensor_faults;
};

// Parses the top-level `environment:` key of a whole mission file (other top-level keys are left
// to their owners); absent means calm air. Throws EnvironmentError naming file:line: key.
EnvironmentSpec parseEnvironment(const std::string& mission_yaml_text, const std::string& file);

class Environment {
 public:
  // Throws EnvironmentError when the spec is inconsistent (as parseEnvironment checks it).
  explicit Environment(EnvironmentSpec spec = {});

  const EnvironmentSpec& spec() const { return spec_; }

  // Advances to now_us (not before the previous step): cloud timelines, active regions and faults,
  // and the rotor-wash dust from where the vehicle is, its height above the floor (m) and its
  // total thrust over its weight (0 with the motors stopped, about 1 in hover). Throws
  // std::invalid_argument when time goes backwards or an input is not finite.
  void step(TimeUs now_us, const Eigen::Vector3d& vehicle_p_world, double height_above_floor_m,
            double thrust_over_weight);

  // What perception meets at p_world, at the time of the last step.
  EnvironmentConditions at(const Eigen::Vector3d& p_world) const;

  // Fraction of a sensor's samples that get through at the last step's time: 1 nominal, 0 dropped
  // out (the lowest factor of the active faults on that sensor).
  double sensorRateFactor(SensorId id) const;
  // Whether a sample of that sensor stamped sample_stamp_us gets through under the current rate
  // factor: a deterministic hash of (seed, sensor, stamp) against the factor, so on average the
  // factor's fraction of the samples pass, independently per sample; always at 1, never at 0.
  bool delivers(SensorId id, TimeUs sample_stamp_us) const;
  // The same for one of several IMUs, by name: the lowest factor of the active faults on every
  // IMU and on that one. `index` (the IMU's place on the vehicle) decorrelates the IMUs' drops;
  // index 0 drops exactly the samples delivers(SensorId::Imu, stamp) drops.
  double imuRateFactor(std::string_view imu) const;
  bool deliversImu(std::string_view imu, std::size_t index, TimeUs sample_stamp_us) const;

  TimeUs now() const { return now_us_; }
  // Rotor-wash dust density at the centre of its cloud (0 .. 1).
  double rotorWashDensity() const { return wash_density_; }

 private:
  EnvironmentSpec spec_;
  TimeUs now_us_ = 0;
  bool stepped_ = false;
  std::vector<double> cloud_density_;    // per dust cloud, at now_us_
  std::vector<double> darkness_active_;  // per region: 1 active, 0 not
  std::vector<double> featureless_active_;
  std::array<double, kSensorCount> rate_factor_{};
  std::vector<double> imu_fault_factor_;  // per sensor fault naming an IMU: its factor now, or 1
  double wash_density_ = 0.0;
  Region wash_region_;
};

}  // namespace hero::sim
