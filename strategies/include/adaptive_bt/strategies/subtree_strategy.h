#pragma once

#include <string>

#include "adaptive_bt/strategy.h"

namespace adaptive_bt::strategies
{
/// A strategy whose subtree is a <BehaviorTree> of the document that uses it, built from
/// node types that are registered anyway (built-in, or loaded with --plugins). For strategies
/// written in XML only, and for examples and tests.
/// \code
///   tree: LowTorqueTwist          ID of the <BehaviorTree> (required)
///   (plus the standard Strategy parameters: joints, effort_limits_nm, nominal_*, parameter_*)
/// \endcode
class SubtreeStrategy : public Strategy
{
public:
  std::string subtreeXml() const override;
  std::string subtreeId() const override { return tree_; }

protected:
  void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) override;

private:
  std::string tree_;
};

}  // namespace adaptive_bt::strategies
