// The simulated battery: momentum-theory rotor power at hover, the energy it draws over time, and
// refused parameters.
#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/vehicle/battery_model.hpp"
#include "sim/vehicle/quadrotor_params.hpp"

using hero::sim::BatteryModel;
using hero::sim::BatteryParams;

TEST(BatteryModel, HoverDrawsAbout158WSoAHundredWhLastAbout38Minutes) {
  const hero::sim::QuadrotorParams vehicle;
  const double hover_n = vehicle.mass_kg * vehicle.gravity_m_s2;
  BatteryModel battery(BatteryParams{});
  // 14.7 N over four 0.12 m rotors: 85.7 W induced, / 0.6 + 15 W of avionics.
  EXPECT_NEAR(battery.powerW(hover_n), 157.8, 0.5);
  EXPECT_NEAR(battery.powerW(0.0), 15.0, 1e-12) << "the avionics draw with the rotors stopped";
  const double endurance_s = 100.0 * 3600.0 / battery.powerW(hover_n);
  EXPECT_NEAR(endurance_s / 60.0, 38.0, 0.5);
  // Ten minutes of hover in 1 ms steps.
  for (int i = 0; i < 600'000; ++i) battery.step(hover_n, 1e-3);
  EXPECT_NEAR(battery.fraction(), 1.0 - 600.0 / endurance_s, 1e-6);
}

TEST(BatteryModel, AnEmptyBatteryStaysAtZero) {
  BatteryParams p;
  p.capacity_wh = 0.01;
  p.initial_fraction = 0.5;
  BatteryModel battery(p);
  EXPECT_DOUBLE_EQ(battery.fraction(), 0.5);
  for (int i = 0; i < 1000; ++i) battery.step(20.0, 0.01);
  EXPECT_EQ(battery.fraction(), 0.0);
  battery.step(-5.0, 1.0);  // a negative thrust draws the avionics' power only
  EXPECT_EQ(battery.fraction(), 0.0);
}

TEST(BatteryModel, RefusesParametersOutOfRange) {
  const auto refused = [](auto change) {
    BatteryParams p;
    change(p);
    EXPECT_THROW(BatteryModel{p}, std::invalid_argument);
  };
  refused([](BatteryParams& p) { p.capacity_wh = 0.0; });
  refused([](BatteryParams& p) { p.initial_fraction = 1.5; });
  refused([](BatteryParams& p) { p.figure_of_merit = 0.0; });
  refused([](BatteryParams& p) { p.rotor_radius_m = -0.1; });
  refused([](BatteryParams& p) { p.air_density_kg_m3 = 0.0; });
  refused([](BatteryParams& p) { p.avionics_w = -1.0; });
}
