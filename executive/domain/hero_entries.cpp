#include "executive/domain/hero_entries.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "executive/domain/outside_inputs.hpp"

namespace hero::bt::domain {

namespace {

constexpr std::array<std::string_view, kQualityFieldCount> kQualityKeys{
    "quality_p", "quality_gpz", "quality_vxy", "quality_vz", "quality_att"};
constexpr std::array<std::string_view, mobility::kMobilityServiceCount> kServiceKeys{
    "service_global", "service_local", "service_zhold", "service_attitude",
    "service_open_loop_land"};
constexpr std::array<std::string_view, mobility::kMobilityServiceCount> kServiceSinceKeys{
    "service_global_since_us", "service_local_since_us", "service_zhold_since_us",
    "service_attitude_since_us", "service_open_loop_land_since_us"};

}  // namespace

bool isGood(const estimation::QualityVector& q, QualityField f) {
  switch (f) {
    case QualityField::P:
      return q.p;
    case QualityField::Gpz:
      return q.gpz;
    case QualityField::Vxy:
      return q.vxy;
    case QualityField::Vz:
      return q.vz;
    case QualityField::Att:
      return q.att;
  }
  return false;
}

std::string_view qualityKey(QualityField f) {
  return kQualityKeys[static_cast<std::size_t>(f)];
}

std::string_view serviceKey(mobility::MobilityService s) {
  return kServiceKeys[static_cast<std::size_t>(s)];
}

void declareRootEntry(LoadOptions& options, std::string_view key, ValueType type,
                      std::string_view writer) {
  const auto [it, inserted] = options.root_entries.emplace(std::string(key), type);
  if (!inserted && it->second != type) {
    throw std::invalid_argument("root entry '" + it->first + "' is declared as " +
                                toString(it->second) + ", but " + std::string(writer) +
                                " writes it as " + toString(type));
  }
}

std::string_view serviceSinceKey(mobility::MobilityService s) {
  return kServiceSinceKeys[static_cast<std::size_t>(s)];
}

void declareHeroEntries(LoadOptions& options) {
  for (std::string_view key : kQualityKeys) declareRootEntry(options, key, ValueType::Bool, "HeRO");
  for (std::string_view key : kServiceKeys) declareRootEntry(options, key, ValueType::Bool, "HeRO");
  for (std::string_view key : kServiceSinceKeys)
    declareRootEntry(options, key, ValueType::Int, "HeRO");
  declareRootEntry(options, kBestServiceKey, ValueType::Int, "HeRO");
  declareRootEntry(options, kHeroValidKey, ValueType::Bool, "HeRO");
  declareRootEntry(options, kHeroStampKey, ValueType::Int, "HeRO");
  declareRootEntry(options, kSelectedStreamKey, ValueType::Int, "HeRO");
  // What comes from outside the stack (outside_inputs.hpp).
  declareRootEntry(options, kBatteryFractionKey, ValueType::Double, "the executive");
  declareRootEntry(options, kVehicleArmedKey, ValueType::Bool, "the executive");
  declareRootEntry(options, kOperatorCommandKey, ValueType::Int, "the executive");
  declareRootEntry(options, kOperatorCommandUsKey, ValueType::Int, "the executive");
}

Entry* heroEntry(Blackboard& bb, std::string_view key, ValueType type) {
  Blackboard* root = &bb;
  while (root->parent() != nullptr) root = root->parent();
  return root->declare(key, type);
}

}  // namespace hero::bt::domain
