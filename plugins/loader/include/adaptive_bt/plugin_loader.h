#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/node_library.h"
#include "adaptive_bt/plugin_catalog.h"

namespace adaptive_bt
{
/// Loads adaptive_bt plugins by lookup name through pluginlib.
///
/// pluginlib finds plugin packages through rospack: ROS_PACKAGE_PATH must contain the
/// package (for its plugin XML) and CMAKE_PREFIX_PATH its devel or install space (for the
/// library). The wrappers in build/bin set both for this package.
///
/// What it creates keeps its shared library loaded, whatever the order of destruction: each
/// plugin instance holds the class loader it came from, a catalog holds the loaders it asks,
/// and a factory holds the node libraries registered into it (NodeFactory::addKeepAlive), so
/// the PluginLoader itself may go first.
class PluginLoader
{
public:
  PluginLoader();
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  /// Loads node library `lookup_name` and registers its nodes into `factory`, handing them
  /// the host's robot interfaces. Throws RuntimeError naming the library and listing the
  /// declared ones when it cannot be loaded, and naming the library and what is wrong when its
  /// registration throws (a resource it needs and the host lacks, a clashing node ID).
  void loadNodeLibrary(const std::string& lookup_name, NodeFactory& factory, const ResourceRegistry& resources);
  /// The same for a host without robot interfaces (an empty registry).
  void loadNodeLibrary(const std::string& lookup_name, NodeFactory& factory);

  /// Lookup names of every declared node library.
  std::vector<std::string> declaredNodeLibraries() const;

  /// Makes `catalog` create strategies, conditions, selectors and estimators it does not know
  /// in-process through pluginlib (base classes adaptive_bt::Strategy, ::Condition,
  /// ::StrategySelector, ::TaskStateEstimator).
  void installInto(PluginCatalog& catalog);

private:
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared with the catalogs it is installed into
};

}  // namespace adaptive_bt
