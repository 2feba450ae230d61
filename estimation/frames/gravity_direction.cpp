#include "estimation/frames/gravity_direction.hpp"

#include <cmath>

namespace hero::estimation {
namespace {

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

void finish(GravityEstimate& g, const Eigen::Vector3d& first, const Eigen::Vector3d& second,
            const Eigen::Vector3d& whole) {
  g.valid = whole.norm() > 0.0 && first.norm() > 0.0 && second.norm() > 0.0;
  if (!g.valid) return;
  g.up_world = whole.normalized();
  g.halves_angle_rad = angleBetween(first, second);
  g.tilt_rad = angleBetween(g.up_world, Eigen::Vector3d::UnitZ());
  g.q_level = Eigen::Quaterniond::FromTwoVectors(g.up_world, Eigen::Vector3d::UnitZ());
}

// Mean velocity over [t - span/2, t + span/2] from the history's positions.
bool meanVelocity(const PoseHistory& h, TimeUs t, TimeUs span_us, Eigen::Vector3d& v) {
  const auto a = h.at(t - span_us / 2);
  const auto b = h.at(t + span_us / 2);
  if (!a || !b) return false;
  v = (b->pose.p - a->pose.p) / toSeconds(b->pose.stamp_us - a->pose.stamp_us);
  return true;
}

}  // namespace

GravityEstimate gravityFromImu(const PoseHistory& stream, const ImuTrace& imu, TimeUs t0, TimeUs t1,
                               double velocity_span_s) {
  GravityEstimate g;
  const TimeUs span_us = fromSeconds(velocity_span_s);
  // Integrate between the centres of the end spans, where the mean velocities apply.
  const TimeUs a = t0 + span_us / 2;
  const TimeUs c = t1 - span_us / 2;
  const TimeUs m = (a + c) / 2;
  if (c - a <= span_us || !stream.covers(t0) || !stream.covers(t1)) return g;
  Eigen::Vector3d va, vm, vc;
  if (!meanVelocity(stream, a, span_us, va) || !meanVelocity(stream, m, span_us, vm) ||
      !meanVelocity(stream, c, span_us, vc)) {
    return g;
  }
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero();
  double t_first = 0.0, t_second = 0.0;
  std::size_t k = imu.firstAtOrAfter(a);
  if (k == 0 || k >= imu.size()) return g;
  for (; k < imu.size() && imu[k].stamp_us <= c; ++k) {
    const ImuTraceEntry& e = imu[k];
    const double dt = toSeconds(e.stamp_us - imu[k - 1].stamp_us);
    if (dt <= 0.0 || dt > 0.1) continue;
    const auto pose = stream.at(e.stamp_us);
    if (!pose) continue;
    const Eigen::Vector3d f_world = pose->pose.q * e.accel_m_s2 * dt;
    if (e.stamp_us <= m) {
      s1 += f_world;
      t_first += dt;
    } else {
      s2 += f_world;
      t_second += dt;
    }
  }
  if (t_first <= 0.0 || t_second <= 0.0) return g;
  const Eigen::Vector3d up1 = (s1 - (vm - va)) / t_first;
  const Eigen::Vector3d up2 = (s2 - (vc - vm)) / t_second;
  const Eigen::Vector3d up = (s1 + s2 - (vc - va)) / (t_first + t_second);
  finish(g, up1, up2, up);
  g.magnitude_m_s2 = up.norm();
  return g;
}

GravityEstimate gravityFromPeers(const PoseHistory& stream,
                                 std::span<const PoseHistory* const> voters, TimeUs t0, TimeUs t1,
                                 TimeUs step_us) {
  GravityEstimate g;
  if (step_us <= 0 || t1 <= t0) return g;
  const TimeUs m = (t0 + t1) / 2;
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), second = Eigen::Vector3d::Zero();
  for (TimeUs t = t0; t <= t1; t += step_us) {
    const auto own = stream.at(t);
    if (!own) continue;
    Eigen::Vector3d up_body = Eigen::Vector3d::Zero();
    for (const PoseHistory* v : voters) {
      if (v == nullptr) continue;
      if (const auto e = v->at(t)) up_body += e->pose.q.conjugate() * Eigen::Vector3d::UnitZ();
    }
    if (up_body.norm() == 0.0) continue;
    const Eigen::Vector3d w = own->pose.q * up_body.normalized();
    (t <= m ? first : second) += w;
  }
  finish(g, first, second, first + second);
  return g;
}

}  // namespace hero::estimation
