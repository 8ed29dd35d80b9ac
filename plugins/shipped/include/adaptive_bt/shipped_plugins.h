#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/node_library.h"
#include "adaptive_bt/plugin_catalog.h"

namespace adaptive_bt
{
/// The plugins adaptive_bt ships, for tools and tests that run without pluginlib (the
/// ROS-free build, sanitizer and fuzz builds, unit tests). Generated at build time from
/// plugin_description.xml, the one list of shipped plugins, so these are exactly the classes
/// pluginlib finds in the shipped libraries. Link `adaptive_bt_shipped_registry`. A process
/// that loads the shipped libraries through pluginlib must not also link this registry.

/// Adds every shipped strategy, condition, selector and estimator to `catalog` under its
/// lookup name (`adaptive_bt/<ClassName>`).
void addShippedPlugins(PluginCatalog& catalog);

/// A shipped node library by lookup name (`adaptive_bt/TestLeavesLibrary`), or nullptr.
std::shared_ptr<NodeLibrary> createShippedNodeLibrary(const std::string& lookup_name);

/// Lookup names of every shipped plugin, in the order of plugin_description.xml.
std::vector<std::string> shippedPluginNames();

}  // namespace adaptive_bt
