#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/core/tree_node.h"

namespace adaptive_bt
{
class NodeFactory;

/// Collects the events of the scripted test leaves, in order: "NAME:S|F|R" when a leaf returns,
/// "halt(NAME)" when a RUNNING leaf is halted.
class TestEventRecorder
{
public:
  void add(std::string event) { events_.push_back(std::move(event)); }
  /// The events since the last call, space-separated, or "-" when there were none.
  std::string take();
  const std::vector<std::string>& events() const { return events_; }

private:
  std::vector<std::string> events_;
};

/// Registers the scripted leaves of the `bt_run` contract (ARCHITECTURE §7):
/// - `<TestAction name="A" script="R,R,S"/>`: the k-th tick returns script[min(k, n-1)];
/// - `<TestCondition name="C" script="S,F"/>`: the same, S and F only;
/// - `<TestHasKey name="H" key="k"/>`: SUCCESS if `k` resolves in the node's blackboard.
/// The tick counters never reset, not even on halt. With `recorder` null nothing is recorded
/// (benchmarks use them that way).
void registerTestLeaves(NodeFactory& factory, TestEventRecorder* recorder);

}  // namespace adaptive_bt
