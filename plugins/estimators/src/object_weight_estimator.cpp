#include "adaptive_bt/estimators/object_weight_estimator.h"

#include <cmath>

namespace adaptive_bt::estimators
{
void ObjectWeightEstimator::onInitialize(const ParameterMap& params, const ResourceRegistry& resources)
{
  pre_ = params.get<std::string>("pre_snapshot", "pre_lift");
  post_ = params.get<std::string>("post_snapshot", "post_lift");
  snapshots_ = resources.getShared<EffortSnapshots>(describe());
}

TaskState ObjectWeightEstimator::onEstimate() const
{
  TaskState s;
  const std::vector<double>* pre = snapshots_->find(pre_);
  const std::vector<double>* post = snapshots_->find(post_);
  s.known = pre && post && pre->size() == post->size();
  if (s.known)
  {
    s.effort_change_nm.resize(pre->size());
    for (size_t i = 0; i < pre->size(); ++i)
    {
      s.effort_change_nm[i] = (*post)[i] - (*pre)[i];
      s.value += std::fabs(s.effort_change_nm[i]);
    }
  }
  s.goal = s.value + 1.0;
  return s;
}

}  // namespace adaptive_bt::estimators
