#include "apps/campaign/fault_draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/splitmix.hpp"

namespace hero::campaign {
namespace {

// Uniform in [r.lo, r.hi], rounded to `step` and kept in the range. One draw is used whether the
// range is fixed or not, so the layout of the sequence does not depend on the values.
double draw(std::uint64_t& state, const Range& r, double step) {
  const double u = sim::splitmixUnit(state);
  if (r.hi <= r.lo) return r.lo;
  const double v = std::round((r.lo + u * (r.hi - r.lo)) / step) * step;
  return std::clamp(v, r.lo, r.hi);
}

double roundTo(double v, double step) {
  return std::round(v / step) * step;
}

template <typename T>
const T& pick(std::uint64_t& state, const std::vector<T>& from) {
  const double u = sim::splitmixUnit(state);
  const std::size_t i =
      std::min(from.size() - 1, static_cast<std::size_t>(u * static_cast<double>(from.size())));
  return from[i];
}

struct Piece {
  const DriftPolyline* drift;
  std::size_t edge;     // points_m[edge] -> points_m[edge + 1]
  double from_m, to_m;  // along this edge, from its first point
};

// The parts of the chosen segments between along_m.lo and along_m.hi from each first point.
std::vector<Piece> drawablePieces(const Where& w, const std::vector<DriftPolyline>& drifts,
                                  const std::string& where_label) {
  std::vector<Piece> pieces;
  for (const std::string& name : w.segments) {
    const bool known = std::any_of(drifts.begin(), drifts.end(),
                                   [&](const DriftPolyline& d) { return d.name == name; });
    if (!known) throw CampaignError(where_label + ": the world has no segment '" + name + "'");
  }
  for (const DriftPolyline& d : drifts) {
    if (!w.segments.empty() &&
        std::find(w.segments.begin(), w.segments.end(), d.name) == w.segments.end()) {
      continue;
    }
    double s0 = 0.0;  // along the polyline at the edge's first point
    for (std::size_t e = 0; e + 1 < d.points_m.size(); ++e) {
      const double len = (d.points_m[e + 1] - d.points_m[e]).norm();
      const double a = std::max(w.along_m.lo, s0), b = std::min(w.along_m.hi, s0 + len);
      if (b > a) pieces.push_back({&d, e, a - s0, b - s0});
      s0 += len;
    }
  }
  if (pieces.empty()) {
    throw CampaignError(where_label + ": no drift length between along_m " +
                        std::to_string(w.along_m.lo) + " and " + std::to_string(w.along_m.hi) +
                        " m");
  }
  return pieces;
}

Eigen::Vector3d drawOnDrifts(std::uint64_t& state, const Where& w,
                             const std::vector<DriftPolyline>& drifts, const std::string& label) {
  const std::vector<Piece> pieces = drawablePieces(w, drifts, label);
  double total = 0.0;
  for (const Piece& p : pieces) total += p.to_m - p.from_m;
  double at = sim::splitmixUnit(state) * total;
  for (const Piece& p : pieces) {
    const double len = p.to_m - p.from_m;
    if (at <= len || &p == &pieces.back()) {
      const Eigen::Vector3d& a = p.drift->points_m[p.edge];
      const Eigen::Vector3d& b = p.drift->points_m[p.edge + 1];
      const double s = std::min(p.from_m + at, p.to_m);
      Eigen::Vector3d c = a + (b - a) * (s / (b - a).norm());
      c.z() += w.height_m;
      return c;
    }
    at -= len;
  }
  return Eigen::Vector3d::Zero();  // not reached: the last piece takes the rest
}

}  // namespace

std::vector<DrawnFault> drawFaults(const CampaignSpec& campaign,
                                   const std::vector<DriftPolyline>& drifts,
                                   std::uint64_t run_seed) {
  std::vector<DrawnFault> out;
  const std::uint64_t base = sim::splitmixHash(sim::splitmixHash(campaign.seed) ^ run_seed);
  for (std::size_t i = 0; i < campaign.faults.size(); ++i) {
    const FaultDistribution& d = campaign.faults[i];
    std::uint64_t state = sim::splitmixHash(base ^ (i + 1));
    if (sim::splitmixUnit(state) >= d.probability) continue;
    DrawnFault f;
    f.kind = d.kind;
    f.distribution = i;
    f.name = std::string("campaign_") + faultKindName(d.kind) + "_" + std::to_string(i);
    f.start_s = draw(state, d.start_s, 0.1);
    f.duration_s = draw(state, d.duration_s, 0.1);
    if (isRegional(d.kind) && d.where.type != Where::Type::MineWide) {
      f.mine_wide = false;
      if (d.where.type == Where::Type::Box) {
        for (int k = 0; k < 3; ++k) {
          f.center_m[k] = draw(state, {d.where.box_min[k], d.where.box_max[k]}, 0.1);
        }
      } else {
        const std::string label = campaign.source + ":" + std::to_string(d.line) + ": faults[" +
                                  std::to_string(i) + "].where.drifts";
        f.center_m = drawOnDrifts(state, d.where, drifts, label);
        for (int k = 0; k < 3; ++k) f.center_m[k] = roundTo(f.center_m[k], 0.1);
      }
      f.radius_m = draw(state, d.where.radius_m, 0.1);
      f.edge_m = draw(state, d.where.edge_m, 0.1);
    }
    switch (d.kind) {
      case FaultKind::DustCloud:
        f.rise_s = draw(state, d.rise_s, 0.1);
        f.settle_s = draw(state, d.settle_s, 0.1);
        f.peak_density = draw(state, d.peak_density, 0.01);
        break;
      case FaultKind::Darkness:
        f.scale = draw(state, d.light_scale, 0.01);
        break;
      case FaultKind::Featureless:
        f.scale = draw(state, d.texture_scale, 0.01);
        break;
      case FaultKind::SensorDropout:
        f.sensor = pick(state, d.sensors);
        f.scale = draw(state, d.rate_factor, 0.01);
        break;
      case FaultKind::StreamCrash:
        f.stream = pick(state, d.streams);
        break;
      case FaultKind::ImuOutage:
        f.sensor = "imu";
        f.imus = d.imus;
        break;
    }
    out.push_back(std::move(f));
  }
  return out;
}

double faultEndS(const DrawnFault& f) {
  if (f.kind == FaultKind::DustCloud) return f.start_s + f.rise_s + f.duration_s + f.settle_s;
  return f.start_s + f.duration_s;
}

bool insideFault(const DrawnFault& f, const Eigen::Vector3d& p_world) {
  return f.mine_wide || (p_world - f.center_m).norm() <= f.radius_m;
}

std::string describeFault(const DrawnFault& f) {
  char buf[160];
  std::string what;
  switch (f.kind) {
    case FaultKind::DustCloud:
      std::snprintf(buf, sizeof buf, " %.2f", f.peak_density);
      what = buf;
      break;
    case FaultKind::Darkness:
    case FaultKind::Featureless:
      std::snprintf(buf, sizeof buf, " x%.2f", f.scale);
      what = buf;
      break;
    case FaultKind::SensorDropout:
      std::snprintf(buf, sizeof buf, " %s x%.2f", f.sensor.c_str(), f.scale);
      what = buf;
      break;
    case FaultKind::StreamCrash:
      what = " " + f.stream;
      break;
    case FaultKind::ImuOutage:
      for (std::size_t i = 0; i < f.imus.size(); ++i) what += (i == 0 ? " " : "+") + f.imus[i];
      break;
  }
  std::string where;
  if (isRegional(f.kind)) {
    if (f.mine_wide) {
      where = " mine-wide";
    } else {
      std::snprintf(buf, sizeof buf, " r %.1f m at (%.1f, %.1f, %.1f)", f.radius_m, f.center_m.x(),
                    f.center_m.y(), f.center_m.z());
      where = buf;
    }
  }
  std::snprintf(buf, sizeof buf, " %.1f-%.1f s", f.start_s, faultEndS(f));
  return faultKindName(f.kind) + what + where + buf;
}

}  // namespace hero::campaign
