#include "planners/local/corridor_estimator.hpp"

#include <pcl/point_cloud.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "estimation/sensor_checks/lidar_checks.hpp"
#include "planners/local/scan_coherence.hpp"

namespace hero::planners {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kCoverageCell_m = 0.25;

void require(bool ok, const char* field, const std::string& expected, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("CorridorParams.") + field + " must be " + expected +
                                ", got " + std::to_string(value));
  }
}

// The axis direction nearest to `reference` among a and a + k pi.
double nearestAxis(double a, double reference) {
  return reference + std::remainder(a - reference, kPi);
}

// Into (-pi/2, pi/2].
double wrapAxis(double a) {
  double w = std::remainder(a, kPi);
  if (w <= -kPi / 2.0) w += kPi;
  return w;
}

}  // namespace

void validate(const CorridorParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(p.min_range_m), "min_range_m", "finite and > 0", p.min_range_m);
  require(std::isfinite(p.max_range_m) && p.max_range_m > p.min_range_m, "max_range_m",
          "finite and > min_range_m", p.max_range_m);
  require(positive(p.slice_half_height_m), "slice_half_height_m", "finite and > 0",
          p.slice_half_height_m);
  require(std::isfinite(p.coherence_range_m) && p.coherence_range_m >= 0.0, "coherence_range_m",
          "finite and >= 0", p.coherence_range_m);
  require(positive(p.coherence_tolerance_m), "coherence_tolerance_m", "finite and > 0",
          p.coherence_tolerance_m);
  require(p.coherence_columns >= 1 && p.coherence_columns <= 16, "coherence_columns", "in [1, 16]",
          p.coherence_columns);
  require(std::isfinite(p.fit_behind_m) && p.fit_behind_m >= 0.0, "fit_behind_m", "finite and >= 0",
          p.fit_behind_m);
  require(positive(p.fit_ahead_m), "fit_ahead_m", "finite and > 0", p.fit_ahead_m);
  require(std::isfinite(p.min_wall_distance_m) && p.min_wall_distance_m >= 0.0,
          "min_wall_distance_m", "finite and >= 0", p.min_wall_distance_m);
  require(std::isfinite(p.max_wall_distance_m) && p.max_wall_distance_m > p.min_wall_distance_m &&
              p.max_wall_distance_m <= 50.0,
          "max_wall_distance_m", "in (min_wall_distance_m, 50]", p.max_wall_distance_m);
  require(p.max_fit_points >= 100 && p.max_fit_points <= 1'000'000, "max_fit_points",
          "in [100, 1e6]", p.max_fit_points);
  require(std::isfinite(p.coarse_angle_step_rad) && p.coarse_angle_step_rad >= 0.5 * kPi / 180.0 &&
              p.coarse_angle_step_rad <= 20.0 * kPi / 180.0,
          "coarse_angle_step_rad", "in [0.5, 20] deg", p.coarse_angle_step_rad);
  require(std::isfinite(p.angle_step_rad) && p.angle_step_rad >= 0.05 * kPi / 180.0 &&
              p.angle_step_rad <= p.coarse_angle_step_rad,
          "angle_step_rad", "in [0.05 deg, coarse_angle_step_rad]", p.angle_step_rad);
  require(std::isfinite(p.lateral_bin_m) && p.lateral_bin_m >= 0.01 && p.lateral_bin_m <= 1.0,
          "lateral_bin_m", "in [0.01, 1]", p.lateral_bin_m);
  require(std::isfinite(p.heading_prior) && p.heading_prior >= 0.0 && p.heading_prior < 1.0,
          "heading_prior", "in [0, 1)", p.heading_prior);
  require(positive(p.wall_band_m), "wall_band_m", "finite and > 0", p.wall_band_m);
  require(std::isfinite(p.peak_fraction) && p.peak_fraction > 0.0 && p.peak_fraction <= 1.0,
          "peak_fraction", "in (0, 1]", p.peak_fraction);
  require(p.min_wall_points >= 3, "min_wall_points", ">= 3", p.min_wall_points);
  require(positive(p.clearance_half_width_m), "clearance_half_width_m", "finite and > 0",
          p.clearance_half_width_m);
  require(std::isfinite(p.obstacle_bin_m) && p.obstacle_bin_m >= 0.01, "obstacle_bin_m",
          "finite and >= 0.01", p.obstacle_bin_m);
  require(p.obstacle_bin_m * 1e5 >= p.max_range_m, "obstacle_bin_m", "at least max_range_m / 1e5",
          p.obstacle_bin_m);
  require(p.min_obstacle_points >= 1, "min_obstacle_points", ">= 1", p.min_obstacle_points);
  require(positive(p.end_wall_depth_m), "end_wall_depth_m", "finite and > 0", p.end_wall_depth_m);
  require(
      std::isfinite(p.end_wall_coverage) && p.end_wall_coverage > 0.0 && p.end_wall_coverage <= 1.0,
      "end_wall_coverage", "in (0, 1]", p.end_wall_coverage);
}

CorridorEstimator::CorridorEstimator(CorridorParams params) : params_(params) {
  validate(params_);
  coarse_angles_ = std::max(2, static_cast<int>(std::lround(kPi / params_.coarse_angle_step_rad)));
  lateral_bins_ =
      static_cast<int>(std::ceil(2.0 * params_.max_wall_distance_m / params_.lateral_bin_m));
  ahead_bins_ = static_cast<int>(std::ceil(params_.max_range_m / params_.obstacle_bin_m)) + 2;
  score_histogram_.assign(static_cast<std::size_t>(lateral_bins_), 0);
  lateral_.assign(static_cast<std::size_t>(lateral_bins_), 0);
  ahead_count_.assign(static_cast<std::size_t>(ahead_bins_), 0);
  ahead_min_.assign(static_cast<std::size_t>(ahead_bins_), 0.0);
  coverage_.assign(
      static_cast<std::size_t>(std::ceil(2.0 * params_.max_wall_distance_m / kCoverageCell_m)) + 1,
      0);
  fit_.reserve(static_cast<std::size_t>(params_.max_fit_points) + 1);
}

void CorridorEstimator::reserve(std::size_t points) {
  slice_.reserve(points);
}

// How well the lines along axis_rad concentrate the fit points: the sum of squared counts of their
// lateral histogram, weighted towards the heading.
double CorridorEstimator::directionScore(double axis_rad) {
  const CorridorParams& p = params_;
  const double c = std::cos(axis_rad), s = std::sin(axis_rad);
  std::fill(score_histogram_.begin(), score_histogram_.end(), 0);
  for (const Eigen::Vector2d& q : fit_) {
    const double along = c * q.x() + s * q.y();
    if (along < -p.fit_behind_m || along > p.fit_ahead_m) continue;
    const double lat = -s * q.x() + c * q.y();
    const double a = std::abs(lat);
    if (a < p.min_wall_distance_m || a >= p.max_wall_distance_m) continue;
    const int bin = static_cast<int>((lat + p.max_wall_distance_m) / p.lateral_bin_m);
    if (bin >= 0 && bin < lateral_bins_) ++score_histogram_[static_cast<std::size_t>(bin)];
  }
  double sum = 0.0;
  for (const int n : score_histogram_) sum += static_cast<double>(n) * n;
  return sum * (1.0 - p.heading_prior * std::abs(wrapAxis(axis_rad)) / (kPi / 2.0));
}

// The nearest strong peak of the lateral histogram on one side (+1 left, -1 right), refitted.
CorridorEstimator::Wall CorridorEstimator::findWall(double axis_rad, int side) const {
  const CorridorParams& p = params_;
  const double c = std::cos(axis_rad), s = std::sin(axis_rad);
  std::fill(lateral_.begin(), lateral_.end(), 0);
  for (const Eigen::Vector2d& q : slice_) {
    const double along = c * q.x() + s * q.y();
    if (along < -p.fit_behind_m || along > p.fit_ahead_m) continue;
    const double lat = -s * q.x() + c * q.y();
    if (lat * side < p.min_wall_distance_m || std::abs(lat) >= p.max_wall_distance_m) continue;
    const int bin = static_cast<int>((lat + p.max_wall_distance_m) / p.lateral_bin_m);
    if (bin >= 0 && bin < lateral_bins_) ++lateral_[static_cast<std::size_t>(bin)];
  }
  const auto smoothed = [&](int b) {
    int sum = 0;
    for (int j = b - 1; j <= b + 1; ++j) {
      if (j >= 0 && j < lateral_bins_) sum += lateral_[static_cast<std::size_t>(j)];
    }
    return sum;
  };
  // Bins ordered from the vehicle outwards on this side.
  const int centre = static_cast<int>(p.max_wall_distance_m / p.lateral_bin_m);
  const int first = side > 0 ? centre : centre - 1;
  const int count = side > 0 ? lateral_bins_ - centre : centre;
  int strongest = 0;
  for (int i = 0; i < count; ++i) strongest = std::max(strongest, smoothed(first + side * i));
  const int needed =
      std::max(p.min_wall_points, static_cast<int>(std::ceil(p.peak_fraction * strongest)));
  for (int i = 0; i < count; ++i) {
    const int b = first + side * i;
    const int v = smoothed(b);
    if (v < needed || v < smoothed(b - 1) || v < smoothed(b + 1)) continue;
    const double lat = -p.max_wall_distance_m + (b + 0.5) * p.lateral_bin_m;
    return refitWall(axis_rad, lat);
  }
  return {};
}

// The wall line through the inliers within wall_band_m of `lateral_m` (mean lateral offset).
CorridorEstimator::Wall CorridorEstimator::refitWall(double axis_rad, double lateral_m) const {
  const CorridorParams& p = params_;
  const double c = std::cos(axis_rad), s = std::sin(axis_rad);
  double sum = 0.0;
  int n = 0;
  for (const Eigen::Vector2d& q : slice_) {
    const double along = c * q.x() + s * q.y();
    if (along < -p.fit_behind_m || along > p.fit_ahead_m) continue;
    const double lat = -s * q.x() + c * q.y();
    if (std::abs(lat - lateral_m) > p.wall_band_m) continue;
    sum += lat;
    ++n;
  }
  Wall w;
  w.points = n;
  w.found = n >= p.min_wall_points;
  w.lateral_m = n > 0 ? sum / n : lateral_m;
  return w;
}

CorridorEstimate CorridorEstimator::estimate(const pcl::PointCloud<estimation::LidarPoint>& cloud,
                                             const Eigen::Isometry3d& T_body_sensor,
                                             const estimation::HeroState& state) {
  const CorridorParams& p = params_;
  CorridorEstimate out;
  out.stamp_us = static_cast<TimeUs>(cloud.header.stamp);
  if (!state.valid) {
    out.reason = "state not valid";
    return out;
  }
  const double qn = state.q_world_body.norm();
  if (!state.q_world_body.coeffs().allFinite() || std::abs(qn - 1.0) > 1e-3) {
    out.reason = "attitude not finite or not a unit quaternion";
    return out;
  }
  if (!T_body_sensor.matrix().allFinite()) {
    out.reason = "sensor extrinsic not finite";
    return out;
  }
  const Eigen::Matrix3d R_world_body = state.q_world_body.normalized().toRotationMatrix();
  out.yaw_rad = std::atan2(R_world_body(1, 0), R_world_body(0, 0));
  const Eigen::Matrix3d R_heading_body =
      Eigen::AngleAxisd(-out.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_world_body;
  const Eigen::Matrix3d A = R_heading_body * T_body_sensor.linear();
  const Eigen::Vector3d b = R_heading_body * T_body_sensor.translation();

  // Level and slice.
  slice_.clear();
  const std::size_t size = cloud.points.size();
  const std::size_t width = cloud.width;
  const bool organised = cloud.height > 1 && width > 2 && width * cloud.height == size;
  const auto rangeOf = [&](std::size_t i) {
    const auto& q = cloud.points[i];
    return std::sqrt(static_cast<double>(q.x) * q.x + static_cast<double>(q.y) * q.y +
                     static_cast<double>(q.z) * q.z);
  };
  for (std::size_t i = 0; i < size; ++i) {
    const auto& q = cloud.points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const double r = rangeOf(i);
    if (r < p.min_range_m || r > p.max_range_m) continue;
    if (organised && r < p.coherence_range_m &&
        !coherentReturn(cloud, i, r, p.coherence_tolerance_m, p.coherence_columns)) {
      continue;
    }
    const Eigen::Vector3d h = A * Eigen::Vector3d(q.x, q.y, q.z) + b;
    if (std::abs(h.z()) > p.slice_half_height_m) continue;
    slice_.emplace_back(h.x(), h.y());
  }
  out.slice_points = static_cast<int>(slice_.size());
  if (out.slice_points < p.min_wall_points) {
    out.reason = "too few returns in the slice";
    return out;
  }

  // Direction search over a strided subset.
  const std::size_t stride =
      (slice_.size() + static_cast<std::size_t>(p.max_fit_points) - 1) / p.max_fit_points;
  fit_.clear();
  for (std::size_t i = 0; i < slice_.size(); i += stride) fit_.push_back(slice_[i]);
  // Coarse over (-90, 90] deg, then fine within a coarse step of the best.
  const double coarse = kPi / coarse_angles_;
  double axis = 0.0, best_score = -1.0;
  for (int k = 0; k < coarse_angles_; ++k) {
    const double a = -kPi / 2.0 + coarse * (k + 1);
    const double score = directionScore(a);
    if (score > best_score) {
      best_score = score;
      axis = a;
    }
  }
  const double fine = p.angle_step_rad;
  const int fine_steps = static_cast<int>(std::ceil(coarse / fine));
  const double centre = axis;
  for (int j = -fine_steps; j <= fine_steps; ++j) {
    if (j == 0) continue;
    const double a = centre + j * fine;
    const double score = directionScore(a);
    if (score > best_score) {
      best_score = score;
      axis = a;
    }
  }
  {
    // Parabola through the neighbours' scores.
    const double lo = directionScore(axis - fine);
    const double hi = directionScore(axis + fine);
    const double curvature = lo - 2.0 * best_score + hi;
    if (curvature < 0.0) axis += 0.5 * fine * (lo - hi) / curvature;
  }

  // Walls, then the two-parallel-line refinement of the axis and a refit along it.
  Wall left = findWall(axis, +1);
  Wall right = findWall(axis, -1);
  if (!left.found && !right.found) {
    out.reason = "no wall line in the slice";
    return out;
  }
  for (int iteration = 0; iteration < 2; ++iteration) {
    const double c = std::cos(axis), s = std::sin(axis);
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    Eigen::Vector2d mean_left = Eigen::Vector2d::Zero(), mean_right = Eigen::Vector2d::Zero();
    for (const Wall* w : {&left, &right}) {
      if (!w->found) continue;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
      int n = 0;
      for (const Eigen::Vector2d& q : slice_) {
        const double along = c * q.x() + s * q.y();
        if (along < -p.fit_behind_m || along > p.fit_ahead_m) continue;
        const double lat = -s * q.x() + c * q.y();
        if (std::abs(lat - w->lateral_m) > p.wall_band_m) continue;
        sum += q;
        outer += q * q.transpose();
        ++n;
      }
      const Eigen::Vector2d mean = sum / std::max(1, n);
      scatter += outer - n * mean * mean.transpose();
      (w == &left ? mean_left : mean_right) = mean;
    }
    const double pca = 0.5 * std::atan2(2.0 * scatter(0, 1), scatter(0, 0) - scatter(1, 1));
    const double refined = nearestAxis(pca, axis);
    if (std::abs(refined - axis) > coarse) break;  // the fit disagrees: keep the search's
    axis = refined;
    const double c2 = std::cos(axis), s2 = std::sin(axis);
    if (left.found) left = refitWall(axis, -s2 * mean_left.x() + c2 * mean_left.y());
    if (right.found) right = refitWall(axis, -s2 * mean_right.x() + c2 * mean_right.y());
  }
  axis = wrapAxis(axis);
  if (!left.found && !right.found) {
    out.reason = "no wall line in the slice";
    return out;
  }
  out.valid = true;
  out.reason = "";
  out.axis_rad = axis;
  out.left_found = left.found;
  out.right_found = right.found;
  if (left.found) {
    out.left_m = left.lateral_m;
    out.left_points = left.points;
  }
  if (right.found) {
    out.right_m = -right.lateral_m;
    out.right_points = right.points;
  }
  if (left.found && right.found) {
    out.width_m = out.left_m + out.right_m;
    out.offset_m = 0.5 * (out.right_m - out.left_m);
  }

  // Free distance ahead in the swept band, and the confidence over the fit window.
  const double c = std::cos(axis), s = std::sin(axis);
  std::fill(ahead_count_.begin(), ahead_count_.end(), 0);
  int window = 0;
  for (const Eigen::Vector2d& q : slice_) {
    const double along = c * q.x() + s * q.y();
    const double lat = -s * q.x() + c * q.y();
    if (along >= -p.fit_behind_m && along <= p.fit_ahead_m) ++window;
    if (along <= 0.0 || std::abs(lat) >= p.clearance_half_width_m) continue;
    const int bin = static_cast<int>(along / p.obstacle_bin_m);
    if (bin >= ahead_bins_) continue;
    const std::size_t bi = static_cast<std::size_t>(bin);
    if (ahead_count_[bi] == 0 || along < ahead_min_[bi]) ahead_min_[bi] = along;
    ++ahead_count_[bi];
  }
  out.confidence =
      window > 0 ? std::min(1.0, static_cast<double>(out.left_points + out.right_points) / window)
                 : 0.0;
  out.free_ahead_m = p.max_range_m;
  for (int bin = 0; bin + 1 < ahead_bins_; ++bin) {
    const std::size_t bi = static_cast<std::size_t>(bin);
    // Two bins' worth, so a far wall that few beams reach still counts.
    if (ahead_count_[bi] > 0 && ahead_count_[bi] + ahead_count_[bi + 1] >= p.min_obstacle_points) {
      out.free_ahead_m = ahead_min_[bi];
      break;
    }
  }
  if (out.free_ahead_m < p.max_range_m) {
    const double lo = out.right_found ? -(out.right_m - p.wall_band_m) : -p.clearance_half_width_m;
    const double hi = out.left_found ? out.left_m - p.wall_band_m : p.clearance_half_width_m;
    const int cells = std::clamp(static_cast<int>(std::ceil((hi - lo) / kCoverageCell_m)), 1,
                                 static_cast<int>(coverage_.size()));
    std::fill(coverage_.begin(), coverage_.begin() + cells, 0);
    for (const Eigen::Vector2d& q : slice_) {
      const double along = c * q.x() + s * q.y();
      if (along < out.free_ahead_m - p.obstacle_bin_m ||
          along > out.free_ahead_m + p.end_wall_depth_m) {
        continue;
      }
      const double lat = -s * q.x() + c * q.y();
      if (lat < lo || lat >= hi) continue;
      const int cell = static_cast<int>((lat - lo) / kCoverageCell_m);
      if (cell >= 0 && cell < cells) coverage_[static_cast<std::size_t>(cell)] = 1;
    }
    int covered = 0;
    for (int i = 0; i < cells; ++i) covered += coverage_[static_cast<std::size_t>(i)];
    out.end_wall = static_cast<double>(covered) / cells >= p.end_wall_coverage;
  }
  return out;
}

}  // namespace hero::planners
