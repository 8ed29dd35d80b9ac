#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/plugin_catalog.h"

namespace adaptive_bt
{
/// What plugin_description.xml says about the shipped plugins beyond their classes, generated
/// at build time and needing none of them: a process that loads the plugins through pluginlib
/// can link it (library `adaptive_bt_shipped_parameters`). addShippedPlugins() calls
/// declareShippedPluginParameters() itself.

/// Declares in `catalog` the parameters of every shipped strategy, condition, selector and
/// estimator (the <parameter> elements of its <class>; PluginCatalog::declareParameters()).
void declareShippedPluginParameters(PluginCatalog& catalog);

/// Lookup names of every shipped node library, in the order of plugin_description.xml.
std::vector<std::string> shippedNodeLibraryNames();

}  // namespace adaptive_bt
