#pragma once

#include "adaptive_bt/plugin_catalog.h"

namespace adaptive_bt
{
/// Adds the plugins shipped with adaptive_bt to `catalog` (the same classes pluginlib finds
/// through plugin_description.xml): CostMinimizingSelector, FixedOrderSelector,
/// ValveRotationEstimator, ButtonStateEstimator, ObjectWeightEstimator, EffortLimitCondition,
/// EffortSignatureCondition, SubtreeStrategy, JointTwistStrategy — each as
/// `adaptive_bt/<ClassName>`.
void addBuiltinPlugins(PluginCatalog& catalog);

}  // namespace adaptive_bt
