#include "executive/bt/node_registry.hpp"

#include <stdexcept>

namespace hero::bt {

bool isForbiddenNodeName(std::string_view name) {
  static constexpr std::string_view kReserved[] = {"root",      "BehaviorTree", "TreeNodesModel",
                                                   "include",   "SubTree",      "Action",
                                                   "Condition", "Control",      "Decorator"};
  if (name.empty() || name.front() == '_') return true;
  for (std::string_view r : kReserved) {
    if (name == r) return true;
  }
  return false;
}

void NodeRegistry::add(NodeManifest manifest) {
  if (isForbiddenNodeName(manifest.id)) {
    throw std::invalid_argument("node type id '" + manifest.id +
                                "' is empty, reserved or starts with '_'");
  }
  if (!manifest.create)
    throw std::invalid_argument("node type '" + manifest.id + "' has no constructor");
  const std::string id = manifest.id;
  if (!manifests_.emplace(id, std::move(manifest)).second) {
    throw std::invalid_argument("node type '" + id + "' is registered twice");
  }
}

bool NodeRegistry::remove(std::string_view id) {
  const auto it = manifests_.find(id);
  if (it == manifests_.end()) return false;
  manifests_.erase(it);
  return true;
}

const NodeManifest* NodeRegistry::find(std::string_view id) const {
  const auto it = manifests_.find(id);
  return it == manifests_.end() ? nullptr : &it->second;
}

std::vector<const NodeManifest*> NodeRegistry::all() const {
  std::vector<const NodeManifest*> out;
  for (const auto& kv : manifests_) out.push_back(&kv.second);
  return out;
}

}  // namespace hero::bt
