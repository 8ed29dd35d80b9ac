#pragma once

#include <limits>
#include <string>
#include <vector>

#include "adaptive_bt/condition.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/plugin_base.h"
#include "adaptive_bt/plugin_parameter.h"

namespace adaptive_bt
{
/// A safe effort limit of one joint under one strategy (the hard limit scaled down by the
/// strategy's safety factor).
struct JointEffortLimit
{
  std::string joint;
  double limit_nm = std::numeric_limits<double>::infinity();
};

/// Durations used while no attempt of the strategy has been recorded.
struct NominalTiming
{
  double attempt_duration_s = 10.0;   ///< one attempt, setup to retract
  double progress_per_attempt = 1.0;  ///< task-state change of one full attempt (e.g. rad)
  double overhead_s = 5.0;            ///< approach + grasp + retract: the cost of a switch
};

/// A condition a strategy brings: checked only while that strategy runs (e.g. the device pose
/// limit of its grasp, which asks for a regrasp). The runtime initializes it with `params` and
/// the host's resources and names it "<strategy>.<name>".
struct OwnCondition
{
  std::string name;
  std::shared_ptr<Condition> condition;
  ParameterMap params;
};

/// A continuous strategy parameter (the groceries speed factor `a ∈ [a_L, a_H(s)]`).
struct ParameterRange
{
  bool continuous = false;
  std::string name;
  double low = 0.0;   ///< a_L
  double high = 1.0;  ///< the largest value ever allowed
};

/// A manipulation strategy: a subtree of its own node types plus what the selector needs.
///
/// The base reads these standard parameters (all optional) before onInitialize():
/// \code
///   joints: "j1;j2;..."                   joint names of effort_limits_nm
///   effort_limits_nm: "10;20;..."         safe limits, same order
///   nominal_attempt_duration_s: 10        NominalTiming
///   nominal_progress_per_attempt: 1.0
///   nominal_overhead_s: 5
///   parameter_name: speed_factor          ParameterRange (continuous when parameter_min given)
///   parameter_min: 0.2
///   parameter_max: 1.0
/// \endcode
/// The subtree is instantiated under the adaptive task as
/// `<SubTree ID="{subtreeId()}" strategy="{name}" parameter="{task_parameter}"/>` inside a
/// StrategyGuard, so its nodes read the selected parameter from the `parameter` key of their
/// blackboard. A node of the subtree that throws (ticking or halting) does not take the
/// process down: the guard halts the subtree, cancels the host's ArmMotion, emits a
/// PLUGIN_ERROR event, and the attempt ends as a counted failure.
class Strategy : public PluginBase
{
public:
  /// Registers the node types the subtree uses. IDs must be prefixed (nodeId()) so two
  /// instances or plugins cannot clash. Called once, on the tree-building thread.
  void registerNodes(NodeFactory& factory)
  {
    if (!isInitialized())
      throw LogicError(describe() + ": registerNodes() before initialize()");
    onRegisterNodes(factory);
  }

  /// The BehaviorTree.CPP v4 document (<root BTCPP_format="4">) defining subtreeId(), and any
  /// trees it includes. Called at load; must not block.
  virtual std::string subtreeXml() const = 0;
  /// ID of the strategy's main subtree; default "Strategy.<name>".
  virtual std::string subtreeId() const { return "Strategy." + name(); }
  /// Strategy conditions checked only while this strategy runs (see OwnCondition). Called
  /// once at load, after initialize(). Default: none.
  virtual std::vector<OwnCondition> ownConditions() const { return {}; }
  /// Further condition node elements (XML text, zero or more) checked only while this
  /// strategy runs, e.g. `<CheckCondition condition="shared_pose_limit"/>` naming an existing
  /// instance. Default: none.
  virtual std::string conditionsXml() const { return {}; }

  /// Safe per-joint effort limits. Read by the selector and by EffortLimitCondition; must be
  /// cheap and must not block (called on the tick thread).
  virtual const std::vector<JointEffortLimit>& effortLimits() const { return limits_; }
  virtual const NominalTiming& nominal() const { return nominal_; }
  virtual const ParameterRange& parameterRange() const { return range_; }

  /// "<name>.<local>": node IDs of this instance.
  std::string nodeId(const std::string& local) const { return name() + "." + local; }

  /// The parameters every strategy accepts, read by this base before onConfigure() (keep the
  /// two together): the Groot2 model of <Strategy> declares them beside each class's own.
  static std::vector<PluginParameter> commonParameters()
  {
    const NominalTiming nominal;
    return {
      { "joints", "std::vector<std::string>", "", "joints with a safe effort limit, e.g. \"joint2;joint6\"" },
      { "effort_limits_nm", "std::vector<double>", "", "safe effort limit of each of 'joints' (N·m), positive" },
      { "nominal_attempt_duration_s", "double", parameterText(nominal.attempt_duration_s),
        "the selector's duration of one attempt before any is recorded (s)" },
      { "nominal_progress_per_attempt", "double", parameterText(nominal.progress_per_attempt),
        "the selector's task-state change of one attempt before any is recorded" },
      { "nominal_overhead_s", "double", parameterText(nominal.overhead_s),
        "approach, grasp and retract: what a switch to this strategy costs (s)" },
      { "parameter_name", "std::string", "speed_factor", "name of the parameter the selector chooses" },
      { "parameter_min", "double", "", "lower end of a continuous parameter (> 0); absent: the parameter is fixed" },
      { "parameter_max", "double", "1", "upper end of a continuous parameter (>= parameter_min)" },
    };
  }

  /// Why the subtree is failing, in words ("the needle_valve was not found: ..."): a node of
  /// the strategy says so before it returns FAILURE, and the attempt records it as its reason.
  /// The runtime clears it when an attempt of this strategy starts. Tick thread.
  void noteFailure(std::string why) { failure_note_ = std::move(why); }
  const std::string& failureNote() const { return failure_note_; }

  /// A strategy whose subtree first gets hold of the device (approach and grasp, done once per
  /// grasp, not every attempt) says when that setup is done: the attempt's duration, which the
  /// selector's time model learns from, then counts from there, so a strategy is not charged
  /// for the grasp it happened to make first. Tick thread.
  void noteSetupDone() { setup_done_ = true; }
  bool takeSetupDone()
  {
    const bool done = setup_done_;
    setup_done_ = false;
    return done;
  }

  /// Called by the runtime when an attempt of this strategy starts.
  void resetAttemptNotes()
  {
    failure_note_.clear();
    setup_done_ = false;
  }

protected:
  /// Register the subtree's node types (default: none, e.g. when the subtree uses only
  /// built-in or separately loaded nodes).
  virtual void onRegisterNodes(NodeFactory& factory) {}
  /// Read the strategy's own parameters and resources.
  virtual void onConfigure(const ParameterMap& params, const ResourceRegistry& resources) = 0;

  std::vector<JointEffortLimit> limits_;
  NominalTiming nominal_;
  ParameterRange range_;

private:
  std::string failure_note_;
  bool setup_done_ = false;
  std::string kindName() const final { return "strategy"; }
  void onInitialize(const ParameterMap& params, const ResourceRegistry& resources) final
  {
    const auto joints = params.get<std::vector<std::string>>("joints", {});
    const auto limits = params.get<std::vector<double>>("effort_limits_nm", {});
    if (joints.size() != limits.size())
      throw RuntimeError(describe() + ": 'joints' names " + std::to_string(joints.size()) +
                         " joints but 'effort_limits_nm' has " + std::to_string(limits.size()) + " values");
    for (size_t i = 0; i < joints.size(); ++i)
    {
      if (!(limits[i] > 0.0))
        throw RuntimeError(describe() + ": effort limit of joint '" + joints[i] + "' must be positive");
      limits_.push_back({ joints[i], limits[i] });
    }
    nominal_.attempt_duration_s = params.get<double>("nominal_attempt_duration_s", nominal_.attempt_duration_s);
    nominal_.progress_per_attempt = params.get<double>("nominal_progress_per_attempt", nominal_.progress_per_attempt);
    nominal_.overhead_s = params.get<double>("nominal_overhead_s", nominal_.overhead_s);
    if (!(nominal_.attempt_duration_s > 0.0) || !(nominal_.progress_per_attempt > 0.0) || nominal_.overhead_s < 0.0)
      throw RuntimeError(describe() +
                         ": nominal_attempt_duration_s and nominal_progress_per_attempt must be positive, "
                         "nominal_overhead_s not negative");
    range_.name = params.get<std::string>("parameter_name", "speed_factor");
    if (params.has("parameter_min"))
    {
      range_.continuous = true;
      range_.low = params.get<double>("parameter_min", 0.0);
      range_.high = params.get<double>("parameter_max", 1.0);
      if (!(range_.low > 0.0) || !(range_.high >= range_.low))
        throw RuntimeError(describe() + ": need 0 < parameter_min <= parameter_max");
    }
    else
    {
      params.get<double>("parameter_max", 1.0);  // accepted, meaningless without a minimum
    }
    onConfigure(params, resources);
  }
};

}  // namespace adaptive_bt
