#pragma once
// The simulated vehicle's battery: its state of charge drawn down by the rotors' power and the
// avionics', so a mission tree can act on it ("return home below 30 %"), as onboard it acts on the
// autopilot's battery estimate.
//
// Rotor power from momentum theory: the ideal induced power of a thrust T over the rotors' total
// disk area A in air of density rho is T^1.5 / sqrt(2 rho A); the electrical power is that over
// the figure of merit (the rotors' and motors' losses together), plus the avionics' constant draw.
// For the default 1.5 kg vehicle at hover (14.7 N, four 0.12 m rotors): about 157 W, so 100 Wh
// last about 38 minutes. No voltage sag, temperature or ageing: the fraction falls linearly with
// the energy drawn and stops at 0.
namespace hero::sim {

struct BatteryParams {
  double capacity_wh = 100.0;      // usable energy when full, > 0
  double initial_fraction = 1.0;   // state of charge at the start, 0..1
  double rotor_radius_m = 0.12;    // each of the four rotors
  double figure_of_merit = 0.6;    // ideal induced power / electrical power, (0, 1]
  double air_density_kg_m3 = 1.2;  // mines at depth are denser; sea level is 1.225
  double avionics_w = 15.0;  // computer, sensors, radios: drawn whether or not the rotors turn
};

class BatteryModel {
 public:
  // Throws std::invalid_argument for a parameter out of its range (named in the message).
  explicit BatteryModel(const BatteryParams& params);

  // Draws the energy of dt_s seconds at total rotor thrust thrust_n (>= 0).
  void step(double thrust_n, double dt_s);
  // State of charge, 0..1.
  double fraction() const { return fraction_; }
  // Electrical power at thrust_n, W.
  double powerW(double thrust_n) const;

 private:
  BatteryParams p_;
  double disk_term_ = 0.0;  // sqrt(2 rho A)
  double fraction_ = 1.0;
};

}  // namespace hero::sim
