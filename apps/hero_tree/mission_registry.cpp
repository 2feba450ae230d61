#include "apps/hero_tree/mission_registry.hpp"

#include "executive/bt/xml/default_registry.hpp"
#include "executive/bt/xml/xml_sources.hpp"
#include "executive/domain/domain_nodes.hpp"
#include "executive/domain/hero_blackboard_writer.hpp"
#include "executive/domain/hero_entries.hpp"
#include "executive/domain/hero_enums.hpp"
#include "executive/domain/scripted_services.hpp"

namespace hero::tree_app {

namespace {

bt::domain::ScriptedServices& scriptedServices() {
  static bt::domain::ScriptedServices services;
  return services;
}

}  // namespace

bt::NodeRegistry missionRegistry() {
  bt::NodeRegistry r = bt::defaultRegistry();
  bt::domain::registerDomainNodes(r);
  bt::domain::registerServiceNodes(r, scriptedServices().services());
  return r;
}

bt::LoadOptions missionLoadOptions() {
  static const bt::script::EnumRegistry enums = [] {
    bt::script::EnumRegistry e;
    bt::domain::registerHeroEnums(e);
    return e;
  }();
  bt::LoadOptions o;
  o.enums = &enums;
  bt::domain::declareHeroEntries(o);
  bt::domain::ScriptedServices::declareEntries(o);
  return o;
}

bool addEntryOption(bt::LoadOptions& options, const std::string& key_colon_type) {
  const std::size_t colon = key_colon_type.find(':');
  if (colon == std::string::npos || colon == 0) return false;
  const std::string type = key_colon_type.substr(colon + 1);
  const auto t =
      type == "string" ? std::optional(bt::ValueType::String) : bt::valueTypeFromName(type);
  if (!t) return false;
  options.root_entries[key_colon_type.substr(0, colon)] = *t;
  return true;
}

void attachExecutive(bt::testing::TesterOptions& options) {
  options.after_load = [](bt::testing::TreeTester& t) {
    scriptedServices().bind(t.tree().rootBlackboard());
  };
  options.before_tick = [](bt::testing::TreeTester& t) {
    const auto good = [&](bt::domain::QualityField f) {
      const bt::Entry* e = t.entry(bt::domain::qualityKey(f));
      return e != nullptr && e->has_value && e->value.b;
    };
    estimation::QualityVector q;
    q.p = good(bt::domain::QualityField::P);
    q.gpz = good(bt::domain::QualityField::Gpz);
    q.vxy = good(bt::domain::QualityField::Vxy);
    q.vz = good(bt::domain::QualityField::Vz);
    q.att = good(bt::domain::QualityField::Att);
    bt::domain::HeroBlackboardWriter(t.tree().rootBlackboard()).write(q, t.clock().nowUs());
  };
}

}  // namespace hero::tree_app
