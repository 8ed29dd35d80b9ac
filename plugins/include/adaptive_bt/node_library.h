#pragma once

#include <string>

#include "adaptive_bt/core/factory.h"

namespace adaptive_bt
{
/// A plugin that contributes node types to a NodeFactory.
///
/// An integrator derives from it in their own package, exports the class with
/// `PLUGINLIB_EXPORT_CLASS(my_pkg::MyNodes, adaptive_bt::NodeLibrary)` and lists it in the
/// package's plugin XML (exported under `<adaptive_bt plugin="..."/>`, with a `<depend>` on
/// adaptive_bt). `bt_run --plugins my_pkg/MyNodes` and the executors then load it by name,
/// without rebuilding adaptive_bt.
///
/// Lifecycle (non-virtual interface): the loader creates the plugin with its default
/// constructor and calls registerNodes() once; the plugin's library stays loaded as long as
/// the factory or any tree built from it exists.
class NodeLibrary
{
public:
  NodeLibrary() = default;
  virtual ~NodeLibrary() = default;
  NodeLibrary(const NodeLibrary&) = delete;
  NodeLibrary& operator=(const NodeLibrary&) = delete;

  /// Registers this library's node types into `factory`. `lookup_name` is the name the
  /// library was loaded by (e.g. "my_pkg/MyNodes"). Throws (naming the conflicting ID) when a
  /// node ID is already registered; a second call on the same factory is an error.
  /// Threading: called from the thread that builds trees, before any tree is built.
  void registerNodes(NodeFactory& factory, const std::string& lookup_name)
  {
    if (registered_)
      throw LogicError("node library '" + lookup_name + "' was already registered");
    onRegisterNodes(factory);
    registered_ = true;
  }

  bool isRegistered() const { return registered_; }

protected:
  /// Register node types here (factory.registerNodeType<T>("my_pkg.MyAction") ...).
  /// Prefix IDs with the package or library name so two libraries cannot clash.
  /// Must not block; may throw to refuse loading.
  virtual void onRegisterNodes(NodeFactory& factory) = 0;

private:
  bool registered_ = false;
};

}  // namespace adaptive_bt
