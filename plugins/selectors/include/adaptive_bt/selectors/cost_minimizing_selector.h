#pragma once

#include <vector>

#include "adaptive_bt/strategy_selector.h"

namespace adaptive_bt::selectors
{
/// The paper's selector: `a* = argmin t_est(a, s)` subject to `a ∈ A_safe(s)`.
///
/// - `A_safe(s)`: a strategy is feasible unless a recorded |effort| of some joint exceeds the
///   strategy's safe limit in the window `s_L <= s' − s <= s_U` (the task's state_window);
///   with no data in the window it is feasible (the paper: A_safe = A_task without data).
/// - `t_est(a, s)`: time to finish from s starting with a. Along the path from s to the goal
///   the first state where the data makes a infeasible is found; up to there a progresses at
///   its recorded seconds per unit of progress (nominal: attempt duration / progress per
///   attempt), then pays a switch (its recorded cost of an attempt ended by an effort limit;
///   nominal: its overhead) and the best other strategy finishes. This is what makes the start
///   strategy depend on a known initial state (the paper's Fig. 7).
/// - A continuous strategy (ParameterRange) gets `a = clamp(max(a_L, 1 − Σ α_i |ΔT_i|))`, with
///   ΔT = TaskState::effort_change_nm (T_obj − T_pre) and α from `speed_alphas`: the appendix's
///   a_H(s) read with max (read with min it would always give a_L), so heavier objects get
///   lower speeds; its time scales as 1/a.
///
/// Parameters:
/// \code
///   speed_alphas: "0.01;0.02;..."  α_i >= 0, in the order of the estimator's effort_change_nm
/// \endcode
class CostMinimizingSelector : public StrategySelector
{
public:
  /// Seconds per unit of task-state progress of `strategy` from the visible data (nominal
  /// without). Public for tests and the explanation.
  static double secondsPerProgress(const SelectionRequest& request, const Strategy& strategy);
  static double switchCost(const SelectionRequest& request, const Strategy& strategy);
  /// The appendix's a_H(s), read with max, clamped to the strategy's range.
  static double speedFactor(const ParameterRange& range, const std::vector<double>& alphas,
                            const std::vector<double>& effort_change_nm);

protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;
  Selection onSelect(const SelectionRequest& request) override;

private:
  StrategyAssessment assess(const SelectionRequest& request, const Strategy& strategy) const;
  double timeToFinish(const SelectionRequest& request, size_t strategy_index, double state, int depth) const;

  std::vector<double> alphas_;
};

}  // namespace adaptive_bt::selectors
