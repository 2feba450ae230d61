#include "executive/domain/hero_blackboard_writer.hpp"

#include <cstdint>

#include "mobility_services/service_requirements.hpp"

namespace hero::bt::domain {

namespace {

void setBool(Entry& e, bool v) {
  e.value.type = ValueType::Bool;
  e.value.b = v;
  e.has_value = true;
  ++e.sequence;
}

void setInt(Entry& e, std::int64_t v) {
  e.value.type = ValueType::Int;
  e.value.i = v;
  e.has_value = true;
  ++e.sequence;
}

}  // namespace

HeroBlackboardWriter::HeroBlackboardWriter(Blackboard& bb) {
  for (std::size_t i = 0; i < quality_.size(); ++i) {
    quality_[i] = heroEntry(bb, qualityKey(static_cast<QualityField>(i)), ValueType::Bool);
  }
  for (std::size_t i = 0; i < service_.size(); ++i) {
    const auto service = static_cast<mobility::MobilityService>(i);
    service_[i] = heroEntry(bb, serviceKey(service), ValueType::Bool);
    since_[i] = heroEntry(bb, serviceSinceKey(service), ValueType::Int);
  }
  best_service_ = heroEntry(bb, kBestServiceKey, ValueType::Int);
  valid_ = heroEntry(bb, kHeroValidKey, ValueType::Bool);
  stamp_us_ = heroEntry(bb, kHeroStampKey, ValueType::Int);
  selected_stream_ = heroEntry(bb, kSelectedStreamKey, ValueType::Int);
}

void HeroBlackboardWriter::write(const estimation::QualityVector& quality, TimeUs now_us) {
  for (std::size_t i = 0; i < quality_.size(); ++i) {
    setBool(*quality_[i], isGood(quality, static_cast<QualityField>(i)));
  }
  const mobility::ServiceAvailability available = mobility::availableServices(quality);
  for (std::size_t i = 0; i < service_.size(); ++i) {
    const bool now_available = available.isAvailable(static_cast<mobility::MobilityService>(i));
    Entry& e = *service_[i];
    if (!e.has_value || e.value.b != now_available || !since_[i]->has_value) {
      setInt(*since_[i], now_us);
    }
    setBool(e, now_available);
  }
  setInt(*best_service_, static_cast<std::int64_t>(available.best));
}

void HeroBlackboardWriter::write(const estimation::HeroState& state, TimeUs now_us) {
  write(state.quality, now_us);
  setBool(*valid_, state.valid);
  setInt(*stamp_us_, state.stamp_us);
  setInt(*selected_stream_, state.selected);
}

}  // namespace hero::bt::domain
