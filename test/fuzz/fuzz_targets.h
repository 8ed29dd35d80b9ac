#pragma once

// The bodies of the fuzz targets, shared with fuzz_corpus_test so `make test` replays every
// saved input (seeds and past crashes) through exactly the code the fuzzer ran.

#include <cstddef>
#include <cstdint>
#include <string>

#include "adaptive_bt/core/blackboard.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/script.h"
#include "adaptive_bt/core/test_leaves.h"

namespace abt_fuzz
{
/// Loads the input as a tree; if it loads, ticks it a few times and halts it. Load and tick
/// errors are expected (exceptions); crashes, sanitizer reports and hangs are not.
inline void xmlLoaderInput(const uint8_t* data, size_t size)
{
  static adaptive_bt::NodeFactory* factory = []
  {
    auto* f = new adaptive_bt::NodeFactory;
    adaptive_bt::registerTestLeaves(*f, nullptr);
    return f;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    adaptive_bt::Tree tree = factory->createTreeFromText(text);
    // A tree that never yields is cut by the wake-up budget; its warning is expected here.
    tree.setLogSink(nullptr);
    for (int i = 0; i < 4; ++i)
      tree.tickExactlyOnce();
    tree.tickOnce();
    tree.haltTree();
  }
  catch (const std::exception&)
  {
  }
}

/// Parses the input as a script; if it parses, evaluates it on a small blackboard.
inline void scriptParserInput(const uint8_t* data, size_t size)
{
  static const adaptive_bt::ScriptingEnums enums { { "RED", 1 }, { "GREEN", 2 } };
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
    const adaptive_bt::Script script = adaptive_bt::Script::parse(text);
    auto bb = adaptive_bt::Blackboard::create();
    bb->set("x", 1);
    bb->set("y", 2.5);
    bb->set("s", std::string("text"));
    bb->set("flag", true);
    script.evaluate({ bb.get(), &enums });
  }
  catch (const std::exception&)
  {
  }
}
}  // namespace abt_fuzz
