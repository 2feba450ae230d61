#pragma once
// What node types exist: each registered type declares its kind, its ports (with descriptions, so
// the palette documents them), how many children it takes and how to build it. The XML loader
// validates against it; the TreeNodesModel palette for Groot2 is exported from it.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "executive/bt/tree_node.hpp"

namespace hero::bt {

struct NodeManifest {
  std::string id;
  NodeKind kind = NodeKind::Action;
  PortList ports;
  std::string description;
  int min_children = 0;
  int max_children = 0;  // -1: no limit
  std::function<std::unique_ptr<TreeNode>(NodeConfig)> create;
};

class NodeRegistry {
 public:
  // A registry with the built-in node library (controls, decorators, leaves).
  static NodeRegistry withBuiltins();

  // Registers T, which provides `static PortList ports()` and a constructor taking NodeConfig.
  // Children: leaves take none, decorators one, controls [min, max].
  template <typename T>
  void add(const std::string& id, const std::string& description, int min_children = -2,
           int max_children = -2) {
    add(manifestOf<T>(id, description, min_children, max_children,
                      [](NodeConfig c) -> std::unique_ptr<TreeNode> {
                        return std::make_unique<T>(std::move(c));
                      }));
  }
  // Registers a leaf T whose constructor takes NodeConfig and then `args` (e.g. the service
  // interface it commands); the arguments are copied into the factory, so pointers must outlive
  // every tree built from this registry.
  template <typename T, typename... Args>
  void addLeafWith(const std::string& id, const std::string& description, Args... args) {
    add(manifestOf<T>(id, description, 0, 0, [args...](NodeConfig c) -> std::unique_ptr<TreeNode> {
      return std::make_unique<T>(std::move(c), args...);
    }));
  }
  // Throws std::invalid_argument for an empty, duplicate or forbidden id.
  void add(NodeManifest manifest);

  // Unregisters a type; false when none has that id.
  bool remove(std::string_view id);

  const NodeManifest* find(std::string_view id) const;
  std::vector<const NodeManifest*> all() const;

 private:
  template <typename T>
  static NodeManifest manifestOf(const std::string& id, const std::string& description,
                                 int min_children, int max_children,
                                 std::function<std::unique_ptr<TreeNode>(NodeConfig)> create) {
    NodeManifest m;
    m.id = id;
    m.ports = T::ports();
    m.description = description;
    m.create = std::move(create);
    m.kind = kindOf<T>();
    m.min_children = min_children != -2 ? min_children : defaultMinChildren(m.kind);
    m.max_children = max_children != -2 ? max_children : defaultMaxChildren(m.kind);
    return m;
  }
  template <typename T>
  static NodeKind kindOf() {
    if constexpr (std::is_base_of_v<ControlNode, T>) {
      return NodeKind::Control;
    } else if constexpr (std::is_base_of_v<DecoratorNode, T>) {
      return NodeKind::Decorator;
    } else if constexpr (std::is_base_of_v<ConditionNode, T>) {
      return NodeKind::Condition;
    } else {
      return NodeKind::Action;
    }
  }
  static int defaultMinChildren(NodeKind k) {
    return k == NodeKind::Control ? 1 : k == NodeKind::Decorator ? 1 : 0;
  }
  static int defaultMaxChildren(NodeKind k) {
    return k == NodeKind::Control ? -1 : k == NodeKind::Decorator ? 1 : 0;
  }

  std::map<std::string, NodeManifest, std::less<>> manifests_;
};

// Names a node type or instance must not take (XML structure words, reserved prefixes).
bool isForbiddenNodeName(std::string_view name);

}  // namespace hero::bt
