// pluginlib exports of the adaptive-BT plugins shipped with adaptive_bt (their code is ROS-free
// and lives in adaptive_bt_adaptive; only the export macros need pluginlib).
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/conditions/effort_limit_condition.h"
#include "adaptive_bt/conditions/effort_signature_condition.h"
#include "adaptive_bt/estimators/button_state_estimator.h"
#include "adaptive_bt/estimators/object_weight_estimator.h"
#include "adaptive_bt/estimators/valve_rotation_estimator.h"
#include "adaptive_bt/selectors/cost_minimizing_selector.h"
#include "adaptive_bt/selectors/fixed_order_selector.h"
#include "adaptive_bt/strategies/joint_twist_strategy.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

PLUGINLIB_EXPORT_CLASS(adaptive_bt::selectors::CostMinimizingSelector, adaptive_bt::StrategySelector)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::selectors::FixedOrderSelector, adaptive_bt::StrategySelector)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::estimators::ValveRotationEstimator, adaptive_bt::TaskStateEstimator)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::estimators::ButtonStateEstimator, adaptive_bt::TaskStateEstimator)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::estimators::ObjectWeightEstimator, adaptive_bt::TaskStateEstimator)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::conditions::EffortLimitCondition, adaptive_bt::Condition)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::strategies::SubtreeStrategy, adaptive_bt::Strategy)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::strategies::JointTwistStrategy, adaptive_bt::Strategy)
PLUGINLIB_EXPORT_CLASS(adaptive_bt::conditions::EffortSignatureCondition, adaptive_bt::Condition)
