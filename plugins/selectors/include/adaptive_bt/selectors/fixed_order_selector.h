#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/strategy_selector.h"

namespace adaptive_bt::selectors
{
/// A Fallback's behaviour, for comparison: the first strategy in `order` (default: the order
/// the task lists them) not ruled out in this trial, where an attempt ended by a condition
/// whose re-attempt cause is strategy_switch (an effort limit) rules its strategy out.
/// Continuous strategies run at their lowest parameter (a_L), as a baseline can. It never
/// reads the task state, so an unknown one (`!state.available`, NaN value) changes nothing.
class FixedOrderSelector : public StrategySelector
{
protected:
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) override;
  Selection onSelect(const SelectionRequest& request) override;

private:
  std::vector<std::string> order_;
};

}  // namespace adaptive_bt::selectors
