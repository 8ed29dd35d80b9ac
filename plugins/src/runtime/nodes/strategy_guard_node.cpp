#include "strategy_guard_node.h"

#include <functional>

namespace adaptive_bt::runtime
{
namespace
{
void forceIdle(TreeNode* n)
{
  if (!n)
    return;
  if (auto* d = dynamic_cast<DecoratorNode*>(n))
    forceIdle(d->child());
  else if (auto* c = dynamic_cast<ControlNode*>(n))
    for (TreeNode* child : c->children())
      forceIdle(child);
  n->resetStatus();
}

}  // namespace

StrategyGuardNode::StrategyGuardNode(const std::string& name, const NodeConfig& config, std::shared_ptr<TaskRun> run,
                                     std::string strategy)
    : DecoratorNode(name, config), run_(std::move(run)), strategy_(std::move(strategy))
{
}

PortsList StrategyGuardNode::providedPorts()
{
  return { InputPort<std::string>("task", "the adaptive task (written literally)"),
           InputPort<std::string>("strategy", "the strategy instance whose subtree it guards (written literally)") };
}

void StrategyGuardNode::haltSubtreeAfterError(double now_s)
{
  try
  {
    if (child_node_->status() == NodeStatus::RUNNING)
      child_node_->haltNode();
  }
  catch (const std::exception& ex)
  {
    run_->strategyThrew(strategy_, std::string("while being halted: ") + ex.what(), now_s);
  }
  forceIdle(child_node_);
}

NodeStatus StrategyGuardNode::tick()
{
  setStatus(NodeStatus::RUNNING);
  try
  {
    return child_node_->executeTick();
  }
  catch (const std::exception& ex)
  {
    const double now_s = secondsOf(*this);
    run_->strategyThrew(strategy_, ex.what(), now_s);
    haltSubtreeAfterError(now_s);
    return NodeStatus::FAILURE;
  }
}

void StrategyGuardNode::halt()
{
  try
  {
    DecoratorNode::halt();
  }
  catch (const std::exception& ex)
  {
    // A preempted strategy whose halt throws: the arm is stopped by strategyThrew().
    run_->strategyThrew(strategy_, std::string("while being halted: ") + ex.what(), secondsOf(*this));
    forceIdle(child_node_);
    resetStatus();
  }
}

}  // namespace adaptive_bt::runtime
