#pragma once

#include <functional>
#include <memory>
#include <string>
#include <type_traits>

#include "adaptive_bt/core/ports.h"
#include "adaptive_bt/core/tree_node.h"

namespace adaptive_bt
{
/// What the factory knows about a registered node type.
struct NodeManifest
{
  NodeType type = NodeType::UNDEFINED;
  std::string registration_id;
  PortsList ports;
  std::string description;
  /// Allowed number of children, checked at load. max_children < 0 means no upper bound.
  int min_children = 0;
  int max_children = 0;
  /// Registered by the engine itself (left out of exported models unless asked for).
  bool builtin = false;
};

using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const std::string& name, const NodeConfig& config)>;

namespace detail
{
template <typename T, typename = void>
struct HasProvidedPorts : std::false_type
{
};
template <typename T>
struct HasProvidedPorts<T, std::void_t<decltype(T::providedPorts())>> : std::true_type
{
};

template <typename T>
constexpr NodeType nodeTypeOf()
{
  if constexpr (std::is_base_of_v<ControlNode, T>)
    return NodeType::CONTROL;
  else if constexpr (std::is_base_of_v<DecoratorNode, T>)
    return NodeType::DECORATOR;
  else if constexpr (std::is_base_of_v<ConditionNode, T>)
    return NodeType::CONDITION;
  else if constexpr (std::is_base_of_v<ActionNodeBase, T>)
    return NodeType::ACTION;
  else
    return NodeType::UNDEFINED;
}
}  // namespace detail

/// Builds the manifest of node class T: its type from its base class, its ports from a static
/// `providedPorts()` if it has one, and the children it may have.
template <typename T>
NodeManifest makeManifest(const std::string& id, std::string description = {})
{
  NodeManifest m;
  m.type = detail::nodeTypeOf<T>();
  m.registration_id = id;
  if constexpr (detail::HasProvidedPorts<T>::value)
    m.ports = T::providedPorts();
  m.description = std::move(description);
  switch (m.type)
  {
    case NodeType::CONTROL:
      m.min_children = 1;
      m.max_children = -1;
      break;
    case NodeType::DECORATOR:
    case NodeType::SUBTREE:
      m.min_children = 1;
      m.max_children = 1;
      break;
    default:
      m.min_children = 0;
      m.max_children = 0;
      break;
  }
  return m;
}

}  // namespace adaptive_bt
