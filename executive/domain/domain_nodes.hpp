#pragma once
// Registers the HeRO domain nodes in a registry, typically defaultRegistry(). Trees using them are
// loaded with declareHeroEntries() and registerHeroEnums() applied to the LoadOptions, and fed each
// tick by a HeroBlackboardWriter. docs/bt_domain_nodes.md describes every node.
#include "executive/bt/node_registry.hpp"
#include "executive/domain/service_set.hpp"

namespace hero::bt::domain {

// The nodes that read only the blackboard HeRO writes: QualityGood, ServiceAvailable,
// ServiceLostFor, WaitForQuality, ReinitAttemptsLeft.
void registerDomainNodes(NodeRegistry& registry);

// The nodes that command or ask the mobility services: Takeoff, ExploreGlobal, NavigateTo,
// ReturnHome, WallFollow, Hover, AltitudeHold, AttitudeLand, OpenLoopLand, RequestReinit,
// WaitLanded, Landed, ExplorationDone. Throws std::invalid_argument when a service of `services`
// is missing. The services must outlive every tree built from the registry.
void registerServiceNodes(NodeRegistry& registry, const ServiceSet& services);

}  // namespace hero::bt::domain
