#include "sim/vehicle/battery_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hero::sim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("BatteryParams." + what);
}

}  // namespace

BatteryModel::BatteryModel(const BatteryParams& params) : p_(params) {
  require(std::isfinite(p_.capacity_wh) && p_.capacity_wh > 0.0 && p_.capacity_wh <= 1e5,
          "capacity_wh must be in (0, 1e5] Wh");
  require(p_.initial_fraction >= 0.0 && p_.initial_fraction <= 1.0,
          "initial_fraction must be in [0, 1]");
  require(std::isfinite(p_.rotor_radius_m) && p_.rotor_radius_m > 0.0 && p_.rotor_radius_m <= 5.0,
          "rotor_radius_m must be in (0, 5] m");
  require(p_.figure_of_merit > 0.0 && p_.figure_of_merit <= 1.0,
          "figure_of_merit must be in (0, 1]");
  require(std::isfinite(p_.air_density_kg_m3) && p_.air_density_kg_m3 > 0.0 &&
              p_.air_density_kg_m3 <= 10.0,
          "air_density_kg_m3 must be in (0, 10] kg/m^3");
  require(std::isfinite(p_.avionics_w) && p_.avionics_w >= 0.0 && p_.avionics_w <= 1e4,
          "avionics_w must be in [0, 1e4] W");
  const double disk_area_m2 = 4.0 * std::numbers::pi * p_.rotor_radius_m * p_.rotor_radius_m;
  disk_term_ = std::sqrt(2.0 * p_.air_density_kg_m3 * disk_area_m2);
  fraction_ = p_.initial_fraction;
}

double BatteryModel::powerW(double thrust_n) const {
  const double t = std::max(0.0, thrust_n);
  return t * std::sqrt(t) / disk_term_ / p_.figure_of_merit + p_.avionics_w;
}

void BatteryModel::step(double thrust_n, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(thrust_n)) return;
  const double used_wh = powerW(thrust_n) * dt_s / 3600.0;
  fraction_ = std::max(0.0, fraction_ - used_wh / p_.capacity_wh);
}

}  // namespace hero::sim
