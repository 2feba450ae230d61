#pragma once
// What mission trees are loaded with in hero-tree: the default registry plus every HeRO domain
// node (the conditions, and the service actions bound to the program's ScriptedServices, so
// scenarios drive the real nodes against scripted services), the HeRO and svc_ root blackboard
// entries and the service enum names. The same for every subcommand, so `validate` accepts
// exactly what `test` loads.
#include <string>

#include "executive/bt/node_registry.hpp"
#include "executive/bt/script/enum_registry.hpp"
#include "executive/bt/testing/tree_tester.hpp"
#include "executive/bt/xml/loader.hpp"

namespace hero::tree_app {

bt::NodeRegistry missionRegistry();
// Load options with the HeRO entries declared and the enums set (the enums live for the program).
bt::LoadOptions missionLoadOptions();
// Reads a --entry KEY:TYPE option (TYPE bool, int, double or string) into options.root_entries;
// false when the text is not of that form.
bool addEntryOption(bt::LoadOptions& options, const std::string& key_colon_type);
// Wires a tester to the executive's side of a tree: after each load the scripted services bind to
// the new tree; before every tick the quality entries a scenario wrote (quality_p ... quality_att;
// unset counts as Bad) become the service entries, their since_us times and best_service, through
// the same HeroBlackboardWriter the executive uses, at the tester's clock.
void attachExecutive(bt::testing::TesterOptions& options);

}  // namespace hero::tree_app
