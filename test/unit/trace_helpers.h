#pragma once

// Runs a tree with the scripted test leaves and returns the same trace lines `bt_run --trace`
// prints, so a test can state a BehaviorTree.CPP trace verbatim.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/test_leaves.h"

namespace abt_test
{
using namespace adaptive_bt;

inline std::string wrapMain(const std::string& body)
{
  return "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\"><BehaviorTree ID=\"Main\">" + body +
         "</BehaviorTree></root>";
}

struct TraceRunner
{
  explicit TraceRunner(std::shared_ptr<const Clock> clock = nullptr)
  {
    registerTestLeaves(factory, &recorder);
    if (clock)
      factory.setClock(std::move(clock));
  }

  void load(const std::string& xml)
  {
    tree = factory.createTreeFromText(xml);
    recorder.take();
  }

  /// Steps as in bt_run: t, T, halt, set:K=true|false, sleep:MS (sleep advances a ManualClock
  /// when the runner has one, else sleeps for real).
  std::vector<std::string> run(const std::string& steps)
  {
    std::vector<std::string> out;
    for (StringView s : splitString(steps, ','))
    {
      const std::string step(s);
      if (step == "t" || step == "T")
      {
        const NodeStatus st = step == "t" ? tree.tickExactlyOnce() : tree.tickOnce();
        ++ticks;
        out.push_back("tick " + std::to_string(ticks) + " -> " + toStr(st) + " | " + recorder.take());
      }
      else if (step == "halt")
      {
        tree.haltTree();
        out.push_back("haltTree() | " + recorder.take());
      }
      else if (step.rfind("set:", 0) == 0)
      {
        const auto eq = step.find('=');
        const std::string key = step.substr(4, eq - 4);
        const bool value = step.substr(eq + 1) == "true";
        tree.rootBlackboard()->set(key, value);
        out.push_back("set " + key + " := " + (value ? "true" : "false"));
      }
      else if (step.rfind("sleep:", 0) == 0)
      {
        const long ms = std::stol(step.substr(6));
        if (manual)
        {
          manual->advance(std::chrono::milliseconds(ms));
          tree.timers().fireDue();
        }
        else
        {
          tree.sleep(std::chrono::milliseconds(ms));
        }
        out.push_back("sleep " + std::to_string(ms) + " ms | events during sleep: " + recorder.take());
      }
    }
    return out;
  }

  NodeFactory factory;
  TestEventRecorder recorder;
  Tree tree;
  ManualClock* manual = nullptr;
  long ticks = 0;
};

/// A runner on a simulated clock: sleep:MS advances time instantly and deterministically.
struct ManualTraceRunner : TraceRunner
{
  ManualTraceRunner() : TraceRunner(makeClock())
  {
    manual = const_cast<ManualClock*>(static_cast<const ManualClock*>(factory.clock().get()));
  }
  static std::shared_ptr<const Clock> makeClock() { return std::make_shared<ManualClock>(); }
};

inline std::vector<std::string> lines(std::initializer_list<const char*> l)
{
  return std::vector<std::string>(l.begin(), l.end());
}

}  // namespace abt_test
