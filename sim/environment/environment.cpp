// The environment's dynamics: cloud timelines, active regions and faults, and the rotor-wash dust.
#include "sim/environment/environment.hpp"

#include "sim/splitmix.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hero::sim {
namespace {

// Largest thrust/weight ratio that still raises more dust (the wash saturates).
constexpr double kMaxWashThrustRatio = 1.5;

double clamp01(double v) {
  return std::clamp(v, 0.0, 1.0);
}

void validateRegion(const Region& r, const std::string& what) {
  if (r.edge_m < 0.0 || !std::isfinite(r.edge_m)) {
    throw EnvironmentError(what + ": edge_m must be >= 0");
  }
  if (r.shape == Region::Shape::Sphere && !(r.radius_m >= 0.0)) {
    throw EnvironmentError(what + ": radius_m must be >= 0");
  }
  if (r.shape == Region::Shape::Box && !(r.min_world.array() < r.max_world.array()).all()) {
    throw EnvironmentError(what + ": box min must be below max on every axis");
  }
}

void validateFraction(double v, const std::string& what) {
  if (!(v >= 0.0 && v <= 1.0)) throw EnvironmentError(what + " must be in [0, 1]");
}

}  // namespace

Region Region::sphere(const Eigen::Vector3d& center_world, double radius_m, double edge_m) {
  Region r;
  r.shape = Shape::Sphere;
  r.center_world = center_world;
  r.radius_m = radius_m;
  r.edge_m = edge_m;
  return r;
}

Region Region::box(const Eigen::Vector3d& min_world, const Eigen::Vector3d& max_world,
                   double edge_m) {
  Region r;
  r.shape = Shape::Box;
  r.min_world = min_world;
  r.max_world = max_world;
  r.edge_m = edge_m;
  return r;
}

double Region::weight(const Eigen::Vector3d& p_world) const {
  double outside_m = 0.0;
  switch (shape) {
    case Shape::Everywhere:
      return 1.0;
    case Shape::Sphere:
      outside_m = (p_world - center_world).norm() - radius_m;
      break;
    case Shape::Box:
      outside_m = (min_world - p_world).cwiseMax(p_world - max_world).cwiseMax(0.0).norm();
      break;
  }
  if (outside_m <= 0.0) return 1.0;
  if (edge_m <= 0.0) return 0.0;
  return std::max(0.0, 1.0 - outside_m / edge_m);
}

double DustCloud::densityAt(TimeUs t_us) const {
  if (t_us < start_us) return 0.0;
  const double t = toSeconds(t_us - start_us);
  if (t < rise_s) return peak_density * t / rise_s;
  const double after_hold = t - rise_s - hold_s;
  if (after_hold <= 0.0) return peak_density;
  return settle_s > 0.0 ? peak_density * std::exp(-after_hold / settle_s) : 0.0;
}

Environment::Environment(EnvironmentSpec spec)
    : spec_(std::move(spec)),
      cloud_density_(spec_.dust_clouds.size(), 0.0),
      darkness_active_(spec_.darkness.size(), 0.0),
      featureless_active_(spec_.featureless.size(), 0.0) {
  const RotorWash& w = spec_.rotor_wash;
  validateFraction(w.floor_dust, "rotor_wash.floor_dust");
  if (!(w.full_height_m >= 0.0 && w.onset_height_m > w.full_height_m)) {
    throw EnvironmentError("rotor_wash: onset_height_m must exceed full_height_m >= 0");
  }
  if (!(w.rise_s > 0.0 && w.settle_s > 0.0 && w.radius_m > 0.0)) {
    throw EnvironmentError("rotor_wash: rise_s, settle_s and radius_m must be > 0");
  }
  for (const DustCloud& c : spec_.dust_clouds) {
    validateRegion(c.region, "dust cloud '" + c.name + "'");
    validateFraction(c.peak_density, "dust cloud '" + c.name + "': peak_density");
    if (!(c.rise_s >= 0.0 && c.hold_s >= 0.0 && c.settle_s >= 0.0)) {
      throw EnvironmentError("dust cloud '" + c.name + "': rise_s, hold_s, settle_s must be >= 0");
    }
  }
  for (const DarknessRegion& d : spec_.darkness) {
    validateRegion(d.region, "darkness '" + d.name + "'");
    validateFraction(d.light_scale, "darkness '" + d.name + "': light_scale");
  }
  for (const FeaturelessRegion& f : spec_.featureless) {
    validateRegion(f.region, "featureless '" + f.name + "'");
    validateFraction(f.texture_scale, "featureless '" + f.name + "': texture_scale");
  }
  for (const SensorFault& f : spec_.sensor_faults) {
    validateFraction(f.rate_factor, std::string("sensor fault on ") + sensorName(f.sensor));
  }
  rate_factor_.fill(1.0);
  imu_fault_factor_.assign(spec_.sensor_faults.size(), 1.0);
  wash_region_ = Region::sphere(Eigen::Vector3d::Zero(), w.radius_m, w.radius_m);
}

void Environment::step(TimeUs now_us, const Eigen::Vector3d& vehicle_p_world,
                       double height_above_floor_m, double thrust_over_weight) {
  if (stepped_ && now_us < now_us_) {
    throw std::invalid_argument("Environment::step: time went backwards");
  }
  if (!vehicle_p_world.allFinite() || std::isnan(height_above_floor_m) ||
      !std::isfinite(thrust_over_weight)) {
    throw std::invalid_argument("Environment::step: non-finite vehicle position, height or thrust");
  }
  const double dt_s = stepped_ ? toSeconds(now_us - now_us_) : 0.0;
  now_us_ = now_us;
  stepped_ = true;

  for (std::size_t i = 0; i < cloud_density_.size(); ++i) {
    cloud_density_[i] = spec_.dust_clouds[i].densityAt(now_us);
  }
  for (std::size_t i = 0; i < darkness_active_.size(); ++i) {
    darkness_active_[i] = spec_.darkness[i].window.contains(now_us) ? 1.0 : 0.0;
  }
  for (std::size_t i = 0; i < featureless_active_.size(); ++i) {
    featureless_active_[i] = spec_.featureless[i].window.contains(now_us) ? 1.0 : 0.0;
  }
  rate_factor_.fill(1.0);
  for (std::size_t i = 0; i < spec_.sensor_faults.size(); ++i) {
    const SensorFault& f = spec_.sensor_faults[i];
    const bool active = f.window.contains(now_us);
    if (!f.imus.empty()) {
      imu_fault_factor_[i] = active ? f.rate_factor : 1.0;
      continue;
    }
    if (!active) continue;
    double& factor = rate_factor_[static_cast<std::size_t>(f.sensor)];
    factor = std::min(factor, f.rate_factor);
  }

  const RotorWash& w = spec_.rotor_wash;
  if (w.floor_dust <= 0.0) return;
  const double height_factor =
      clamp01((w.onset_height_m - height_above_floor_m) / (w.onset_height_m - w.full_height_m));
  const double source = clamp01(w.floor_dust * height_factor *
                                std::clamp(thrust_over_weight, 0.0, kMaxWashThrustRatio));
  if (source > 0.0) {
    wash_region_.center_world = vehicle_p_world;
    wash_region_.center_world.z() -= std::max(0.0, height_above_floor_m);
  }
  const double tau_s = source > wash_density_ ? w.rise_s : w.settle_s;
  wash_density_ = source + (wash_density_ - source) * std::exp(-dt_s / tau_s);
}

EnvironmentConditions Environment::at(const Eigen::Vector3d& p_world) const {
  EnvironmentConditions c;
  double clear = 1.0;  // probability a line of sight crosses every cloud: independent haze layers
  for (std::size_t i = 0; i < cloud_density_.size(); ++i) {
    if (cloud_density_[i] <= 0.0) continue;
    clear *= 1.0 - cloud_density_[i] * spec_.dust_clouds[i].region.weight(p_world);
  }
  if (wash_density_ > 0.0) clear *= 1.0 - wash_density_ * wash_region_.weight(p_world);
  c.dust_density = clamp01(1.0 - clear);
  for (std::size_t i = 0; i < darkness_active_.size(); ++i) {
    if (darkness_active_[i] == 0.0) continue;
    const DarknessRegion& d = spec_.darkness[i];
    c.light_scale = std::min(c.light_scale, 1.0 - d.region.weight(p_world) * (1.0 - d.light_scale));
  }
  for (std::size_t i = 0; i < featureless_active_.size(); ++i) {
    if (featureless_active_[i] == 0.0) continue;
    const FeaturelessRegion& f = spec_.featureless[i];
    c.texture_scale =
        std::min(c.texture_scale, 1.0 - f.region.weight(p_world) * (1.0 - f.texture_scale));
  }
  return c;
}

double Environment::sensorRateFactor(SensorId id) const {
  const auto i = static_cast<std::size_t>(id);
  return i < rate_factor_.size() ? rate_factor_[i] : 1.0;
}

namespace {

// A uniform number in [0, 1) for one sample of one sensor.
double sampleHash(std::uint64_t seed, TimeUs stamp_us, std::uint64_t sensor) {
  const std::uint64_t h =
      splitmixHash(seed ^ splitmixHash(static_cast<std::uint64_t>(stamp_us) * 8u + sensor));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace

bool Environment::delivers(SensorId id, TimeUs sample_stamp_us) const {
  const double factor = sensorRateFactor(id);
  if (factor >= 1.0) return true;
  if (factor <= 0.0) return false;
  return sampleHash(spec_.seed, sample_stamp_us, static_cast<std::uint64_t>(id)) < factor;
}

double Environment::imuRateFactor(std::string_view imu) const {
  double factor = sensorRateFactor(SensorId::Imu);
  for (std::size_t i = 0; i < spec_.sensor_faults.size(); ++i) {
    for (const std::string& name : spec_.sensor_faults[i].imus) {
      if (name == imu) factor = std::min(factor, imu_fault_factor_[i]);
    }
  }
  return factor;
}

bool Environment::deliversImu(std::string_view imu, std::size_t index,
                              TimeUs sample_stamp_us) const {
  const double factor = imuRateFactor(imu);
  if (factor >= 1.0) return true;
  if (factor <= 0.0) return false;
  // Index 0 shares the single-IMU hash; the others are spread past the SensorId range (8 apart).
  const std::uint64_t sensor = static_cast<std::uint64_t>(SensorId::Imu) + 8u * 1'000'003u * index;
  return sampleHash(spec_.seed, sample_stamp_us, sensor) < factor;
}

}  // namespace hero::sim
