// Google Benchmark programs for the engine. The bench trees are the three of
// shared/design/bench_trees (the same ones `make bench` feeds to bt_run --bench-*).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/script.h"
#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/core/xml_document.h"

using namespace adaptive_bt;

namespace
{
std::string readTree(const std::string& name)
{
  std::ifstream in(std::string(ABT_BENCH_TREES_DIR) + "/" + name);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

NodeFactory& factory()
{
  static NodeFactory* f = []
  {
    auto* nf = new NodeFactory;
    registerTestLeaves(*nf, nullptr);
    return nf;
  }();
  return *f;
}

void tickTree(benchmark::State& state, const std::string& file)
{
  Tree tree = factory().createTreeFromText(readTree(file));
  for (auto _ : state)
    benchmark::DoNotOptimize(tree.tickExactlyOnce());
}
}  // namespace

static void BM_TickFlatSequence100(benchmark::State& state)
{
  tickTree(state, "flat_sequence_100.xml");
}
BENCHMARK(BM_TickFlatSequence100);

static void BM_TickReactive10Conditions(benchmark::State& state)
{
  tickTree(state, "reactive_10_conditions.xml");
}
BENCHMARK(BM_TickReactive10Conditions);

static void BM_LoadHierarchical1000(benchmark::State& state)
{
  const std::string text = readTree("hierarchical_1000.xml");
  for (auto _ : state)
  {
    Tree tree = factory().createTreeFromText(text);
    benchmark::DoNotOptimize(tree.rootNode());
  }
}
BENCHMARK(BM_LoadHierarchical1000)->Unit(benchmark::kMicrosecond);

static void BM_ParseXmlHierarchical1000(benchmark::State& state)
{
  // The XML reading alone (text to elements), the first part of BM_LoadHierarchical1000.
  const std::string text = readTree("hierarchical_1000.xml");
  for (auto _ : state)
    benchmark::DoNotOptimize(parseXml(text, "hierarchical_1000.xml"));
}
BENCHMARK(BM_ParseXmlHierarchical1000)->Unit(benchmark::kMicrosecond);

static void BM_PreconditionScriptTick(benchmark::State& state)
{
  // The strategy-database pattern: a Precondition per strategy, evaluated on every tick.
  Tree tree = factory().createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence>
      <Script code="strategy:=2"/>
      <Precondition if="strategy==1" else="SUCCESS"><AlwaysSuccess/></Precondition>
      <Precondition if="strategy==2" else="SUCCESS"><AlwaysSuccess/></Precondition>
    </Sequence></BehaviorTree></root>)");
  for (auto _ : state)
    benchmark::DoNotOptimize(tree.tickExactlyOnce());
}
BENCHMARK(BM_PreconditionScriptTick);

static void BM_ScriptParse(benchmark::State& state)
{
  for (auto _ : state)
    benchmark::DoNotOptimize(Script::parse("a := b * 2 + 1; c := a > 3 && d == 'x' ? 1 : 2"));
}
BENCHMARK(BM_ScriptParse);

BENCHMARK_MAIN();
