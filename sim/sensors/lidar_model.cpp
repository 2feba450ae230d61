#include "sim/sensors/lidar_model.hpp"

#include "sim/sensors/beam_effects.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>

namespace hero::sim {
namespace {

void require(bool ok, const char* field, const char* expected) {
  if (!ok)
    throw std::invalid_argument(std::string("LidarParams.") + field + ": expected " + expected);
}

void validate(const LidarParams& p) {
  require(p.rings >= 1 && p.rings <= 256, "rings", "1 .. 256");
  require(p.columns >= 1, "columns", ">= 1");
  require(std::isfinite(p.elevation_min_deg) && p.elevation_min_deg >= -90.0, "elevation_min_deg",
          "a finite angle >= -90");
  require(std::isfinite(p.elevation_max_deg) && p.elevation_max_deg <= 90.0 &&
              (p.elevation_max_deg > p.elevation_min_deg || p.rings == 1),
          "elevation_max_deg", "a finite angle <= 90 above elevation_min_deg");
  checkBeamParams("LidarParams", {p.rate_hz, p.min_range_m, p.max_range_m, p.range_noise_std_m,
                                  p.invalid_return_probability, p.dust_near_return_probability,
                                  p.dust_dropout_probability, p.dust_near_range_max_m,
                                  "invalid_return_probability"});
  require(std::isfinite(p.dust_visibility_m) && p.dust_visibility_m > 0.0, "dust_visibility_m",
          "> 0");
  require(p.T_body_lidar.matrix().allFinite(), "T_body_lidar", "a finite transform");
  require(p.cast_threads >= 1 && p.cast_threads <= 16, "cast_threads", "1 .. 16");
}

constexpr std::size_t kNormalTableSize = 4096;  // indexed by the low 12 bits of a draw

// Two independent uniforms in [0, 1) from one 64-bit draw (24 bits each: plenty for decisions),
// from the bits above the 12 that pick the noise.
struct UniformPair {
  double a, b;
};
UniformPair uniforms(std::uint64_t bits) {
  constexpr double kScale = 1.0 / 16777216.0;
  return {static_cast<double>(bits >> 40) * kScale,
          static_cast<double>((bits >> 16) & 0xFFFFFFu) * kScale};
}

}  // namespace

// Casts a scan in chunks of kChunkRays consecutive beams on the caller's thread and the workers:
// each thread takes the next chunk from a shared counter until none is left (small chunks keep the
// wait for a slow thread's last chunk short on a loaded host). A thread that casts a chunk once the
// caller has drawn the scan's random bits also finishes it (noise and effects, LidarModel::
// finishBeams); the caller finishes the chunks cast before that at the end. The workers sleep on
// `generation_` between scans; the caller sleeps on `busy_` until the last worker is done.
class LidarModel::ChunkCaster {
 public:
  static constexpr std::size_t kChunkRays = 360;

  ChunkCaster(const MineWorld& world, const LidarModel& model, std::size_t beams, int workers)
      : world_(world), model_(model), finished_((beams + kChunkRays - 1) / kChunkRays, 0) {
    threads_.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  ~ChunkCaster() {
    stop_.store(true);
    generation_.fetch_add(1);
    generation_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  ChunkCaster(const ChunkCaster&) = delete;
  ChunkCaster& operator=(const ChunkCaster&) = delete;

  // ranges_m[i] = castRays' range of R * directions[i] (written to world_directions[i]), then
  // finished by model_.finishBeams. The caller runs `draw` (which must fill the beams' random bits)
  // once the workers are casting, then casts and finishes chunks itself.
  template <typename Draw>
  void cast(const Eigen::Vector3d& origin, const Eigen::Matrix3d& R,
            std::span<const Eigen::Vector3d> directions,
            std::span<Eigen::Vector3d> world_directions, double max_range_m,
            std::span<float> ranges_m, Draw&& draw) {
    start_ = world_.scanStart(origin);
    R_ = R;
    directions_ = directions;
    world_directions_ = world_directions;
    ranges_m_ = ranges_m;
    max_range_m_ = max_range_m;
    std::fill(finished_.begin(), finished_.end(), std::uint8_t{0});
    bits_ready_.store(false);
    next_chunk_.store(0);
    busy_.store(static_cast<unsigned>(threads_.size()));
    generation_.fetch_add(1);
    generation_.notify_all();
    draw();
    bits_ready_.store(true, std::memory_order_release);
    castChunks();
    for (unsigned busy = busy_.load(); busy != 0; busy = busy_.load()) busy_.wait(busy);
    const std::size_t n = directions_.size();
    for (std::size_t chunk = 0; chunk * kChunkRays < n; ++chunk) {
      if (!finished_[chunk]) finish(chunk);
    }
  }

 private:
  void finish(std::size_t chunk) {
    const std::size_t first = chunk * kChunkRays;
    model_.finishBeams(first, std::min(kChunkRays, directions_.size() - first), ranges_m_);
  }
  void castChunks() {
    const std::size_t n = directions_.size();
    for (std::size_t chunk = next_chunk_.fetch_add(1); chunk * kChunkRays < n;
         chunk = next_chunk_.fetch_add(1)) {
      const std::size_t first = chunk * kChunkRays, count = std::min(kChunkRays, n - first);
      for (std::size_t i = first; i < first + count; ++i)
        world_directions_[i] = R_ * directions_[i];
      world_.castRays(start_, world_directions_.subspan(first, count), max_range_m_,
                      ranges_m_.subspan(first, count));
      if (bits_ready_.load(std::memory_order_acquire)) {
        finish(chunk);
        finished_[chunk] = 1;
      }
    }
  }
  void work() {
    unsigned seen = 0;
    for (;;) {
      generation_.wait(seen);
      seen = generation_.load();
      if (stop_.load()) return;
      castChunks();
      if (busy_.fetch_sub(1) == 1) busy_.notify_one();
    }
  }

  const MineWorld& world_;
  const LidarModel& model_;
  // The scan being cast: written by cast() before it bumps generation_, read by the workers after.
  OccupancyGrid::ScanStart start_;
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  std::span<const Eigen::Vector3d> directions_;
  std::span<Eigen::Vector3d> world_directions_;
  std::span<float> ranges_m_;
  double max_range_m_ = 0.0;
  // Per chunk: finished by the thread that cast it (read by the caller once busy_ is 0).
  std::vector<std::uint8_t> finished_;
  std::atomic<bool> bits_ready_{false};  // the caller has drawn beam_bits_ for this scan
  std::atomic<std::size_t> next_chunk_{0};
  std::atomic<unsigned> generation_{0};
  std::atomic<unsigned> busy_{0};
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

double lidarRingElevation(const LidarScan& layout, int ring) {
  return layout.rings > 1
             ? layout.elevation_min_rad +
                   (layout.elevation_max_rad - layout.elevation_min_rad) * ring / (layout.rings - 1)
             : layout.elevation_min_rad;
}

double lidarColumnAzimuth(const LidarScan& layout, int column) {
  return 2.0 * std::numbers::pi * column / layout.columns;
}

Eigen::Vector3d lidarBeamDirection(const LidarScan& layout, int ring, int column) {
  const double elevation = lidarRingElevation(layout, ring);
  const double azimuth = lidarColumnAzimuth(layout, column);
  const double c = std::cos(elevation);
  return {c * std::cos(azimuth), c * std::sin(azimuth), std::sin(elevation)};
}

LidarModel::LidarModel(const MineWorld& world, LidarParams params, std::uint64_t seed)
    : world_(world), params_(std::move(params)), rng_(seed) {
  validate(params_);
  LidarScan layout;
  layout.rings = params_.rings;
  layout.columns = params_.columns;
  layout.elevation_min_rad = params_.elevation_min_deg * std::numbers::pi / 180.0;
  layout.elevation_max_rad = params_.elevation_max_deg * std::numbers::pi / 180.0;
  directions_.reserve(static_cast<std::size_t>(params_.rings) * params_.columns);
  for (int ring = 0; ring < params_.rings; ++ring) {
    for (int column = 0; column < params_.columns; ++column) {
      directions_.push_back(lidarBeamDirection(layout, ring, column));
    }
  }
  world_directions_.resize(directions_.size());
  beam_bits_.resize(directions_.size());
  std::normal_distribution<double> normal(0.0, 1.0);
  normal_table_.resize(kNormalTableSize);
  double sum = 0.0, sum_sq = 0.0;
  for (double& v : normal_table_) {
    v = normal(rng_);
    sum += v;
  }
  const double mean = sum / kNormalTableSize;
  for (double& v : normal_table_) sum_sq += (v - mean) * (v - mean);
  const double scale = 1.0 / std::sqrt(sum_sq / kNormalTableSize);
  for (double& v : normal_table_) v = (v - mean) * scale;
  caster_ =
      std::make_unique<ChunkCaster>(world_, *this, directions_.size(), params_.cast_threads - 1);
}

LidarModel::~LidarModel() = default;

void LidarModel::scan(const Eigen::Isometry3d& T_world_body, TimeUs stamp_us,
                      const EnvironmentConditions& env, LidarScan& out) {
  out.stamp_us = stamp_us;
  out.rings = params_.rings;
  out.columns = params_.columns;
  out.elevation_min_rad = params_.elevation_min_deg * std::numbers::pi / 180.0;
  out.elevation_max_rad = params_.elevation_max_deg * std::numbers::pi / 180.0;
  out.T_world_lidar = T_world_body * params_.T_body_lidar;
  out.range_m.resize(directions_.size());

  const double dust = dustDensity(env.dust_density);
  effects_.p_near = dust * params_.dust_near_return_probability;
  // Dropouts that do not depend on the range: clear-air ones and the dust's.
  effects_.keep_any =
      (1.0 - params_.invalid_return_probability) * (1.0 - dust * params_.dust_dropout_probability);
  effects_.random = effects_.p_near > 0.0 || effects_.keep_any < 1.0;
  effects_.attenuation_per_m = dust / params_.dust_visibility_m;

  // The beams' draws do not depend on the ranges: the caller takes them while the workers cast.
  caster_->cast(out.T_world_lidar.translation(), out.T_world_lidar.linear(), directions_,
                world_directions_, params_.max_range_m, out.range_m, [this] {
                  for (std::uint64_t& bits : beam_bits_) bits = rng_();
                });
}

void LidarModel::finishBeams(std::size_t first, std::size_t count, std::span<float> range_m) const {
  constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = first; i < first + count; ++i) {
    const std::uint64_t bits = beam_bits_[i];
    double r = range_m[i] + params_.range_noise_std_m *
                                normal_table_[bits & (kNormalTableSize - 1)];  // NaN stays
    if (effects_.random) {
      const UniformPair u = uniforms(bits);
      const double keep = r > params_.dust_near_range_max_m && effects_.attenuation_per_m > 0.0
                              ? effects_.keep_any * std::exp(-effects_.attenuation_per_m * r)
                              : effects_.keep_any;
      r = dustAndDropouts(r, u.a, u.b, effects_.p_near, keep, params_.min_range_m,
                          params_.dust_near_range_max_m);
    }
    range_m[i] =
        r >= params_.min_range_m && r <= params_.max_range_m ? static_cast<float>(r) : kNoReturn;
  }
}

}  // namespace hero::sim
