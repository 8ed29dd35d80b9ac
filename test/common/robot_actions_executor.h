#pragma once

// A TaskExecutor over a given ResourceRegistry with the generic robot actions
// (adaptive_bt/RobotActionsLibrary) and the shipped plugins, for tests that run one tree of
// robot actions on fake or ROS interfaces and look at the goal's result and events.
#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/executor/task_executor.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/shipped_plugins.h"

namespace abt_test
{
struct RobotActionsExecutor
{
  std::shared_ptr<adaptive_bt::ResourceRegistry> resources;
  std::shared_ptr<adaptive_bt::NodeFactory> factory = std::make_shared<adaptive_bt::NodeFactory>();
  std::shared_ptr<adaptive_bt::PluginCatalog> catalog = std::make_shared<adaptive_bt::PluginCatalog>();
  std::shared_ptr<adaptive_bt::AdaptiveRuntime> runtime;
  std::shared_ptr<adaptive_bt::NodeLibrary> library =
      adaptive_bt::createShippedNodeLibrary("adaptive_bt/RobotActionsLibrary");
  std::unique_ptr<adaptive_bt::TaskExecutor> executor;
  std::vector<adaptive_bt::RuntimeEvent> events;

  /// `main_tree`: the body of the document's only tree, "Main".
  RobotActionsExecutor(std::shared_ptr<adaptive_bt::ResourceRegistry> r, const std::string& main_tree)
      : resources(std::move(r))
  {
    adaptive_bt::addShippedPlugins(*catalog);
    runtime = std::make_shared<adaptive_bt::AdaptiveRuntime>(
        resources, catalog, std::make_shared<adaptive_bt::SqliteExperienceStore>(":memory:"));
    runtime->install(*factory);
    library->registerNodes(*factory, "adaptive_bt/RobotActionsLibrary", *resources);
    adaptive_bt::TreeDocument doc;
    doc.text = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)" + main_tree + "</BehaviorTree></root>";
    doc.name = "actions.xml";
    executor = std::make_unique<adaptive_bt::TaskExecutor>(runtime, factory, doc, resources);
    executor->setEventListener([this](const adaptive_bt::RuntimeEvent& e) { events.push_back(e); });
  }

  /// The first event whose type reads `type` ("node_failed"), or null.
  const adaptive_bt::RuntimeEvent* firstEvent(const std::string& type) const
  {
    for (const adaptive_bt::RuntimeEvent& e : events)
      if (toStr(e.type) == type)
        return &e;
    return nullptr;
  }
};

}  // namespace abt_test
