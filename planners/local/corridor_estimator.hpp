#pragma once
// The tunnel around the vehicle from one LiDAR scan, without a position estimate: the Local
// service's view of the mine (wall following, corridor centring, obstacle stop).
//
// Frames. Everything it reports is in the *heading frame* of the state the scan was taken with:
// origin at the body origin, x forward and horizontal, y left, z up (the body frame levelled with
// the estimate's roll and pitch). The estimate's yaw is NOT used (in Local it is not trusted): the
// axis is reported relative to the vehicle's heading, and `yaw_rad` is kept only so that a later
// caller can correct for the heading change since the scan (a relative yaw over a fraction of a
// second, which the gyro keeps good).
//
// Method (docs/local_behaviors.md): the returns are levelled and those in a horizontal slice
// around the vehicle's height kept; returns nearer than min_range_m (airborne dust, the airframe)
// are dropped, and within coherence_range_m a return must agree with its neighbouring beams in its
// ring (dust returns are independent per beam, a wall is not). The tunnel axis is the direction
// whose family of parallel lines concentrates the slice points best (a Hough transform over the
// direction, histogram of lateral offsets, score the sum of squared bin counts), refined by a
// principal-axis fit of the wall inliers of both walls about their own means (two parallel
// lines). Each wall is the nearest strong histogram peak on its side. The free distance ahead is
// the first along-axis bin, in the band the vehicle sweeps, holding min_obstacle_points returns;
// it is a dead end when the returns there span the corridor.
//
// Pure: no clock, no I/O. estimate() allocates only while its buffers grow to the largest scan seen
// (reserve() sizes them up front). Not thread-safe (one object per caller).
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <vector>

#include "estimation/hero_state.hpp"
#include "estimation/time.hpp"

namespace pcl {
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace hero::estimation {
struct LidarPoint;
}  // namespace hero::estimation

namespace hero::planners {

struct CorridorParams {
  // Returns nearer than this are dust or the airframe (estimation's near-return check uses 0.5 m).
  double min_range_m = 0.5;
  // Returns beyond are ignored; the free distance ahead saturates here.
  double max_range_m = 30.0;
  // Kept: |z| below this in the heading frame (about the body origin). Keeps floor and ceiling out
  // at a flying height of 1 - 2 m in a 3 - 4 m tunnel.
  double slice_half_height_m = 0.5;
  // Nearer than coherence_range_m, a return needs the coherence_columns columns on each side of it
  // in its ring to return within coherence_tolerance_m of its range (a run of 2 k + 1 beams;
  // organised clouds only; 0 disables). Dust returns are independent per beam: at dust density 1
  // about 0.09 of a beam's neighbours agree by chance, so a run of five survives ~6e-5 of the time,
  // while a wall within 2 m changes its range by millimetres over 0.8 deg.
  double coherence_range_m = 2.0;
  double coherence_tolerance_m = 0.12;
  int coherence_columns = 2;
  // Wall points are taken from along-axis [-fit_behind_m, fit_ahead_m] and lateral
  // [min_wall_distance_m, max_wall_distance_m] on each side: the local tunnel, not the next bend.
  double fit_behind_m = 3.0;
  double fit_ahead_m = 6.0;
  double min_wall_distance_m = 0.3;
  double max_wall_distance_m = 8.0;
  // At most this many slice points enter the direction search (an even stride over the scan).
  int max_fit_points = 3000;
  // Direction search: every coarse step over (-90, 90] deg, then every angle_step_rad within a
  // coarse step of the best; and the lateral histogram's bin.
  double coarse_angle_step_rad = 6.0 * 3.14159265358979323846 / 180.0;
  double angle_step_rad = 1.0 * 3.14159265358979323846 / 180.0;
  double lateral_bin_m = 0.1;
  // A direction's score is multiplied by 1 - heading_prior * |angle| / 90 deg: at a junction the
  // passage the vehicle is aligned with wins a near tie.
  double heading_prior = 0.2;
  // Inlier band about a wall line (half width): rough walls stay in.
  double wall_band_m = 0.3;
  // A peak weaker than this share of its side's strongest is not a wall (the nearer of two strong
  // ones is: the alcove's back wall does not replace the tunnel wall beside it).
  double peak_fraction = 0.5;
  int min_wall_points = 30;
  // The band the vehicle sweeps ahead (half width from its own line along the axis).
  double clearance_half_width_m = 0.6;
  // Along-axis bins ahead: the first one holding min_obstacle_points returns is the obstacle.
  double obstacle_bin_m = 0.25;
  int min_obstacle_points = 6;
  // Dead end: the returns from the obstacle distance to end_wall_depth_m beyond cover at least
  // end_wall_coverage of the corridor's width (in 0.25 m cells, wall_band_m off each wall).
  double end_wall_depth_m = 1.0;
  double end_wall_coverage = 0.7;
};

// Throws std::invalid_argument naming the field and the expected range.
void validate(const CorridorParams& p);

// One scan's view of the corridor. Distances in metres, angles in radians, heading frame.
struct CorridorEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  TimeUs stamp_us = 0;  // the cloud's (PCL header stamp, microseconds)
  // At least one wall was found, so the axis is usable; else `reason` says why not.
  bool valid = false;
  const char* reason = "no scan";
  bool left_found = false;
  bool right_found = false;
  // Tunnel axis direction, (-pi/2, pi/2]: of the two directions of the axis, the one closest to
  // the heading. Positive: the tunnel runs to the vehicle's left of its heading.
  double axis_rad = kNaN;
  double left_m = kNaN;   // perpendicular distance to the left wall line, > 0
  double right_m = kNaN;  // to the right wall line, > 0
  double width_m = kNaN;  // left + right, both walls found
  // Lateral offset from the centre line, positive when the vehicle is left of it; both walls.
  double offset_m = kNaN;
  // Along the axis from the vehicle to the first obstacle in the band it sweeps; max_range_m when
  // nothing is there (valid only with the axis).
  double free_ahead_m = kNaN;
  bool end_wall = false;  // the obstacle spans the corridor: a dead end
  // Share of the fitted slice points on the two walls (0 .. 1).
  double confidence = 0.0;
  int slice_points = 0;  // returns kept in the slice
  int left_points = 0;   // inliers of each wall line
  int right_points = 0;
  // The state's yaw at the scan: for relative heading changes since the scan only.
  double yaw_rad = 0.0;
};

class CorridorEstimator {
 public:
  // Throws std::invalid_argument on bad parameters (validate()).
  explicit CorridorEstimator(CorridorParams params = {});

  const CorridorParams& params() const { return params_; }

  // Sizes the buffers for clouds of up to `points` points: estimate() then never allocates.
  void reserve(std::size_t points);

  // cloud: one scan in the sensor frame, NaN coordinates for beams without a return; organised
  // (width = columns, height = rings, point ring * width + column) for the coherence filter.
  // T_body_sensor: the sensor's extrinsic. state: its attitude (q_world_body) levels the points;
  // an unusable attitude (invalid state, non-finite or non-unit quaternion) gives an invalid
  // estimate saying so, never an exception.
  CorridorEstimate estimate(const pcl::PointCloud<estimation::LidarPoint>& cloud,
                            const Eigen::Isometry3d& T_body_sensor,
                            const estimation::HeroState& state);

 private:
  struct Wall {
    bool found = false;
    double lateral_m = 0.0;  // signed, heading frame rotated to the axis
    int points = 0;
  };
  double directionScore(double axis_rad);
  Wall findWall(double axis_rad, int side) const;
  Wall refitWall(double axis_rad, double lateral_m) const;

  CorridorParams params_;
  int coarse_angles_ = 0;
  int lateral_bins_ = 0;
  int ahead_bins_ = 0;
  std::vector<Eigen::Vector2d> slice_;  // kept returns, heading frame (x, y)
  std::vector<Eigen::Vector2d> fit_;    // the strided subset for the direction search
  std::vector<int> score_histogram_;    // one direction's lateral histogram, for its score
  mutable std::vector<int> lateral_;    // one direction's lateral histogram
  std::vector<int> ahead_count_;
  std::vector<double> ahead_min_;
  std::vector<char> coverage_;
};

}  // namespace hero::planners
