// Geometry queries on the shipped worlds: free space, ray ranges against the analytic tunnel, and
// a free path along every branch.
#include "sim/world/mine_world.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace hero::sim {
namespace {

const MineWorld& world(const std::string& name) {
  static const MineWorld tunnel =
      MineWorld::load(std::string(HERO_WORLDS_DIR) + "/test_tunnel.yaml");
  static const MineWorld entrance =
      MineWorld::load(std::string(HERO_WORLDS_DIR) + "/mine_entrance.yaml");
  return name == "test_tunnel" ? tunnel : entrance;
}

using Eigen::Vector3d;

// test_tunnel: 4 m wide, 3 m high, floor at z = 0, axis along x for 30 m then 15 m at 30 degrees.
TEST(MineWorldGeometry, TestTunnelIsFreeInsideAndRockOutside) {
  const MineWorld& w = world("test_tunnel");
  EXPECT_TRUE(w.isFree({10.0, 0.0, 1.5}));
  EXPECT_TRUE(w.isFree({10.0, 1.9, 0.05}));
  EXPECT_TRUE(w.isFree({10.0, -1.9, 2.95}));
  EXPECT_FALSE(w.isFree({10.0, 2.1, 1.5}));
  EXPECT_FALSE(w.isFree({10.0, 0.0, 3.1}));
  EXPECT_FALSE(w.isFree({10.0, 0.0, -0.1}));
  EXPECT_FALSE(w.isFree({-0.2, 0.0, 1.5}));   // closed start
  EXPECT_TRUE(w.isFree({36.0, 3.4, 1.5}));    // after the bend, on its axis
  EXPECT_FALSE(w.isFree({36.0, -1.0, 1.5}));  // rock outside the bend
  EXPECT_FALSE(w.isFree({1e4, 0.0, 0.0}));    // off the grid
  EXPECT_GT(w.signedDistance({10.0, 0.0, 1.5}), 1.4);
  EXPECT_NEAR(w.signedDistance({10.0, 1.0, 1.5}), 1.0, 1e-9);
  EXPECT_LT(w.signedDistance({10.0, 3.0, 1.5}), -0.9);
}

TEST(MineWorldGeometry, TestTunnelRaysHitTheAnalyticWalls) {
  const MineWorld& w = world("test_tunnel");
  const double tol = w.grid().resolution();
  for (double x : {5.0, 12.34, 25.0}) {
    for (double z : {0.5, 1.5, 2.2}) {
      const Vector3d o(x, 0.0, z);
      EXPECT_NEAR(*w.castRay(o, Vector3d::UnitY(), 50.0), 2.0, tol) << x << " " << z;
      EXPECT_NEAR(*w.castRay(o, -Vector3d::UnitY(), 50.0), 2.0, tol);
      EXPECT_NEAR(*w.castRay(o, Vector3d::UnitZ(), 50.0), 3.0 - z, tol);
      EXPECT_NEAR(*w.castRay(o, -Vector3d::UnitZ(), 50.0), z, tol);
      EXPECT_NEAR(*w.castRay(o, -Vector3d::UnitX(), 50.0), x, tol);  // the closed start
    }
  }
  // Oblique rays in the cross-section: the wall or the ceiling, whichever comes first.
  const Vector3d o(8.0, 0.3, 1.2);
  for (int i = 0; i < 72; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 72.0;
    const Vector3d d(0.0, std::cos(a), std::sin(a));
    double expected = std::numeric_limits<double>::infinity();
    if (d.y() > 1e-9) expected = std::min(expected, (2.0 - o.y()) / d.y());
    if (d.y() < -1e-9) expected = std::min(expected, (-2.0 - o.y()) / d.y());
    if (d.z() > 1e-9) expected = std::min(expected, (3.0 - o.z()) / d.z());
    if (d.z() < -1e-9) expected = std::min(expected, -o.z() / d.z());
    const auto range = w.castRay(o, d, 50.0);
    ASSERT_TRUE(range.has_value()) << i;
    // Error along the ray: half a cell across the wall, stretched by grazing incidence.
    EXPECT_NEAR(*range, expected, 1.5 * tol) << "ray " << i;
  }
  // Along the axis the ray reaches the wall of the bend; short of it, nothing within range.
  EXPECT_FALSE(w.castRay({1.0, 0.0, 1.5}, Vector3d::UnitX(), 20.0).has_value());
  const auto far = w.castRay({1.0, 0.0, 1.5}, Vector3d::UnitX(), 100.0);
  ASSERT_TRUE(far.has_value());
  // The axis ray (y = 0) leaves the first stretch and meets the right wall of the turned one,
  // 2 m from its axis, at x = 30 + 2 / sin(30 deg).
  EXPECT_NEAR(*far, 30.0 + 2.0 / std::sin(std::numbers::pi / 6.0) - 1.0, 2.0 * tol);
  EXPECT_DOUBLE_EQ(*w.castRay({10.0, 5.0, 1.5}, Vector3d::UnitY(), 10.0), 0.0);  // from rock
}

TEST(MineWorldGeometry, ShippedWorldsHaveTheirExtents) {
  const MineWorld& t = world("test_tunnel");
  EXPECT_LT(t.minCorner().x(), -2.0);
  EXPECT_GT(t.maxCorner().x(), 45.0);
  EXPECT_LT(t.maxCorner().x(), 50.0);
  const MineWorld& m = world("mine_entrance");
  EXPECT_LE(m.minCorner().x(), -40.0);
  EXPECT_GT(m.maxCorner().x(), 342.0);
  EXPECT_LT(m.minCorner().y(), -120.0);
  EXPECT_GT(m.maxCorner().y(), 162.0);
  EXPECT_EQ(m.description().segments.size(), 3u);
  EXPECT_EQ(m.description().chambers.size(), 2u);
  std::printf("mine_entrance grid: %.0f x %.0f x %.0f m, %zu mixed bricks, %.1f MB\n",
              (m.maxCorner() - m.minCorner()).x(), (m.maxCorner() - m.minCorner()).y(),
              (m.maxCorner() - m.minCorner()).z(), m.grid().mixedBrickCount(),
              m.grid().memoryBytes() / 1e6);
}

TEST(MineWorldGeometry, MineEntranceFeatures) {
  const MineWorld& m = world("mine_entrance");
  EXPECT_TRUE(m.isFree({-20.0, 0.0, 5.0}));    // outside, in front of the portal
  EXPECT_FALSE(m.isFree({-20.0, 0.0, -0.5}));  // the ground outside
  EXPECT_FALSE(m.isFree({-1.0, 20.0, -0.5}));
  EXPECT_FALSE(m.isFree({10.0, 20.0, 2.0}));      // the hillside beside the adit
  EXPECT_TRUE(m.isFree({330.0, 152.0, -4.0}));    // hall
  EXPECT_TRUE(m.isFree({180.0, 9.0, -2.0}));      // alcove, beside the adit
  EXPECT_TRUE(m.isFree({250.0, 0.0, -4.0}));      // junction
  EXPECT_FALSE(m.isFree({331.0, -122.0, -2.5}));  // past the dead end
  // Upward from outside, the sky: no return; into the portal the far end of the adit.
  EXPECT_FALSE(m.castRay({-20.0, 0.0, 2.0}, Vector3d::UnitZ(), 100.0).has_value());
  EXPECT_FALSE(m.castRay({-20.0, 0.0, 2.0}, -Vector3d::UnitX(), 100.0).has_value());
  EXPECT_NEAR(*m.castRay({-20.0, 0.0, 2.0}, -Vector3d::UnitZ(), 100.0), 2.0, 0.1);
  // Rough walls: the side ranges in the adit vary around the half width, within the amplitude.
  double lo = 1e9, hi = 0.0;
  for (double x = 20.0; x < 100.0; x += 0.5) {
    const double floor_z = -3.0 * x / 120.0;
    const double r = *m.castRay({x, 5.0 * x / 120.0, floor_z + 2.0}, Vector3d::UnitY(), 20.0);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GT(lo, 2.25 - 0.15 - 0.3);
  EXPECT_LT(hi, 2.5 + 0.15 + 0.3);
  EXPECT_GT(hi - lo, 0.1);  // the walls are not flat
}

// Samples every segment's centre line at mid height: each point free, each step clear of walls.
TEST(MineWorldGeometry, EveryBranchHasAFreeCentreLine) {
  for (const char* name : {"test_tunnel", "mine_entrance"}) {
    const MineWorld& w = world(name);
    for (const SegmentSpec& s : w.description().segments) {
      for (std::size_t k = 0; k + 1 < s.points_m.size(); ++k) {
        const Vector3d a = s.points_m[k] + Vector3d(0, 0, 0.5 * s.height_m[k]);
        const Vector3d b = s.points_m[k + 1] + Vector3d(0, 0, 0.5 * s.height_m[k + 1]);
        const double length = (b - a).norm();
        const Vector3d dir = (b - a) / length;
        for (double t = 0.0; t < length; t += 0.5) {
          ASSERT_TRUE(w.isFree(a + t * dir)) << name << " " << s.name << " at " << t;
        }
        EXPECT_FALSE(w.castRay(a, dir, length).has_value()) << name << " " << s.name;
      }
    }
  }
}

TEST(MineWorldGeometry, InvalidRaysHaveNoReturn) {
  const MineWorld& w = world("test_tunnel");
  const Vector3d o(10.0, 0.0, 1.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(w.castRay({nan, 0.0, 1.5}, Vector3d::UnitY(), 10.0).has_value());
  EXPECT_FALSE(w.castRay(o, Vector3d(nan, 0.0, 0.0), 10.0).has_value());
  EXPECT_FALSE(w.castRay(o, Vector3d::Zero(), 10.0).has_value());
  EXPECT_FALSE(w.castRay(o, 2.0 * Vector3d::UnitY(), 10.0).has_value());
  EXPECT_FALSE(w.castRay(o, Vector3d::UnitY(), nan).has_value());
  EXPECT_FALSE(w.castRay(o, Vector3d::UnitY(), 0.0).has_value());
  EXPECT_FALSE(w.castRay({1e300, 0.0, 0.0}, -Vector3d::UnitX(), 1e301).has_value());
  EXPECT_FALSE(w.isFree({nan, 0.0, 1.5}));
  // From outside the grid a ray still finds the mine's outer rock.
  const auto from_far = w.castRay({10.0, 0.0, 100.0}, -Vector3d::UnitZ(), 200.0);
  ASSERT_TRUE(from_far.has_value());
  EXPECT_LT(*from_far, 100.0 - 3.0);
}

// Rough walls depend on the seed alone: the same seed rebuilds the same walls, another differs.
TEST(MineWorldGeometry, RoughWallsFollowTheSeed) {
  const std::string yaml =
      "name: rough\nseed: SEED\nsegments:\n  - name: a\n"
      "    points: [[0, 0, 0], [12, 0, 0]]\n    width_m: 3\n    height_m: 3\n"
      "    roughness: {amplitude_m: 0.3, wavelength_m: 1.5}\n";
  const auto ranges = [&](const std::string& seed) {
    std::string text = yaml;
    text.replace(text.find("SEED"), 4, seed);
    const MineWorld w(parseMineDescription(text, "rough.yaml"));
    std::vector<double> out;
    for (double x = 1.0; x < 11.0; x += 0.25)
      out.push_back(*w.castRay({x, 0.0, 1.5}, Vector3d::UnitY(), 5.0));
    return out;
  };
  const std::vector<double> a = ranges("7"), b = ranges("7"), c = ranges("8");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (double r : a) {
    EXPECT_GT(r, 1.5 - 0.3 - 0.1);
    EXPECT_LT(r, 1.5 + 0.3 + 0.1);
  }
}

// test_tunnel's floor is z = 0 everywhere inside (the first stretch and, past the bend, the turned
// one); outside the tunnel's footprint and off the grid there is no floor.
TEST(MineWorldGeometry, FloorHeightFollowsTheAnalyticFloor) {
  const MineWorld& w = world("test_tunnel");
  const double cell = w.grid().resolution();
  for (double x = 0.05; x < 30.0; x += 0.37) {
    for (double y = -1.95; y < 1.95; y += 0.29) {
      ASSERT_NEAR(w.floorHeightAt(x, y), 0.0, cell) << x << " " << y;
    }
  }
  const double c = std::cos(std::numbers::pi / 6.0), s = std::sin(std::numbers::pi / 6.0);
  for (double along = 1.0; along < 14.0; along += 0.5) {
    for (double across : {-1.8, 0.0, 1.8}) {
      const double x = 30.0 + c * along - s * across, y = s * along + c * across;
      ASSERT_NEAR(w.floorHeightAt(x, y), 0.0, cell) << x << " " << y;
    }
  }
  EXPECT_EQ(w.floorHeightAt(10.0, 2.3), -std::numeric_limits<double>::infinity());  // rock
  EXPECT_EQ(w.floorHeightAt(1e4, 0.0), -std::numeric_limits<double>::infinity());   // off grid
  EXPECT_EQ(w.floorHeightAt(std::numeric_limits<double>::quiet_NaN(), 0.0),
            -std::numeric_limits<double>::infinity());
  // It is the bottom of the lowest free cell, so the cell just above it is free and the one below
  // is rock.
  const double z = w.floorHeightAt(12.34, 0.5);
  EXPECT_TRUE(w.isFree({12.34, 0.5, z + 0.5 * cell}));
  EXPECT_FALSE(w.isFree({12.34, 0.5, z - 0.5 * cell}));
}

// mine_entrance: the adit floor declines linearly from the portal (0) to (120, 5, -3); the outside
// ground is at 0.
TEST(MineWorldGeometry, MineEntranceFloorFollowsTheAdit) {
  const MineWorld& m = world("mine_entrance");
  for (double x = 5.0; x < 115.0; x += 7.3) {
    const double y = 5.0 * x / 120.0;
    EXPECT_NEAR(m.floorHeightAt(x, y), -3.0 * x / 120.0, 0.1 + 1e-9) << x;
  }
  EXPECT_NEAR(m.floorHeightAt(-20.0, 10.0), 0.0, 0.1);
}

// The plain Amanatides-Woo walk over single cells, each tested with isFree at its centre: what
// castRay's skipping over free cubes must reproduce exactly.
std::optional<double> referenceCast(const MineWorld& w, const Vector3d& origin, const Vector3d& d,
                                    double max_range_m) {
  const double res = w.grid().resolution();
  const Vector3d o = (origin - w.minCorner()) / res;
  const Vector3d size = (w.maxCorner() - w.minCorner()) / res;
  int c[3], step[3];
  double next_t[3], delta_t[3];
  for (int a = 0; a < 3; ++a) {
    c[a] = static_cast<int>(std::floor(o[a]));
    step[a] = d[a] > 0.0 ? 1 : -1;
    delta_t[a] = d[a] == 0.0 ? std::numeric_limits<double>::infinity() : std::abs(1.0 / d[a]);
    next_t[a] = d[a] == 0.0 ? std::numeric_limits<double>::infinity()
                            : (c[a] + (d[a] > 0.0 ? 1 : 0) - o[a]) / d[a];
  }
  double t = 0.0;
  for (;;) {
    for (int a = 0; a < 3; ++a) {
      if (c[a] < 0 || c[a] >= std::lround(size[a])) return std::nullopt;
    }
    const Vector3d centre = w.minCorner() + res * Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
    if (!w.isFree(centre)) return t * res;
    int axis = next_t[0] < next_t[1] ? 0 : 1;
    if (next_t[2] < next_t[axis]) axis = 2;
    t = next_t[axis];
    if (t * res > max_range_m) return std::nullopt;
    c[axis] += step[axis];
    next_t[axis] += delta_t[axis];
  }
}

// castRay and castRays skip free space by chessboard distances; every range must still be the
// cell-exact one, from places all over both worlds, in random directions.
TEST(MineWorldGeometry, SkippingCastMatchesThePlainCellWalk) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  struct Place {
    const char* world;
    Vector3d origin;
  };
  const Place places[] = {
      {"test_tunnel", {8.0, 0.3, 1.2}},        {"test_tunnel", {36.0, 3.4, 2.9}},
      {"mine_entrance", {60.0, 2.5, 0.5}},     {"mine_entrance", {250.0, 0.0, -4.5}},
      {"mine_entrance", {330.0, 152.0, -4.0}}, {"mine_entrance", {-20.0, 0.0, 2.0}},
      {"mine_entrance", {180.0, 8.0, -2.0}}};
  for (const Place& place : places) {
    const MineWorld& w = world(place.world);
    std::vector<Vector3d> directions;
    for (int i = 0; i < 3000; ++i) {
      directions.push_back(Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
    }
    directions.push_back(Vector3d::UnitX());
    directions.push_back(-Vector3d::UnitZ());
    std::vector<float> batch(directions.size());
    w.castRays(place.origin, directions, 100.0, batch);
    for (std::size_t i = 0; i < directions.size(); ++i) {
      const std::optional<double> expected = referenceCast(w, place.origin, directions[i], 100.0);
      const std::optional<double> range = w.castRay(place.origin, directions[i], 100.0);
      ASSERT_EQ(range.has_value(), expected.has_value()) << place.world << " ray " << i;
      ASSERT_EQ(std::isnan(batch[i]), !expected.has_value()) << place.world << " ray " << i;
      if (!expected) continue;
      ASSERT_NEAR(*range, *expected, 1e-6) << place.world << " ray " << i;
      ASSERT_NEAR(batch[i], *expected, 1e-4) << place.world << " ray " << i;
    }
  }
}

// The plain cell walk again, but with castRay's arithmetic for the distance: a face at cell
// coordinate f is crossed at t = (f - o) / d computed as (f - o) * (1 / d) in cell units, never
// below the previous crossing. Whatever free boxes the skipping walk jumps through, it enters the
// first rock cell through the same face, so its range must equal this one bit for bit.
std::optional<double> exactCellWalk(const MineWorld& w, const Vector3d& origin, const Vector3d& d,
                                    double max_range_m) {
  const double res = w.grid().resolution();
  const double inv_res = 1.0 / res;
  double o[3], inv_d[3];
  int c[3], cells[3];
  double t = 0.0, t_end = max_range_m * inv_res;
  for (int a = 0; a < 3; ++a) {
    o[a] = (origin[a] - w.minCorner()[a]) * inv_res;
    cells[a] = static_cast<int>(std::lround((w.maxCorner()[a] - w.minCorner()[a]) * inv_res));
    c[a] = static_cast<int>(std::floor(o[a]));
    inv_d[a] = d[a] == 0.0 ? std::numeric_limits<double>::infinity() : 1.0 / d[a];
    if (d[a] != 0.0) t_end = std::min(t_end, ((d[a] >= 0.0 ? cells[a] : 0.0) - o[a]) * inv_d[a]);
  }
  for (;;) {
    for (int a = 0; a < 3; ++a) {
      if (c[a] < 0 || c[a] >= cells[a]) return std::nullopt;
    }
    const Vector3d centre = w.minCorner() + res * Vector3d(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
    if (!w.isFree(centre)) return t * res;
    double t_face[3];
    for (int a = 0; a < 3; ++a) t_face[a] = ((d[a] >= 0.0 ? c[a] + 1 : c[a]) - o[a]) * inv_d[a];
    int axis = t_face[1] < t_face[0] ? 1 : 0;
    axis = t_face[2] < t_face[axis] ? 2 : axis;
    t = std::max(t, t_face[axis]);
    if (t > t_end) return std::nullopt;
    c[axis] += d[axis] >= 0.0 ? 1 : -1;
  }
}

// Ranges are exact, not merely close: castRay and castRays (with the scan box and the free boxes
// stretched along an axis) return the cell walk's distance to the bit, for random rays from places
// all over both worlds and for the VLP-16 scan's beams in the adit.
TEST(MineWorldGeometry, CastEqualsTheCellWalkBitForBit) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  struct Place {
    const char* world;
    Vector3d origin;
  };
  const Place places[] = {
      {"test_tunnel", {8.0, 0.3, 1.2}},       {"test_tunnel", {36.0, 3.4, 2.9}},
      {"test_tunnel", {2.0, -1.5, 0.2}},      {"mine_entrance", {60.0, 2.5, 0.5}},
      {"mine_entrance", {250.0, 0.0, -4.5}},  {"mine_entrance", {330.0, 152.0, -4.0}},
      {"mine_entrance", {-20.0, 0.0, 2.0}},   {"mine_entrance", {180.0, 8.0, -2.0}},
      {"mine_entrance", {120.0, 5.0, -1.0}},  {"mine_entrance", {20.0, 0.8, 1.0}},
      {"mine_entrance", {285.0, 42.0, -4.5}}, {"mine_entrance", {280.0, -30.0, -4.5}}};
  int compared = 0;
  for (const Place& base : places) {
    const MineWorld& w = world(base.world);
    for (int shift = 0; shift < 2; ++shift) {
      const Vector3d origin =
          base.origin +
          (shift == 0 ? Vector3d::Zero() : Vector3d(jitter(rng), jitter(rng), 0.3 * jitter(rng)));
      ASSERT_TRUE(w.isFree(origin)) << base.world << " " << origin.transpose();
      std::vector<Vector3d> directions;
      for (int i = 0; i < 2000; ++i) {
        directions.push_back(Vector3d(normal(rng), normal(rng), normal(rng)).normalized());
      }
      // Beams along the tunnel at LiDAR elevations: the long grazing rays the stretch is for.
      for (int i = 0; i < 1000; ++i) {
        const double azimuth = 0.6 * jitter(rng) + (i % 2 == 0 ? 0.0 : std::numbers::pi);
        const double elevation = 0.5 * jitter(rng);
        directions.push_back(Vector3d(std::cos(elevation) * std::cos(azimuth),
                                      std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation)));
      }
      for (int a = 0; a < 3; ++a) {
        directions.push_back(Vector3d::Unit(a));
        directions.push_back(-Vector3d::Unit(a));
      }
      std::vector<float> batch(directions.size());
      w.castRays(origin, directions, 100.0, batch);
      for (std::size_t i = 0; i < directions.size(); ++i) {
        const std::optional<double> expected = exactCellWalk(w, origin, directions[i], 100.0);
        const std::optional<double> range = w.castRay(origin, directions[i], 100.0);
        ASSERT_EQ(range.has_value(), expected.has_value()) << base.world << " ray " << i;
        ASSERT_EQ(std::isnan(batch[i]), !expected.has_value()) << base.world << " ray " << i;
        if (!expected) continue;
        ASSERT_EQ(*range, *expected) << base.world << " ray " << i;
        ASSERT_EQ(batch[i], static_cast<float>(*expected)) << base.world << " ray " << i;
        ++compared;
      }
    }
  }
  // The adit scan's own beams (the BM_LidarScan pose: 0.1 m above (60, 2.5, 0.4), yaw 0.04).
  const MineWorld& w = world("mine_entrance");
  const Vector3d origin(60.0, 2.5, 0.5);
  std::vector<Vector3d> beams;
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * std::numbers::pi / 180.0;
    for (int column = 0; column < 1800; ++column) {
      const double az = 0.04 + 2.0 * std::numbers::pi * column / 1800.0;
      beams.push_back(
          Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)));
    }
  }
  std::vector<float> scan(beams.size());
  w.castRays(origin, beams, 100.0, scan);
  for (std::size_t i = 0; i < beams.size(); ++i) {
    const std::optional<double> expected = exactCellWalk(w, origin, beams[i], 100.0);
    ASSERT_EQ(std::isnan(scan[i]), !expected.has_value()) << "beam " << i;
    if (expected) {
      ASSERT_EQ(scan[i], static_cast<float>(*expected)) << "beam " << i;
    }
    compared += expected.has_value();
  }
  EXPECT_GT(compared, 90000);
}

// The free box a scan's rays start in (castRays leaves it in one step): it holds the origin's
// cell and every one of its cells is free, checked cell by cell.
TEST(MineWorldGeometry, ScanStartBoxIsFree) {
  struct Place {
    const char* world;
    Vector3d origin;
  };
  const Place places[] = {
      {"test_tunnel", {8.0, 0.3, 1.2}},        {"test_tunnel", {36.0, 3.4, 2.9}},
      {"mine_entrance", {60.0, 2.5, 0.5}},     {"mine_entrance", {250.0, 0.0, -4.5}},
      {"mine_entrance", {330.0, 152.0, -4.0}}, {"mine_entrance", {-20.0, 0.0, 2.0}}};
  for (const Place& place : places) {
    const OccupancyGrid& g = world(place.world).grid();
    const OccupancyGrid::ScanStart start = g.scanStart(place.origin);
    ASSERT_TRUE(start.in_grid && start.free) << place.world;
    int extent[3];
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(start.lo[a], start.cell[a]);
      EXPECT_GT(start.hi[a], start.cell[a]);
      extent[a] = start.hi[a] - start.lo[a];
    }
    std::printf("%s scan box at (%.1f %.1f %.1f): %d x %d x %d cells\n", place.world,
                place.origin.x(), place.origin.y(), place.origin.z(), extent[0], extent[1],
                extent[2]);
    int rock = 0;
    for (int z = start.lo[2]; z < start.hi[2]; ++z) {
      for (int y = start.lo[1]; y < start.hi[1]; ++y) {
        for (int x = start.lo[0]; x < start.hi[0]; ++x) {
          const Vector3d centre =
              g.minCorner() + g.resolution() * Vector3d(x + 0.5, y + 0.5, z + 0.5);
          rock += !g.isFree(centre);
        }
      }
    }
    EXPECT_EQ(rock, 0) << place.world;
  }
  EXPECT_FALSE(world("mine_entrance").grid().scanStart({60.0, 2.5, -30.0}).free);
}

// Not a benchmark (bench/ will hold that): prints one VLP-16-like scan's cost for the docs.
TEST(MineWorldGeometry, PrintsScanTiming) {
  const MineWorld& m = world("mine_entrance");
  const Vector3d origin(60.0, 2.5, 0.5);
  int hits = 0;
  const auto start = std::chrono::steady_clock::now();
  constexpr int kScans = 5;
  for (int scan = 0; scan < kScans; ++scan) {
    for (int ring = 0; ring < 16; ++ring) {
      const double el = (-15.0 + 2.0 * ring) * std::numbers::pi / 180.0;
      for (int az = 0; az < 1800; ++az) {
        const double a = 2.0 * std::numbers::pi * az / 1800.0;
        const Vector3d d(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
        hits += m.castRay(origin, d, 100.0).has_value();
      }
    }
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      kScans;
  std::printf("16 x 1800 scan in mine_entrance: %.2f ms (%.0f ns/ray), %d returns\n", ms,
              ms * 1e6 / 28800.0, hits / kScans);
  EXPECT_GT(hits, 0);
}

}  // namespace
}  // namespace hero::sim
