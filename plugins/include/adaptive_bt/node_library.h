#pragma once

#include <string>

#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/resource_registry.h"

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
/// Nodes that drive the robot (move the arm, open the gripper, walk the base) take the robot
/// interfaces from the host's ResourceRegistry: override the two-argument onRegisterNodes()
/// and ask `resources.getShared<ArmMotion>(...)` there, so a missing interface fails when the
/// library loads, naming the type. A library that needs no resources overrides the
/// one-argument hook only.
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

  /// Registers this library's node types into `factory`, handing it the host's robot
  /// interfaces. `lookup_name` is the name the library was loaded by (e.g. "my_pkg/MyNodes").
  /// Throws (naming the conflicting ID, or the resource type a node needs and the host lacks)
  /// when it cannot register; a second call on the same factory is an error.
  /// Threading: called from the thread that builds trees, before any tree is built. The
  /// registry must outlive the trees (nodes may keep what they took from it).
  void registerNodes(NodeFactory& factory, const std::string& lookup_name, const ResourceRegistry& resources)
  {
    if (registered_)
      throw LogicError("node library '" + lookup_name + "' was already registered");
    lookup_name_ = lookup_name;
    onRegisterNodes(factory, resources);
    registered_ = true;
  }

  /// registerNodes() for a host without robot interfaces (an empty registry): a library whose
  /// nodes need one fails, naming the type.
  void registerNodes(NodeFactory& factory, const std::string& lookup_name)
  {
    static const ResourceRegistry kNoResources;
    registerNodes(factory, lookup_name, kNoResources);
  }

  bool isRegistered() const { return registered_; }

protected:
  /// Register node types here (factory.registerNodeType<T>("my_pkg.MyAction") ...), taking
  /// the robot interfaces the nodes need from `resources`. The default calls the one-argument
  /// hook. Prefix IDs with your package or library name so two libraries cannot clash.
  /// Must not block; may throw to refuse loading.
  virtual void onRegisterNodes(NodeFactory& factory, const ResourceRegistry& resources)
  {
    (void)resources;
    onRegisterNodes(factory);
  }

  /// Register node types that need no robot interfaces here (the original hook; override
  /// one of the two).
  virtual void onRegisterNodes(NodeFactory& factory)
  {
    (void)factory;
    throw LogicError("node library '" + lookup_name_ + "' overrides neither onRegisterNodes(NodeFactory&) nor " +
                     "onRegisterNodes(NodeFactory&, const ResourceRegistry&): it registers no nodes");
  }

private:
  bool registered_ = false;
  std::string lookup_name_;
};

}  // namespace adaptive_bt
