#pragma once
// A multi-beam spinning LiDAR (VLP-16 layout by default) cast into the mine world's occupancy
// grid, with range noise, random dropouts and airborne dust.
//
// Scan model: every beam of a scan is cast from one pose, T_world_body at the scan's stamp (no
// motion distortion during the sweep). Beam (ring, column): elevation linear from
// elevation_min_deg (ring 0, the lowest, as Velodyne numbers them) to elevation_max_deg; azimuth
// 2 pi column / columns counter-clockwise about the LiDAR's +z from its +x. A beam returns the
// world's castRay range (exact to one grid cell) plus N(0, range_noise_std_m); a range outside
// [min_range_m, max_range_m] after the noise, and a beam into open sky, is no return (NaN).
//
// Effects, per beam and independent (the draws come from the object's seeded std::mt19937_64, one
// 64-bit draw per beam; the range noise is picked from a table of 4096 standard normals drawn at
// construction, normalised to zero mean and unit variance, so noise costs no transcendental call):
// - invalid_return_probability: a dropout in clear air (absorbing or specular rock);
// - dust (EnvironmentConditions::dust_density d in [0, 1]): with probability
//   d * dust_near_return_probability a spurious return from the dust cloud at a range uniform in
//   [min_range_m, dust_near_range_max_m], else with probability d * dust_dropout_probability a
//   dropout, and a beam whose true return lies beyond the cloud (dust_near_range_max_m) is lost
//   with a further probability 1 - exp(-d * range / dust_visibility_m): the dust attenuates long
//   beams more.
//
// Casting: the scan's rays are cast by cast_threads threads (the caller's and cast_threads - 1
// workers the model starts once and keeps asleep between scans), which take chunks of 360
// consecutive beams in turn from a shared counter. Every ray is cast on its own
// (MineWorld::castRays) and writes only its own range; the caller draws the beams' random bits in
// beam order (while the workers cast), and a beam's noise and effects, a pure function of its
// range and its bits, are applied by whichever thread casts its chunk once the bits are drawn (by
// the caller after the cast for the chunks cast before), so a scan is bit-for-bit the same for any
// cast_threads and any scheduling. Not thread-safe (it owns its RNG);
// scan() allocates only on the first call with a given `out`.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "estimation/time.hpp"
#include "sim/environment/conditions.hpp"
#include "sim/world/mine_world.hpp"

namespace hero::sim {

struct LidarParams {
  int rings = 16;  // 1 .. 256
  double elevation_min_deg = -15.0;
  double elevation_max_deg = 15.0;
  int columns = 1800;     // azimuth resolution 360 / columns deg (0.2 deg at 10 Hz for a VLP-16)
  double rate_hz = 10.0;  // scans per second; the caller schedules scan() at this rate
  // Below dust_radius_m of estimation's near-return check (0.5 m), so dust returns reach it.
  double min_range_m = 0.3;
  double max_range_m = 100.0;
  double range_noise_std_m = 0.03;
  double invalid_return_probability = 0.002;
  double dust_near_return_probability = 0.3;  // at dust_density 1
  double dust_dropout_probability = 0.3;      // at dust_density 1
  double dust_near_range_max_m = 1.0;         // extent of the dust cloud around the sensor
  double dust_visibility_m = 20.0;            // attenuation length at dust_density 1
  // Threads that cast a scan's rays (1 .. 16; 1 = the caller's alone). The result does not
  // depend on it; 2 fits the simulator's 2-core target host.
  int cast_threads = 2;
  // The LiDAR on top of the body, level: 0.1 m above the body origin.
  Eigen::Isometry3d T_body_lidar = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.1));
};

// One scan: ranges by beam, ring-major (index ring * columns + column), in metres along the
// beam's unit direction in the LiDAR frame (lidarBeamDirection); NaN = no return.
struct LidarScan {
  TimeUs stamp_us = 0;
  int rings = 0;
  int columns = 0;
  double elevation_min_rad = 0.0;  // of ring 0
  double elevation_max_rad = 0.0;  // of ring rings - 1
  std::vector<float> range_m;
  Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();  // pose of the whole scan
};

// Beam angles of a scan with this layout (see the scan model above; one ring sits at
// elevation_min_rad), and the unit direction (LiDAR frame) they give.
double lidarRingElevation(const LidarScan& layout, int ring);
double lidarColumnAzimuth(const LidarScan& layout, int column);
Eigen::Vector3d lidarBeamDirection(const LidarScan& layout, int ring, int column);

class LidarModel {
 public:
  // Keeps a reference to `world`, which must outlive the model. Throws std::invalid_argument on
  // a parameter out of range (rings outside 1 .. 256, columns < 1, elevations not increasing or
  // beyond +-90 deg, ranges not 0 < min < max, probabilities outside [0, 1], non-finite values).
  LidarModel(const MineWorld& world, LidarParams params, std::uint64_t seed);
  ~LidarModel();
  LidarModel(const LidarModel&) = delete;
  LidarModel& operator=(const LidarModel&) = delete;

  // Casts every beam from T_world_body * T_body_lidar into `out` (resized on first use, then
  // reused). env.dust_density is clamped to [0, 1].
  void scan(const Eigen::Isometry3d& T_world_body, TimeUs stamp_us,
            const EnvironmentConditions& env, LidarScan& out);

  const LidarParams& params() const { return params_; }

 private:
  class ChunkCaster;  // the worker threads and the shared chunk counter
  // This scan's effects, the same for every beam: set by scan() before the cast.
  struct ScanEffects {
    double p_near = 0.0;    // probability of a dust return
    double keep_any = 1.0;  // probability of no range-independent dropout
    double attenuation_per_m = 0.0;
    bool random = false;  // any random effect at all
  };
  // Noise and effects of beams [first, first + count) from their cast ranges and beam_bits_, in
  // place; a pure function of those, so any thread may run it for its chunk.
  void finishBeams(std::size_t first, std::size_t count, std::span<float> range_m) const;

  const MineWorld& world_;
  LidarParams params_;
  std::vector<Eigen::Vector3d> directions_;        // ring-major, LiDAR frame
  std::vector<Eigen::Vector3d> world_directions_;  // the same in the world frame, per scan
  std::vector<std::uint64_t> beam_bits_;           // each beam's draw, per scan
  std::mt19937_64 rng_;
  std::vector<double> normal_table_;  // 4096 standard normals for the range noise
  ScanEffects effects_;
  std::unique_ptr<ChunkCaster> caster_;
};

}  // namespace hero::sim
