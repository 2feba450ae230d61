// deep_mine (missions/worlds/deep_mine.yaml): what its layout promises an exploration run — its
// size, every drift reachable from the portal, each junction and the shaft joining what they say,
// the two loops, the dead ends, and floors where the segments put them.
#include "sim/world/mine_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace hero::sim {
namespace {

using Eigen::Vector3d;

double g_load_ms = 0.0;

const MineWorld& deepMine() {
  static const MineWorld w = [] {
    const auto start = std::chrono::steady_clock::now();
    MineWorld loaded = MineWorld::load(std::string(HERO_WORLDS_DIR) + "/deep_mine.yaml");
    g_load_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return loaded;
  }();
  return w;
}

const SegmentSpec& segment(const std::string& name) {
  for (const SegmentSpec& s : deepMine().description().segments) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("no segment " + name);
}

const JunctionSpec& junction(const std::string& name) {
  for (const JunctionSpec& j : deepMine().description().junctions) {
    if (j.name == name) return j;
  }
  throw std::invalid_argument("no junction " + name);
}

// A point on a segment's centre line, `along_m` of horizontal arc length from its first point,
// `up_m` above its floor.
Vector3d alongSegment(const SegmentSpec& s, double along_m, double up_m) {
  for (std::size_t k = 0; k + 1 < s.points_m.size(); ++k) {
    const Vector3d& a = s.points_m[k];
    const Vector3d& b = s.points_m[k + 1];
    const double length = (b - a).head<2>().norm();
    if (along_m <= length || k + 2 == s.points_m.size()) {
      const double f = std::clamp(along_m / length, 0.0, 1.0);
      return a + f * (b - a) + Vector3d(0.0, 0.0, up_m);
    }
    along_m -= length;
  }
  return s.points_m.back();
}

double horizontalLength(const SegmentSpec& s) {
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < s.points_m.size(); ++k) {
    length += (s.points_m[k + 1] - s.points_m[k]).head<2>().norm();
  }
  return length;
}

// A lattice of points 0.5 m apart over a box (the whole world by default), and the points reached
// from a seed through free space: a point is open when it and the six points 0.3 m (the vehicle's
// body radius) away along the axes are free, and the walk steps between open neighbours along the
// axes. Rock a walk could step over is at most 0.2 m thick; the rock between drifts is metres
// thick.
class FreeLattice {
 public:
  static constexpr double kStepM = 0.5;
  static constexpr double kBodyM = 0.3;
  static constexpr double kHuge = 1e9;

  // The lattice covers the box [lo, hi] (the whole world by default); `allowed` further restricts
  // the points (a plug across a drift, one level only).
  FreeLattice(const MineWorld& w, const Vector3d& seed,
              const std::function<bool(const Vector3d&)>& allowed = {},
              const Vector3d& lo = Vector3d::Constant(-kHuge),
              const Vector3d& hi = Vector3d::Constant(kHuge))
      : w_(w), lo_(lo.cwiseMax(w.minCorner()) + Vector3d::Constant(0.5 * kStepM)) {
    const Vector3d top = hi.cwiseMin(w.maxCorner());
    for (int a = 0; a < 3; ++a) {
      n_[a] = std::max(1, static_cast<int>(std::floor((top[a] - lo_[a]) / kStepM)) + 1);
    }
    seen_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], 0);
    const auto open = [&](const Vector3d& p) {
      if (allowed && !allowed(p)) return false;
      if (!w_.isFree(p)) return false;
      for (int a = 0; a < 3; ++a) {
        for (double sign : {-1.0, 1.0}) {
          if (!w_.isFree(p + sign * kBodyM * Vector3d::Unit(a))) return false;
        }
      }
      return true;
    };
    const std::int64_t first = nearest(seed);
    if (first < 0 || !open(position(first))) return;
    std::vector<std::int64_t> queue{first};
    seen_[first] = 2;
    const std::int64_t strides[3] = {1, n_[0], static_cast<std::int64_t>(n_[0]) * n_[1]};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::int64_t i = queue[head];
      const std::int64_t c[3] = {i % n_[0], (i / n_[0]) % n_[1], i / strides[2]};
      for (int a = 0; a < 3; ++a) {
        for (int sign : {-1, 1}) {
          if (c[a] + sign < 0 || c[a] + sign >= n_[a]) continue;
          const std::int64_t j = i + sign * strides[a];
          if (seen_[j] != 0) continue;
          seen_[j] = 1;  // tried: reached if open, never tried again either way
          if (open(position(j))) {
            seen_[j] = 2;
            queue.push_back(j);
          }
        }
      }
    }
    reached_count_ = queue.size();
  }

  // Whether the lattice point nearest to p was reached.
  bool reached(const Vector3d& p) const {
    const std::int64_t i = nearest(p);
    return i >= 0 && seen_[i] == 2;
  }
  std::size_t reachedCount() const { return reached_count_; }

 private:
  std::int64_t nearest(const Vector3d& p) const {
    std::int64_t index = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      const long c = std::lround((p[a] - lo_[a]) / kStepM);
      if (c < 0 || c >= n_[a]) return -1;
      index += c * stride;
      stride *= n_[a];
    }
    return index;
  }
  Vector3d position(std::int64_t i) const {
    return lo_ +
           kStepM * Vector3d(static_cast<double>(i % n_[0]),
                             static_cast<double>((i / n_[0]) % n_[1]),
                             static_cast<double>(i / (static_cast<std::int64_t>(n_[0]) * n_[1])));
  }

  const MineWorld& w_;
  Vector3d lo_;
  int n_[3] = {0, 0, 0};
  std::vector<std::uint8_t> seen_;  // 0 untried, 1 tried and closed, 2 reached
  std::size_t reached_count_ = 0;
};

const Vector3d kInsidePortal(3.0, 0.0, 1.5);

// Rock across a drift: the lattice points within 0.75 m of the vertical plane through the middle of
// a segment's `piece`-th piece, across its width and height (with a metre to spare).
std::function<bool(const Vector3d&)> plug(const SegmentSpec& s, std::size_t piece) {
  const Vector3d a = s.points_m[piece], b = s.points_m[piece + 1];
  const Vector3d mid = 0.5 * (a + b);
  const Eigen::Vector2d u = (b - a).head<2>().normalized();
  const double half_width = 0.5 * std::max(s.width_m[piece], s.width_m[piece + 1]) + 1.0;
  const double height = std::max(s.height_m[piece], s.height_m[piece + 1]) + 1.0;
  return [=](const Vector3d& p) {
    const Eigen::Vector2d d = (p - mid).head<2>();
    const bool inside = std::abs(d.dot(u)) < 0.75 &&
                        std::abs(u.x() * d.y() - u.y() * d.x()) < half_width &&
                        p.z() > mid.z() - 1.0 && p.z() < mid.z() + height;
    return !inside;
  };
}

std::function<bool(const Vector3d&)> allOf(std::vector<std::function<bool(const Vector3d&)>> fs) {
  return [fs = std::move(fs)](const Vector3d& p) {
    for (const auto& f : fs) {
      if (!f(p)) return false;
    }
    return true;
  };
}

TEST(DeepMine, LoadsWithThreeLevelsAChamberAndAShaft) {
  const MineWorld& w = deepMine();
  const MineDescription& d = w.description();
  EXPECT_EQ(d.name, "deep_mine");
  EXPECT_EQ(d.chambers.size(), 1u);
  ASSERT_TRUE(d.outside.has_value());
  EXPECT_EQ(d.outside->portal, "portal");
  // The levels: every junction but the portal stands on one of three floors, 16 m apart.
  for (const JunctionSpec& j : d.junctions) {
    if (j.name == "portal") continue;
    const double z = j.at_m.z();
    EXPECT_TRUE(z == -4.0 || z == -20.0 || z == -36.0) << j.name << " at z = " << z;
  }
  EXPECT_EQ(junction("shaft_foot").height_m, 38.0);  // from level 3 to above the level-1 roof
  const Vector3d extent = w.maxCorner() - w.minCorner();
  EXPECT_LT(w.grid().memoryBytes(), 200e6);
  std::printf(
      "deep_mine grid: %.1f x %.1f x %.1f m, %zu shapes, %zu mixed bricks, %.1f MB, built in %.0f "
      "ms\n",
      extent.x(), extent.y(), extent.z(), w.shapes().size(), w.grid().mixedBrickCount(),
      w.grid().memoryBytes() / 1e6, g_load_ms);
}

// On the description alone (ctest runs every test in its own process: no grid build here).
TEST(DeepMine, HasAtLeast800MetresOfDrifts) {
  const MineDescription d = loadMineDescription(std::string(HERO_WORLDS_DIR) + "/deep_mine.yaml");
  double total = 0.0;
  for (const SegmentSpec& s : d.segments) {
    for (std::size_t k = 0; k + 1 < s.points_m.size(); ++k) {
      total += (s.points_m[k + 1] - s.points_m[k]).norm();
    }
  }
  std::printf("deep_mine drifts: %.1f m in %zu segments\n", total, d.segments.size());
  EXPECT_GE(total, 800.0);
}

// Every segment's centre line (sampled every 2 m, at mid height), the chamber and the shaft at
// each level are reached from inside the portal.
TEST(DeepMine, EveryDriftIsReachableFromThePortal) {
  const MineWorld& w = deepMine();
  const FreeLattice lattice(w, kInsidePortal);
  std::printf("reached %zu lattice points\n", lattice.reachedCount());
  for (const SegmentSpec& s : w.description().segments) {
    const double length = horizontalLength(s);
    for (double t = 0.0; t < length; t += 2.0) {  // (the last point stands on a closed end)
      const Vector3d p = alongSegment(s, std::min(t, length - 1.0), 0.5 * s.height_m.front());
      EXPECT_TRUE(lattice.reached(p)) << s.name << " at " << t << " m: " << p.transpose();
    }
  }
  EXPECT_TRUE(lattice.reached(w.description().chambers[0].center_m));
  for (double z : {-34.0, -25.0, -12.0, 0.0}) {
    EXPECT_TRUE(lattice.reached({80.0, -40.0, z})) << "shaft at z = " << z;
  }
  EXPECT_FALSE(lattice.reached({130.0, 30.0, -2.0}));  // the pillar inside the ring is rock
}

// Each junction joins its drifts on its own: from its centre, a walk that stays within 10 m of
// it (horizontally and vertically) reaches every segment meeting there, 8 m out along it.
TEST(DeepMine, EveryJunctionJoinsTheDriftsThatMeetThere) {
  const MineWorld& w = deepMine();
  int ends = 0;
  for (const JunctionSpec& j : w.description().junctions) {
    if (j.name == "portal") continue;
    const Vector3d centre = j.at_m + Vector3d(0.0, 0.0, 1.5);
    const Vector3d reach = Vector3d::Constant(10.0);
    const FreeLattice local(
        w, centre, [&](const Vector3d& p) { return (p - centre).head<2>().norm() < 10.0; },
        centre - reach, centre + reach);
    ASSERT_TRUE(local.reached(centre)) << j.name;
    for (const SegmentSpec& s : w.description().segments) {
      for (int end = 0; end < 2; ++end) {
        if (s.end_junctions[end] != j.name) continue;
        const double t = end == 0 ? 8.0 : horizontalLength(s) - 8.0;
        EXPECT_TRUE(local.reached(alongSegment(s, t, 1.5))) << j.name << " - " << s.name;
        ++ends;
      }
    }
  }
  EXPECT_EQ(ends, 24);
}

// The shaft is one free column: from its foot, a walk that stays in its footprint reaches the
// level-2 and level-1 stations, and the axis is clear from the foot to the shaft's head.
TEST(DeepMine, TheShaftJoinsTheThreeLevels) {
  const MineWorld& w = deepMine();
  const JunctionSpec& foot = junction("shaft_foot");
  const Vector3d axis = foot.at_m;
  const Vector3d lo = axis - Vector3d(foot.radius_m, foot.radius_m, 1.0);
  const Vector3d hi = axis + Vector3d(foot.radius_m, foot.radius_m, foot.height_m + 1.0);
  const FreeLattice shaft(
      w, axis + Vector3d(0.0, 0.0, 1.5),
      [&](const Vector3d& p) { return (p - axis).head<2>().norm() < foot.radius_m; }, lo, hi);
  EXPECT_TRUE(shaft.reached(junction("shaft_l2").at_m + Vector3d(0.0, 0.0, 1.5)));
  EXPECT_TRUE(shaft.reached(junction("shaft_l1").at_m + Vector3d(0.0, 0.0, 1.5)));
  const auto up = w.castRay(axis + Vector3d(0.0, 0.0, 1.0), Vector3d::UnitZ(), 100.0);
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(*up, foot.height_m - 1.0, 0.1);
  EXPECT_NEAR(w.floorHeightAt(axis.x(), axis.y()), axis.z(), 0.1);  // the shaft's floor: its foot
}

// The ring on level 1 is a loop: with rock plugged across any one of its four drifts, a walk that
// stays on level 1 still reaches both sides of the plug. With the ring cut on both sides of
// l1_east, l1_east is still reached from the portal, through the shaft, level 2 and the ramp (the
// second loop), but no longer once the shaft is plugged too between levels 1 and 2.
TEST(DeepMine, TheRingAndTheLevelsMakeLoops) {
  const MineWorld& w = deepMine();
  const auto level1 = [](const Vector3d& p) { return p.z() > -8.0; };
  for (const char* name : {"l1_main", "l1_east_crosscut", "l1_back", "l1_west_crosscut"}) {
    const SegmentSpec& s = segment(name);
    const std::size_t piece = s.points_m.size() / 2 - 1;
    const FreeLattice cut(w, kInsidePortal, allOf({level1, plug(s, piece)}));
    const Vector3d a = s.points_m[piece], b = s.points_m[piece + 1];
    const Vector3d mid = 0.5 * (a + b), u = (b - a).normalized();
    EXPECT_TRUE(cut.reached(mid - 3.0 * u + Vector3d(0.0, 0.0, 1.5))) << name;
    EXPECT_TRUE(cut.reached(mid + 3.0 * u + Vector3d(0.0, 0.0, 1.5))) << name;
  }
  const Vector3d l1_east = junction("l1_east").at_m + Vector3d(0.0, 0.0, 1.5);
  const auto ring_cut = allOf({plug(segment("l1_main"), 0), plug(segment("l1_east_crosscut"), 0)});
  EXPECT_TRUE(FreeLattice(w, kInsidePortal, ring_cut).reached(l1_east));
  const auto shaft_plugged = [](const Vector3d& p) {
    return !(std::abs(p.z() + 12.0) < 1.0 &&
             (p - Vector3d(80.0, -40.0, 0.0)).head<2>().norm() < 5.0);
  };
  const FreeLattice no_way(w, kInsidePortal, allOf({ring_cut, shaft_plugged}));
  EXPECT_FALSE(no_way.reached(l1_east));
  EXPECT_TRUE(no_way.reached(junction("l1_ne").at_m + Vector3d(0.0, 0.0, 1.5)));
}

// Every segment end that is not a junction is a dead end closed by a flat wall, except the chamber
// drift, which ends inside the chamber (a ray along it runs on to the chamber's far wall).
TEST(DeepMine, DeadEndsAreClosedAndTheChamberDriftOpensIntoTheChamber) {
  const MineWorld& w = deepMine();
  int dead_ends = 0;
  for (const SegmentSpec& s : w.description().segments) {
    if (!s.end_junctions[1].empty()) continue;
    ASSERT_TRUE(s.end_junctions[0].size() > 0) << s.name;
    const Vector3d end = s.points_m.back(), before = s.points_m[s.points_m.size() - 2];
    const Vector3d u = (end - before).normalized();
    const Vector3d from = end - 6.0 * u + Vector3d(0.0, 0.0, 1.5);
    const auto range = w.castRay(from, u, 100.0);
    ASSERT_TRUE(range.has_value()) << s.name;
    if (s.name == "l3_chamber_drift") {
      const ChamberSpec& c = w.description().chambers[0];
      EXPECT_NEAR(from.x() - *range, c.center_m.x() - 0.5 * c.size_m.x(), 0.1);
    } else {
      EXPECT_NEAR(*range, 6.0, 0.1) << s.name;
      ++dead_ends;
    }
  }
  EXPECT_EQ(dead_ends, 4);
}

// Along every piece of every segment, on the centre line and near either wall, the floor
// is the segment's (linear between its points) to within a cell; the ends of the pieces, where
// junction and bend columns stand on their own flat floors, are left out. The chamber's floor is
// its bottom, the outside's its ground.
TEST(DeepMine, FloorsAreWhereTheSegmentsSay) {
  const MineWorld& w = deepMine();
  const double cell = w.grid().resolution();
  int samples = 0;
  for (const SegmentSpec& s : w.description().segments) {
    for (std::size_t k = 0; k + 1 < s.points_m.size(); ++k) {
      const Vector3d a = s.points_m[k], b = s.points_m[k + 1];
      const double length = (b - a).head<2>().norm();
      const Eigen::Vector2d u = (b - a).head<2>() / length;
      const Eigen::Vector2d left(-u.y(), u.x());
      for (double t = 4.0; t <= length - 4.0; t += 1.0) {
        const Vector3d p = a + (t / length) * (b - a);
        // As far out as the rough walls leave every height of the column free.
        const double side =
            0.5 * std::min(s.width_m[k], s.width_m[k + 1]) - s.roughness.amplitude_m - 0.2;
        for (double across : {-side, 0.0, side}) {
          const Eigen::Vector2d xy = p.head<2>() + across * left;
          // The floor is flat across a cell: a sloping one reads 0.1 m x slope lower at most.
          EXPECT_NEAR(w.floorHeightAt(xy.x(), xy.y()), p.z(), cell + 0.02)
              << s.name << " piece " << k << " at " << t << " m, " << across << " m across";
          ++samples;
        }
      }
    }
  }
  EXPECT_GT(samples, 2000);
  const ChamberSpec& c = w.description().chambers[0];
  EXPECT_NEAR(w.floorHeightAt(c.center_m.x(), c.center_m.y()), c.center_m.z() - 0.5 * c.size_m.z(),
              cell);
  EXPECT_NEAR(w.floorHeightAt(-20.0, 10.0), 0.0, cell);
}

// The grid is built by deciding whole bricks and blocks from the distance at their centre. A
// tunnel piece's floor and roof distances are vertical, an overestimate on a slope, so check the
// 1:7 ramp and the shaft cell by cell: every sampled cell is free exactly when its centre is
// inside the shapes. Ramp samples lie within a metre of its cross-section (walls, floor, roof).
TEST(DeepMine, TheGridMatchesTheShapesOnTheRampAndInTheShaft) {
  const MineWorld& w = deepMine();
  const double res = w.grid().resolution();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto check = [&](const std::function<Vector3d()>& sample, const char* where) {
    int free = 0, mismatches = 0;
    constexpr int kSamples = 50000;
    for (int i = 0; i < kSamples; ++i) {
      const Vector3d p = sample();
      const Vector3d cell = (p - w.minCorner()) / res;
      const Vector3d centre = w.minCorner() + res * (cell.array().floor() + 0.5).matrix();
      const bool inside = w.signedDistance(centre) > 0.0;
      mismatches += inside != w.isFree(p);
      free += inside;
    }
    EXPECT_EQ(mismatches, 0) << where;
    EXPECT_GT(free, kSamples / 4) << where;  // free space and rock both sampled
    EXPECT_LT(free, 3 * kSamples / 4) << where;
  };
  const SegmentSpec& ramp = segment("ramp");
  const double length = horizontalLength(ramp);
  check(
      [&]() -> Vector3d {
        const double t = length * unit(rng);
        const Vector3d a = alongSegment(ramp, t - 0.5, 0.0), b = alongSegment(ramp, t + 0.5, 0.0);
        const Eigen::Vector2d u = (b - a).head<2>().normalized();
        const Vector3d across(-u.y(), u.x(), 0.0);
        return alongSegment(ramp, t, 0.0) + (7.0 * unit(rng) - 3.5) * across +
               Vector3d(0.0, 0.0, 6.5 * unit(rng) - 1.0);
      },
      "ramp");
  const Vector3d axis = junction("shaft_foot").at_m;
  check(
      [&]() -> Vector3d {
        return axis +
               Vector3d(8.0 * unit(rng) - 4.0, 8.0 * unit(rng) - 4.0, 40.0 * unit(rng) - 1.0);
      },
      "shaft");
}

// floorHeightAt answers the lowest free cell of a column; the vehicle model takes it for the floor
// under it wherever it flies. That is right only if no free volume lies above another. Checked on
// the shapes with smooth walls (rough walls leave overhangs near every wall, metres high on the
// shaft's): in every column (one per metre each way, 0.25 m steps up) the free points form one
// span.
TEST(DeepMine, NoFreeVolumeLiesAboveAnother) {
  const MineWorld& w = deepMine();
  const Vector3d lo = w.minCorner(), hi = w.maxCorner();
  std::vector<const MineShape*> here;
  int columns_with_floor = 0;
  for (double x = lo.x() + 0.5; x < hi.x(); x += 1.0) {
    for (double y = lo.y() + 0.5; y < hi.y(); y += 1.0) {
      here.clear();
      for (const MineShape& s : w.shapes()) {
        if (x >= s.aabb_min.x() && x <= s.aabb_max.x() && y >= s.aabb_min.y() &&
            y <= s.aabb_max.y())
          here.push_back(&s);
      }
      if (here.empty()) continue;
      int spans = 0;
      bool was_free = false;
      for (double z = lo.z() + 0.125; z < hi.z(); z += 0.25) {
        const bool free = unionSignedDistance(here, {x, y, z}, false) > 0.0;
        spans += free && !was_free;
        was_free = free;
      }
      ASSERT_LE(spans, 1) << "two free volumes above (" << x << ", " << y << ")";
      columns_with_floor += spans;
    }
  }
  EXPECT_GT(columns_with_floor, 7000);
}

}  // namespace
}  // namespace hero::sim
