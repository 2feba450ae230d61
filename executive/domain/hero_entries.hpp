#pragma once
// The root blackboard entries through which HeRO's output reaches a tree: one Bool per quality
// field (`quality_p` ... `quality_att`), one Bool per mobility service (`service_global` ...
// `service_open_loop_land`) with the time each last changed (`service_global_since_us` ...), the
// best service as an Int (the MobilityService value, so scripts can compare it with the names
// registerHeroEnums() provides), and three facts about the estimate
// (`hero_valid`, `hero_stamp_us`, `hero_selected_stream`). The executive writes them once per tick
// through a HeroBlackboardWriter; the domain conditions and scripts read them.
//
// The entries always live on the root blackboard of a tree, whatever SubTree a node sits in: HeRO's
// output is one fact for the whole vehicle, so no remapping is needed to see it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "estimation/quality_vector.hpp"
#include "executive/bt/blackboard.hpp"
#include "executive/bt/xml/loader.hpp"
#include "mobility_services/mobility_service.hpp"

namespace hero::bt::domain {

// The fields of estimation::QualityVector, in its order.
enum class QualityField : std::uint8_t { P = 0, Gpz, Vxy, Vz, Att };
inline constexpr std::size_t kQualityFieldCount = 5;

// The spelling of QualityGood's `field` port, indexed by QualityField.
inline constexpr std::array<std::string_view, kQualityFieldCount> kQualityFieldNames{
    "p", "gpz", "vxy", "vz", "att"};
bool isGood(const estimation::QualityVector& q, QualityField f);

// "quality_p" ... "quality_att" (Bool).
std::string_view qualityKey(QualityField f);
// "service_global", "service_local", "service_zhold", "service_attitude",
// "service_open_loop_land" (Bool: the service is available).
std::string_view serviceKey(mobility::MobilityService s);
// "service_global_since_us" ... (Int, µs on the executive's clock): when the service's
// availability took its current value, so nodes can ask how long a service has been available
// (WaitForQuality, ServiceAvailable's hold) or lost (ServiceLostFor).
std::string_view serviceSinceKey(mobility::MobilityService s);
inline constexpr std::string_view kBestServiceKey = "best_service";  // Int (MobilityService)
inline constexpr std::string_view kHeroValidKey = "hero_valid";      // Bool
inline constexpr std::string_view kHeroStampKey = "hero_stamp_us";   // Int, µs
inline constexpr std::string_view kSelectedStreamKey = "hero_selected_stream";  // Int, -1: none

// Adds every key above, with its type, and the outside inputs' keys (outside_inputs.hpp) to
// options.root_entries, so scripts and ports of a tree loaded with these options may use them.
// Throws std::invalid_argument when root_entries already holds one of the keys with another type.
void declareHeroEntries(LoadOptions& options);

// Adds one root entry to options.root_entries; std::invalid_argument naming `writer` (who writes
// the entry, for the message) when the key is already declared with another type. Shared by every
// declaration of executive-written entries.
void declareRootEntry(LoadOptions& options, std::string_view key, ValueType type,
                      std::string_view writer);

// The entry for a HeRO key on the root blackboard above `bb` (declared with `type` there if the
// tree did not declare it). Throws TypeConflict when the tree uses the key with another type. Load
// time only: the writer and the domain conditions call it once and keep the pointer.
Entry* heroEntry(Blackboard& bb, std::string_view key, ValueType type);

}  // namespace hero::bt::domain
