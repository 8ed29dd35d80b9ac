#pragma once

#include <limits>
#include <string>
#include <vector>

#include "adaptive_bt/experience/experience_store.h"
#include "adaptive_bt/experience/task_state.h"
#include "adaptive_bt/plugin_base.h"
#include "adaptive_bt/strategy.h"

namespace adaptive_bt
{
/// One earlier attempt of the current trial, as a selector sees it.
struct AttemptSummary
{
  std::string strategy;
  AttemptOutcome outcome = AttemptOutcome::STRATEGY_FAILED;
  ReattemptCause cause = ReattemptCause::COUNTED;
  std::string ended_by;
  double start_state = 0.0;
  double end_state = 0.0;
};

/// Everything a selector gets to choose the next attempt's strategy.
struct SelectionRequest
{
  std::string task;
  TaskState state;
  std::vector<const Strategy*> candidates;  ///< in the order the task lists them
  const ExperienceStore* store = nullptr;   ///< may be null: no data
  ExperienceView view;
  std::vector<std::string> joint_names;        ///< order of effort vectors in the store
  double window_lo = 0.0;                      ///< s_L: the window s_L <= s' − s <= s_U
  double window_hi = 0.0;                      ///< s_U
  std::vector<AttemptSummary> trial_attempts;  ///< this trial so far
};

/// Why a strategy was or was not chosen.
struct StrategyAssessment
{
  std::string strategy;
  bool feasible = true;
  std::string limiting_joint;  ///< the joint whose limit excluded it
  double effort_nm = 0.0;      ///< the recorded effort that exceeded it
  double limit_nm = 0.0;
  double t_est_s = std::numeric_limits<double>::infinity();
  uint64_t samples = 0;  ///< effort samples in the window the decision used
  double parameter = 0.0;
  std::string note;  ///< e.g. "nominal (no data)", "ruled out in this trial"
};

struct Selection
{
  bool feasible = false;  ///< false: A_safe is empty, the task exits failed
  std::string strategy;
  double parameter = 0.0;
  std::vector<StrategyAssessment> assessments;
  std::string reason;  ///< one line: why this strategy, or why none
};

/// Picks the strategy (and parameter) of the next attempt.
class StrategySelector : public PluginBase
{
public:
  /// Threading: tick thread, once per attempt (not per tick); may query the store, must not
  /// block on anything else. Must fill one assessment per candidate. `request.state` may be
  /// unavailable (TaskState::available false: the estimator failed); each selector documents
  /// what it does then. A selector that throws (or names a strategy that is not a candidate)
  /// ends the attempt as a counted failure; the next attempt asks it again.
  Selection select(const SelectionRequest& request) { return onSelect(request); }

protected:
  virtual Selection onSelect(const SelectionRequest& request) = 0;

private:
  std::string kindName() const final { return "selector"; }
};

}  // namespace adaptive_bt
