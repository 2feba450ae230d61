#pragma once
// The faults of one seed, drawn from a campaign's distributions: pure and deterministic. Each
// distribution draws from its own splitmix sequence seeded by (campaign seed, run seed,
// distribution index), so a seed draws the same faults for every stack (side by side) and adding a
// distribution leaves the others' draws unchanged. Drawn values are rounded (times 0.1 s, lengths
// 0.1 m, densities and scales 0.01) so that generated missions and reports read cleanly.
#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "apps/campaign/campaign_spec.hpp"

namespace hero::campaign {

// A tunnel's floor-centre polyline (world frame), for faults placed along the drifts.
struct DriftPolyline {
  std::string name;
  std::vector<Eigen::Vector3d> points_m;
};

struct DrawnFault {
  FaultKind kind = FaultKind::DustCloud;
  std::size_t distribution = 0;  // index in CampaignSpec::faults
  std::string name;              // campaign_<kind>_<distribution>, unique in a run
  // Regional kinds: a sphere around center_m (world frame), fading over edge_m; mine-wide when
  // mine_wide.
  bool mine_wide = true;
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0, edge_m = 0.0;
  double start_s = 0.0;
  double duration_s = 0.0;                                  // dust: the hold at the peak
  double rise_s = 0.0, settle_s = 0.0, peak_density = 0.0;  // dust
  double scale = 0.0;  // darkness: light_scale; featureless: texture_scale; dropout: rate
  std::string sensor;  // sensor dropouts: the sensor; IMU outages: imu
  std::string stream;  // stream crashes: the stream
  std::vector<std::string> imus;  // IMU outages: the IMUs stopped (empty: every IMU)
};

// The faults of `run_seed`: for each distribution, in order, one fault with its probability.
// Throws CampaignError (naming the distribution's line) when a `drifts` place names a segment not
// in `drifts` or leaves no length to draw on.
std::vector<DrawnFault> drawFaults(const CampaignSpec& campaign,
                                   const std::vector<DriftPolyline>& drifts,
                                   std::uint64_t run_seed);

// Until when a fault acts (s): dust to the end of one settling time constant after its hold.
double faultEndS(const DrawnFault& fault);

// Whether a world point is inside the fault's full-strength region (always for mine-wide ones).
bool insideFault(const DrawnFault& fault, const Eigen::Vector3d& p_world);

// One line for tables: "dust_cloud 0.72 r 8.1 m at (87.0, 3.9, -0.7) 41.3-55.0 s".
std::string describeFault(const DrawnFault& fault);

}  // namespace hero::campaign
