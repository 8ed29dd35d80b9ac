// bt_run: load a BehaviorTree.CPP-v4 XML tree and run it (contract: ARCHITECTURE.md §7).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "adaptive_bt/adaptive_runtime.h"
#include "adaptive_bt/core/document_models.h"
#include "adaptive_bt/core/factory.h"
#include "adaptive_bt/core/test_leaves.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/shipped_plugin_parameters.h"
#ifdef ADAPTIVE_BT_WITH_PLUGINS
#include "adaptive_bt/plugin_loader.h"
#else
#include "adaptive_bt/shipped_plugins.h"
#endif

namespace
{
using namespace adaptive_bt;

constexpr int kExitOk = 0;
constexpr int kExitTickError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitTickCap = 3;
constexpr int kDefaultTickCap = 10000;

const char* const kUsage =
    "usage: bt_run [--plugins NAME,...] [--steps S] [--trace] FILE.xml\n"
    "       bt_run [--plugins NAME,...] --bench-ticks N FILE.xml\n"
    "       bt_run [--plugins NAME,...] --bench-load N FILE.xml\n"
    "       bt_run [--plugins NAME,...] --expand FILE.xml\n"
    "       bt_run [--plugins NAME,...] --models\n"
    "       bt_run [--plugins NAME,...] --write-models FILE.xml...\n"
    "  (any form also takes --experience DB: record adaptive tasks' attempts into an experience store)\n"
    "\n"
    "  --steps S        comma-separated steps: t (tickExactlyOnce), T (tickOnce), sleep:MS,\n"
    "                   set:KEY=true|false (bool on the root blackboard), halt (haltTree)\n"
    "                   without --steps: T until the root is not RUNNING, at most 10000 ticks\n"
    "  --trace          one line per step on stdout: 'tick N -> STATUS | EVENTS'\n"
    "  --bench-ticks N  5 batches of N root ticks; prints 'ns_per_tick X' (median batch)\n"
    "  --bench-load N   5 batches of N parse+instantiate; prints 'us_per_load X' (median batch)\n"
    "  --expand FILE    prints the tree with adaptive tasks expanded into engine nodes\n"
    "  --models         prints the TreeNodesModel XML of every registered node and of <AdaptiveTask>\n"
    "                   and its elements (Groot2)\n"
    "  --write-models   writes into each FILE the TreeNodesModel of the nodes it uses (Groot2),\n"
    "                   replacing the one it has; the rest of the file stays as it is\n"
    "  --plugins LIST   loads node libraries by lookup name first (e.g. my_pkg/MyNodes); 'shipped'\n"
    "                   stands for every node library adaptive_bt ships\n"
    "exit status: 0 run completed, 1 a tick threw, 2 bad arguments or a tree that does not load,\n"
    "             3 the 10000-tick cap was reached\n";

struct Step
{
  enum Kind
  {
    TICK_EXACTLY_ONCE,
    TICK_ONCE,
    SLEEP,
    SET,
    HALT
  } kind;
  long sleep_ms = 0;
  std::string key;
  bool value = false;
};

struct Options
{
  std::vector<Step> steps;
  bool has_steps = false;
  bool trace = false;
  bool models = false;
  bool write_models = false;
  bool expand = false;
  long bench_ticks = 0;
  long bench_load = 0;
  std::vector<std::string> plugins;
  std::string experience;
  std::string file;
  std::vector<std::string> model_files;  ///< --write-models
};

[[noreturn]] void usageError(const std::string& message)
{
  std::cerr << "bt_run: " << message << "\n\n" << kUsage;
  std::exit(kExitUsage);
}

long parsePositive(const std::string& text, const std::string& what)
{
  try
  {
    size_t used = 0;
    const long v = std::stol(text, &used);
    if (used != text.size() || v <= 0)
      throw std::invalid_argument(text);
    return v;
  }
  catch (const std::exception&)
  {
    usageError(what + " must be a positive integer, got '" + text + "'");
  }
}

std::vector<Step> parseSteps(const std::string& text)
{
  std::vector<Step> steps;
  for (StringView piece : splitString(text, ','))
  {
    const std::string p(trim(piece));
    Step s {};
    if (p == "t")
      s.kind = Step::TICK_EXACTLY_ONCE;
    else if (p == "T")
      s.kind = Step::TICK_ONCE;
    else if (p == "halt")
      s.kind = Step::HALT;
    else if (p.rfind("sleep:", 0) == 0)
    {
      s.kind = Step::SLEEP;
      const std::string ms = p.substr(6);
      try
      {
        size_t used = 0;
        s.sleep_ms = std::stol(ms, &used);
        if (used != ms.size() || s.sleep_ms < 0)
          throw std::invalid_argument(ms);
      }
      catch (const std::exception&)
      {
        usageError("step '" + p + "': sleep needs a number of milliseconds >= 0, e.g. sleep:100");
      }
    }
    else if (p.rfind("set:", 0) == 0)
    {
      s.kind = Step::SET;
      const std::string body = p.substr(4);
      const size_t eq = body.find('=');
      if (eq == std::string::npos || eq == 0)
        usageError("step '" + p + "': expected set:KEY=true or set:KEY=false");
      s.key = body.substr(0, eq);
      const std::string v = body.substr(eq + 1);
      if (v == "true")
        s.value = true;
      else if (v == "false")
        s.value = false;
      else
        usageError("step '" + p + "': the value must be true or false, got '" + v + "'");
    }
    else
    {
      usageError("unknown step '" + p + "'; expected t, T, sleep:MS, set:KEY=true|false or halt");
    }
    steps.push_back(s);
  }
  return steps;
}

Options parseArgs(int argc, char** argv)
{
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto next = [&](const char* what) -> std::string
    {
      if (i + 1 >= argc)
        usageError(std::string(a) + " needs " + what);
      return argv[++i];
    };
    if (a == "--steps")
    {
      o.steps = parseSteps(next("a list of steps"));
      o.has_steps = true;
    }
    else if (a == "--trace")
      o.trace = true;
    else if (a == "--models")
      o.models = true;
    else if (a == "--write-models")
      o.write_models = true;
    else if (a == "--expand")
      o.expand = true;
    else if (a == "--bench-ticks")
      o.bench_ticks = parsePositive(next("a number of ticks"), "--bench-ticks");
    else if (a == "--bench-load")
      o.bench_load = parsePositive(next("a number of loads"), "--bench-load");
    else if (a == "--experience")
      o.experience = next("the path of an experience store");
    else if (a == "--plugins")
    {
      const std::string list = next("a comma-separated list of lookup names");
      for (StringView p : splitString(list, ','))
        if (!trim(p).empty())
          o.plugins.emplace_back(trim(p));
    }
    else if (a == "-h" || a == "--help")
    {
      std::cout << kUsage;
      std::exit(kExitOk);
    }
    else if (!a.empty() && a[0] == '-')
      usageError("unknown option '" + a + "'");
    else
      positional.push_back(a);
  }
  const int modes =
      int(o.models) + int(o.write_models) + int(o.expand) + int(o.bench_ticks > 0) + int(o.bench_load > 0);
  if (modes > 1)
    usageError("--models, --write-models, --expand, --bench-ticks and --bench-load exclude each other");
  if (o.write_models)
  {
    if (positional.empty())
      usageError("--write-models needs one or more tree files");
    if (o.has_steps || o.trace)
      usageError("--steps and --trace do not combine with --write-models");
    o.model_files = positional;
    return o;
  }
  if (o.models)
  {
    if (!positional.empty())
      usageError("--models takes no file");
    return o;
  }
  if (positional.size() != 1)
    usageError(positional.empty() ? "no tree file given" : "more than one tree file given");
  o.file = positional.front();
  if ((o.bench_ticks > 0 || o.bench_load > 0 || o.expand) && (o.has_steps || o.trace))
    usageError("--steps and --trace do not combine with --bench-*, --expand");
  return o;
}

std::string readFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw LoadError(path, 0, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int benchTicks(const NodeFactory& factory, const std::string& file, long n)
{
  Tree tree = factory.createTreeFromFile(file);
  std::vector<double> batches;
  for (int b = 0; b < 5; ++b)
  {
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < n; ++i)
      tree.tickExactlyOnce();
    const auto t1 = std::chrono::steady_clock::now();
    batches.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
  }
  std::printf("ns_per_tick %.1f\n", median(batches));
  return kExitOk;
}

int benchLoad(const NodeFactory& factory, const std::string& file, long n)
{
  const std::string text = readFile(file);
  factory.createTreeFromText(text, nullptr, file);  // fail early, outside the timing
  std::vector<double> batches;
  for (int b = 0; b < 5; ++b)
  {
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < n; ++i)
    {
      Tree tree = factory.createTreeFromText(text, nullptr, file);
      (void)tree;
    }
    const auto t1 = std::chrono::steady_clock::now();
    batches.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / double(n));
  }
  std::printf("us_per_load %.1f\n", median(batches));
  return kExitOk;
}

/// Rewrites each file's TreeNodesModel from what it uses; says per file what it did.
int writeModels(const NodeFactory& factory, const std::vector<std::string>& files)
{
  for (const std::string& file : files)
  {
    const std::string text = readFile(file);
    const XmlElement model = documentNodesModel(factory, parseXml(text, file));
    const std::string updated = withTreeNodesModel(text, model, file);
    if (updated == text)
    {
      std::cout << file << ": model up to date (" << model.children.size() << " entries)\n";
      continue;
    }
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << updated;
    out.close();
    if (!out)
      throw RuntimeError(file + ": cannot write the refreshed model into the file");
    std::cout << file << ": model written (" << model.children.size() << " entries)\n";
  }
  return kExitOk;
}

int run(const NodeFactory& factory, TestEventRecorder& recorder, const Options& o)
{
  Tree tree;
  try
  {
    tree = factory.createTreeFromFile(o.file);
  }
  catch (const std::exception& ex)
  {
    if (o.trace)
      std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
    std::cerr << "bt_run: " << ex.what() << std::endl;
    return kExitUsage;
  }

  long ticks = 0;
  NodeStatus last = NodeStatus::IDLE;
  const auto tick = [&](bool exactly_once) -> bool
  {
    try
    {
      last = exactly_once ? tree.tickExactlyOnce() : tree.tickOnce();
      ++ticks;
    }
    catch (const std::exception& ex)
    {
      ++ticks;
      if (o.trace)
        std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
      std::cerr << "bt_run: tick " << ticks << " threw: " << ex.what() << std::endl;
      return false;
    }
    if (o.trace)
      std::cout << "tick " << ticks << " -> " << toStr(last) << " | " << recorder.take() << "\n";
    return true;
  };

  if (!o.has_steps)
  {
    while (ticks < kDefaultTickCap)
    {
      if (!tick(false))
        return kExitTickError;
      if (last != NodeStatus::RUNNING)
        break;
    }
    if (!o.trace)
      std::cout << toStr(last) << " after " << ticks << " ticks" << std::endl;
    std::cout.flush();
    return last == NodeStatus::RUNNING ? kExitTickCap : kExitOk;
  }

  for (const Step& s : o.steps)
  {
    switch (s.kind)
    {
      case Step::TICK_EXACTLY_ONCE:
      case Step::TICK_ONCE:
        if (!tick(s.kind == Step::TICK_EXACTLY_ONCE))
          return kExitTickError;
        break;
      case Step::SLEEP:
        try
        {
          tree.sleep(std::chrono::milliseconds(s.sleep_ms));
        }
        catch (const std::exception& ex)
        {
          if (o.trace)
            std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
          std::cerr << "bt_run: during sleep: " << ex.what() << std::endl;
          return kExitTickError;
        }
        if (o.trace)
          std::cout << "sleep " << s.sleep_ms << " ms | events during sleep: " << recorder.take() << "\n";
        break;
      case Step::SET:
        tree.rootBlackboard()->set(s.key, s.value);
        if (o.trace)
          std::cout << "set " << s.key << " := " << (s.value ? "true" : "false") << "\n";
        break;
      case Step::HALT:
        try
        {
          tree.haltTree();
        }
        catch (const std::exception& ex)
        {
          if (o.trace)
            std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
          std::cerr << "bt_run: haltTree() threw: " << ex.what() << std::endl;
          return kExitTickError;
        }
        if (o.trace)
          std::cout << "haltTree() | " << recorder.take() << "\n";
        break;
    }
  }
  if (!o.trace)
    std::cout << toStr(last) << " after " << ticks << " ticks" << std::endl;
  std::cout.flush();
  return kExitOk;
}
}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
#ifdef ADAPTIVE_BT_WITH_PLUGINS
  // Declared before the factory so it outlives it and every tree.
  PluginLoader plugins;
#endif
  // Adaptive tasks (<AdaptiveTask>): every plugin, ours included, through pluginlib (the
  // ROS-free build has only ours, in-process). Their events go to stderr as JSON lines (stdout
  // carries only the contract's output).
  auto catalog = std::make_shared<PluginCatalog>();
#ifdef ADAPTIVE_BT_WITH_PLUGINS
  plugins.installInto(*catalog);
  declareShippedPluginParameters(*catalog);  // for the models of <AdaptiveTask>'s elements
#else
  addShippedPlugins(*catalog);
#endif
  std::shared_ptr<ExperienceStore> store;
  if (!options.experience.empty())
  {
    try
    {
      store = std::make_shared<SqliteExperienceStore>(options.experience);
    }
    catch (const std::exception& ex)
    {
      std::cerr << "bt_run: " << ex.what() << std::endl;
      return kExitUsage;
    }
  }
  AdaptiveRuntime runtime(std::make_shared<ResourceRegistry>(), catalog, store);
  runtime.setEventSink([](const RuntimeEvent& e) { std::cerr << "[adaptive_bt] " << e.toJson() << "\n"; });
  NodeFactory factory;
  runtime.install(factory);
  TestEventRecorder recorder;
  registerTestLeaves(factory, options.trace ? &recorder : nullptr);

  try
  {
    std::vector<std::string> libraries;
    for (const auto& name : options.plugins)
    {
      if (name != "shipped")
      {
        libraries.push_back(name);
        continue;
      }
      for (const auto& shipped : shippedNodeLibraryNames())
        if (shipped != "adaptive_bt/TestLeavesLibrary")  // bt_run registers the test leaves itself
          libraries.push_back(shipped);
    }
    for (const auto& name : libraries)
    {
#ifdef ADAPTIVE_BT_WITH_PLUGINS
      plugins.loadNodeLibrary(name, factory);
#else
      // The ROS-free build has no pluginlib: only the node libraries we ship, in-process.
      std::shared_ptr<NodeLibrary> library = createShippedNodeLibrary(name);
      if (!library)
        throw RuntimeError("cannot load node library '" + name +
                           "': this build of bt_run has no pluginlib (ROS-free build), only the node libraries "
                           "shipped with adaptive_bt");
      library->registerNodes(factory, name);
      factory.addKeepAlive(library);
#endif
    }
    if (options.models)
    {
      std::cout << factory.treeNodesModelXml(true);
      return kExitOk;
    }
    if (options.write_models)
      return writeModels(factory, options.model_files);
    if (options.expand)
    {
      std::cout << factory.expandToXml(readFile(options.file), options.file);
      return kExitOk;
    }
    if (options.bench_ticks > 0)
      return benchTicks(factory, options.file, options.bench_ticks);
    if (options.bench_load > 0)
      return benchLoad(factory, options.file, options.bench_load);
  }
  catch (const LoadError& ex)
  {
    if (options.trace)
      std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
    std::cerr << "bt_run: " << ex.what() << std::endl;
    return kExitUsage;
  }
  catch (const std::exception& ex)
  {
    if (options.trace)
      std::cout << "EXCEPTION: " << ex.what() << " | events: " << recorder.take() << std::endl;
    std::cerr << "bt_run: " << ex.what() << std::endl;
    // A benchmark tick that throws is a tick error; anything else here is a load problem.
    return options.bench_ticks > 0 && dynamic_cast<const NodeExecutionError*>(&ex) ? kExitTickError : kExitUsage;
  }
  return run(factory, recorder, options);
}
