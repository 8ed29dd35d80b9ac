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
/// - `t_est(a, s)`: the time of the fastest plan from s to the goal that starts with a and
///   uses every strategy at most once (it never revisits a strategy already on the plan). In a
///   plan each strategy runs from where it starts until the first state whose window holds a
///   recorded violation of its limits, or the goal; it progresses at its recorded seconds per
///   unit of progress (nominal: attempt duration / progress per attempt), then pays a switch
///   (its recorded cost of an attempt ended by an effort limit; nominal: its overhead) and the
///   next strategy of the plan starts there, which it can only do where it is feasible. This is
///   what makes the start strategy depend on a known initial state (the paper's Fig. 7). When
///   no such plan reaches the goal, t_est is a's time without switches and the note says so.
/// - A continuous strategy (ParameterRange) gets `a = clamp(max(a_L, 1 − Σ α_i |ΔT_i|))`, with
///   ΔT = TaskState::effort_change_nm (T_obj − T_pre) and α from `speed_alphas`: the appendix's
///   a_H(s) read with max (read with min it would always give a_L), so heavier objects get
///   lower speeds; its time scales as 1/a.
///
/// How t_est is computed and what it costs, for n candidates and B state bins on the path:
/// - Each strategy's bins over the whole path are read once per selection (one effortProfile
///   query, whose bins overlapping the window also decide A_safe, and one progress query), and
///   its violating bins become the closed intervals of states whose window meets them.
/// - Switch states are not arbitrary: a strategy started at x stops at the near end of its
///   first interval ahead of x. So every state a plan reaches is s or the near end of one
///   interval: a finite set X, |X| <= 1 + the violating bins of all strategies together. For
///   each strategy and each state of X the stop (or the goal) is found once, by binary search.
/// - Progress toward the goal is strictly monotone, so the (strategy, state) graph has no
///   cycles and the recursion needs no depth limit.
/// - The no-revisit constraint is on the plan's set of strategies, so an exact memo must be
///   keyed by the set used, but only by its part that could still start: the key is (state x of
///   X, used ∩ live(x)), live(x) being the strategies feasible at some state of X at or beyond
///   x. A used strategy is in live(x) only if the data makes it feasible, then infeasible, then
///   feasible again along the path (a sticky band). With r such strategies there are at most
///   |X|·2^r sub-problems of O(n) each: O(n·|X|·2^r) time and O(|X|·2^r) memory, after an
///   O(n·(B + |X|·log B)) set-up. With r = 0 (each strategy, once the data rules it out on the
///   path, stays ruled out to the goal: a valve whose effort rises toward tight) that is
///   O(n·|X|), and no plan could revisit a strategy anyway, so the estimate is also the
///   unconstrained fastest plan. In general it is exponential in r <= n (at most n·|X|·2^n
///   sub-problems; the benchmark's 8 strategies take well under a millisecond); at most 64
///   candidates (a set is a 64-bit mask), more throw.
/// - With r > 0 revisiting can pay off (a fast strategy stopped by a band could finish after a
///   stronger one has passed it), and this estimate does not plan it. The selector itself does
///   not read the path: asked again at that state, it may choose the fast strategy again, so
///   there t_est is an upper bound of what its own later choices achieve (at each switch state
///   the rest of the plan is one of the plans it then weighs).
///
/// Unknown state (`!state.available`, or a value or goal that is not finite: the estimator
/// failed this time). The window cannot be placed, so recorded efforts rule no strategy in or
/// out by state, and value and goal are not read:
/// - a strategy is feasible unless an attempt of it in this trial ended by a condition whose
///   re-attempt cause is strategy_switch (an effort limit fired), as the fixed-order baseline
///   rules;
/// - a continuous strategy runs at a_L: the load a_H depends on is unknown, and a_L is safe for
///   any load (what the baseline runs);
/// - the feasible strategy with the fewest seconds per unit of progress (recorded, else
///   nominal; continuous ones at a_L) is chosen: whatever the remaining distance d, d times
///   that rate is its time without switches, so the ranking holds for every state;
/// - every assessment has samples 0, t_est_s infinite (no time to finish without a state), and
///   a note that the state is unknown, with the rate it was ranked by or the attempt that ruled
///   it out.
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
  /// A_safe from the bins (over the whole path) that overlap the window.
  StrategyAssessment assess(const SelectionRequest& request, const Strategy& strategy,
                            const std::vector<EffortBin>& path_bins) const;
  /// t_est of every candidate (infinite where no plan reaches the goal), as described above,
  /// from each candidate's bins over the whole path.
  std::vector<double> timesToFinish(const SelectionRequest& request,
                                    const std::vector<std::vector<EffortBin>>& path_bins) const;
  Selection selectWithUnknownState(const SelectionRequest& request) const;

  std::vector<double> alphas_;
};

}  // namespace adaptive_bt::selectors
