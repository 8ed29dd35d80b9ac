#include "adaptive_bt/builtin_plugins.h"

#include "adaptive_bt/conditions/effort_limit_condition.h"
#include "adaptive_bt/conditions/effort_signature_condition.h"
#include "adaptive_bt/estimators/button_state_estimator.h"
#include "adaptive_bt/estimators/object_weight_estimator.h"
#include "adaptive_bt/estimators/valve_rotation_estimator.h"
#include "adaptive_bt/selectors/cost_minimizing_selector.h"
#include "adaptive_bt/selectors/fixed_order_selector.h"
#include "adaptive_bt/strategies/joint_twist_strategy.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

namespace adaptive_bt
{
void addBuiltinPlugins(PluginCatalog& catalog)
{
  catalog.add<StrategySelector, selectors::CostMinimizingSelector>("adaptive_bt/CostMinimizingSelector");
  catalog.add<StrategySelector, selectors::FixedOrderSelector>("adaptive_bt/FixedOrderSelector");
  catalog.add<TaskStateEstimator, estimators::ValveRotationEstimator>("adaptive_bt/ValveRotationEstimator");
  catalog.add<TaskStateEstimator, estimators::ButtonStateEstimator>("adaptive_bt/ButtonStateEstimator");
  catalog.add<TaskStateEstimator, estimators::ObjectWeightEstimator>("adaptive_bt/ObjectWeightEstimator");
  catalog.add<Condition, conditions::EffortLimitCondition>("adaptive_bt/EffortLimitCondition");
  catalog.add<Strategy, strategies::SubtreeStrategy>("adaptive_bt/SubtreeStrategy");
  catalog.add<Strategy, strategies::JointTwistStrategy>("adaptive_bt/JointTwistStrategy");
  catalog.add<Condition, conditions::EffortSignatureCondition>("adaptive_bt/EffortSignatureCondition");
}

}  // namespace adaptive_bt
