#include "adaptive_bt/selectors/fixed_order_selector.h"

#include <algorithm>

#include "adaptive_bt/selectors/ruled_out_in_trial.h"

namespace adaptive_bt::selectors
{
void FixedOrderSelector::onInitialize(const ParameterMap& params, const ResourceRegistry&)
{
  order_ = params.get<std::vector<std::string>>("order", {});
}

Selection FixedOrderSelector::onSelect(const SelectionRequest& req)
{
  std::vector<const Strategy*> ordered;
  if (order_.empty())
  {
    ordered = req.candidates;
  }
  else
  {
    for (const auto& name : order_)
    {
      auto it = std::find_if(req.candidates.begin(), req.candidates.end(),
                             [&](const Strategy* s) { return s->name() == name; });
      if (it == req.candidates.end())
        throw RuntimeError(describe() + ": 'order' names '" + name + "', which is not a strategy of task '" + req.task +
                           "'");
      ordered.push_back(*it);
    }
  }
  Selection sel;
  for (const Strategy* s : ordered)
  {
    StrategyAssessment a;
    a.strategy = s->name();
    a.parameter = s->parameterRange().continuous ? s->parameterRange().low : 0.0;
    if (const AttemptSummary* prev = ruledOutInTrialBy(req, s->name()))
    {
      a.feasible = false;
      a.note = "ruled out in this trial by '" + prev->ended_by + "'";
    }
    if (a.feasible && !sel.feasible)
    {
      sel.feasible = true;
      sel.strategy = s->name();
      sel.parameter = a.parameter;
      a.note = "first in order not ruled out";
    }
    sel.assessments.push_back(std::move(a));
  }
  sel.reason = sel.feasible ? "'" + sel.strategy + "' is the first strategy in the fixed order not ruled out"
                            : "every strategy was ruled out in this trial";
  return sel;
}

}  // namespace adaptive_bt::selectors
