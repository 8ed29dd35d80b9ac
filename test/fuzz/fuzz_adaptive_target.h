#pragma once

// The body of the adaptive-task fuzz target, shared with fuzz_corpus_test.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/shipped_plugins.h"
#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"

namespace abt_fuzz
{
/// Loads the input as a tree with the adaptive runtime installed (our plugins, no robot
/// resources, an in-memory experience store), so <AdaptiveTask> elements go through the
/// expander, the plugins' parameter checks and, when they load, the attempt loop. A fresh
/// runtime per input: instances created by one input must not leak into the next.
inline void adaptiveTaskInput(const uint8_t* data, size_t size)
{
  static const auto catalog = []
  {
    auto c = std::make_shared<adaptive_bt::PluginCatalog>();
    adaptive_bt::addShippedPlugins(*c);
    return c;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    adaptive_bt::AdaptiveRuntime runtime(nullptr, catalog,
                                         std::make_shared<adaptive_bt::SqliteExperienceStore>(":memory:"));
    adaptive_bt::NodeFactory factory;
    runtime.install(factory);
    adaptive_bt::registerTestLeaves(factory, nullptr);
    adaptive_bt::Tree tree = factory.createTreeFromText(text);
    // A tree that never yields is cut by the wake-up budget; its warning is expected here.
    tree.setLogSink(nullptr);
    for (int i = 0; i < 8; ++i)
      tree.tickExactlyOnce();
    tree.tickOnce();
    tree.haltTree();
  }
  catch (const std::exception&)
  {
  }
}

}  // namespace abt_fuzz
