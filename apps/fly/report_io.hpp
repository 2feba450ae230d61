#pragma once
// What the run folders of hero fly and hero explore write with: files that fail loudly, and the
// JSON shapes both summaries share. Only the report writers include this (it pulls nlohmann/json).
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "sim/vehicle/quadrotor.hpp"

namespace hero::fly {

// A file for writing; std::runtime_error naming it when it cannot be opened.
inline std::ofstream openForWriting(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  return out;
}

// A number, or null when it is not finite (JSON has no NaN).
inline nlohmann::json jsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

inline nlohmann::json jsonVector(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

// A crash as the summaries report it (world frame), null without one.
inline nlohmann::json crashJson(const std::optional<sim::Crash>& crash) {
  if (!crash) return nullptr;
  return {{"t_s", static_cast<double>(crash->stamp_us) * 1e-6},
          {"p_world", jsonVector(crash->p_world)},
          {"contact_world", jsonVector(crash->contact_world)},
          {"speed_m_s", crash->v_world.norm()}};
}

}  // namespace hero::fly
