#include "adaptive_bt/adaptive_runtime.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "adaptive_bt/core/xml_document.h"

namespace adaptive_bt
{
namespace
{
double secondsOf(const TreeNode& node)
{
  const Clock* c = node.clock();
  return c ? std::chrono::duration<double>(c->now()).count() : 0.0;
}

std::string jsonEscape(const std::string& s)
{
  std::string out;
  out.reserve(s.size() + 2);
  for (char ch : s)
  {
    switch (ch)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", ch);
          out += buf;
        }
        else
          out += ch;
    }
  }
  return out;
}

std::string jsonNumber(double v)
{
  if (!std::isfinite(v))
    return "null";
  return formatDouble(v);
}

std::string q(const std::string& s)
{
  return "\"" + jsonEscape(s) + "\"";
}

bool isIdentifier(const std::string& s)
{
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
    return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

XmlElement element(const std::string& tag, const XmlElement& origin,
                   std::vector<std::pair<std::string, std::string>> attributes = {})
{
  XmlElement e;
  e.tag = tag;
  e.file = origin.file;
  e.line = origin.line;
  e.attributes = std::move(attributes);
  return e;
}

}  // namespace

const char* toStr(RuntimeEvent::Type type)
{
  switch (type)
  {
    case RuntimeEvent::Type::TASK_STARTED:
      return "task_started";
    case RuntimeEvent::Type::STRATEGY_SELECTED:
      return "strategy_selected";
    case RuntimeEvent::Type::SELECTION_FAILED:
      return "selection_failed";
    case RuntimeEvent::Type::ATTEMPT_ENDED:
      return "attempt_ended";
    case RuntimeEvent::Type::TASK_ENDED:
      return "task_ended";
  }
  return "?";
}

std::string RuntimeEvent::toJson() const
{
  std::ostringstream o;
  o << "{\"event\":" << q(toStr(type)) << ",\"task\":" << q(task) << ",\"time_s\":" << jsonNumber(time_s)
    << ",\"attempt\":" << attempt_index << ",\"counted_attempts\":" << counted_attempts;
  if (type == Type::STRATEGY_SELECTED || type == Type::SELECTION_FAILED)
  {
    o << ",\"strategy\":" << q(selection.strategy) << ",\"parameter\":" << jsonNumber(selection.parameter)
      << ",\"why\":" << q(selection.reason) << ",\"candidates\":[";
    for (size_t i = 0; i < selection.assessments.size(); ++i)
    {
      const auto& a = selection.assessments[i];
      o << (i ? "," : "") << "{\"strategy\":" << q(a.strategy) << ",\"feasible\":" << (a.feasible ? "true" : "false")
        << ",\"t_est_s\":" << jsonNumber(a.t_est_s) << ",\"samples\":" << a.samples;
      if (!a.limiting_joint.empty())
        o << ",\"limiting_joint\":" << q(a.limiting_joint) << ",\"effort_nm\":" << jsonNumber(a.effort_nm)
          << ",\"limit_nm\":" << jsonNumber(a.limit_nm);
      if (!a.note.empty())
        o << ",\"note\":" << q(a.note);
      o << "}";
    }
    o << "]";
  }
  if (type == Type::ATTEMPT_ENDED)
  {
    const auto& r = attempt.record;
    o << ",\"strategy\":" << q(r.strategy) << ",\"parameter\":" << jsonNumber(r.parameter)
      << ",\"outcome\":" << q(toStr(r.outcome)) << ",\"ended_by\":" << q(r.ended_by) << ",\"reason\":" << q(r.reason)
      << ",\"cause\":" << q(toStr(r.cause)) << ",\"start_state\":" << jsonNumber(r.start_state)
      << ",\"end_state\":" << jsonNumber(r.end_state) << ",\"duration_s\":" << jsonNumber(r.duration_s)
      << ",\"samples\":" << attempt.sample_count;
    if (attempt.counted_decided)
      o << ",\"counted\":" << (attempt.counted ? "true" : "false");
    else
      o << ",\"counted\":null";
  }
  if (type == Type::TASK_ENDED)
    o << ",\"success\":" << (success ? "true" : "false");
  if (!reason.empty() && type != Type::STRATEGY_SELECTED && type != Type::SELECTION_FAILED &&
      type != Type::ATTEMPT_ENDED)
    o << ",\"reason\":" << q(reason);
  o << "}";
  return o.str();
}

//------------------------------------------------------------------------------------ Impl

struct AdaptiveRuntime::Impl
{
  template <typename T>
  struct Instance
  {
    std::shared_ptr<T> plugin;
    std::string type;
    ParameterMap params;
  };

  struct TaskSpec
  {
    std::string name;
    int max_attempts = 5;
    int max_total_attempts = 100;
    std::vector<std::string> strategies;
    std::vector<std::string> task_conditions;
    std::vector<std::string> strategy_conditions;
    std::vector<std::string> own_conditions;  // the strategies' own, "<strategy>.<name>"
    std::string selector;
    std::string estimator;
    double window_lo = 0.0;
    double window_hi = 0.0;
    double bin_width = 0.05;
    std::string definition;  // the element as written, to tell a reload from a redefinition
    std::string where;       // file:line
    std::vector<std::string> joint_names;
  };

  struct Run
  {
    TaskReport report;
    std::vector<AttemptSummary> summaries;
    bool in_flight = false;
    AttemptRecord current;
    const Strategy* current_strategy = nullptr;
    double attempt_start_s = 0.0;
    bool task_done = false;
    bool condition_fired = false;
    bool strategy_finished = false;
    bool aborted = false;
    // An attempt ended by a STRATEGY_SWITCH-cause condition counts only if the next attempt
    // uses the same strategy again; decided at the next selection or at the task's end.
    int pending_switch_index = -1;
    int64_t pending_switch_id = 0;
    // Joint-name -> index into the reading, rebuilt when the reading's names change.
    std::vector<std::string> reading_names;
    std::vector<int> reading_index;
  };

  std::shared_ptr<const ResourceRegistry> resources;
  std::shared_ptr<const PluginCatalog> catalog;
  std::shared_ptr<ExperienceStore> store;
  NodeFactory* factory = nullptr;
  RuntimeOptions options;
  std::function<void(const RuntimeEvent&)> sink;
  std::map<std::string, std::optional<double>> known_initial;

  std::map<std::string, Instance<Strategy>> strategies;
  std::map<std::string, Instance<Condition>> conditions;
  std::map<std::string, Instance<StrategySelector>> selectors;
  std::map<std::string, Instance<TaskStateEstimator>> estimators;
  std::set<std::string> strategies_with_nodes;

  std::map<std::string, TaskSpec> tasks;
  std::map<std::string, Run> runs;

  void emit(RuntimeEvent ev)
  {
    if (sink)
      sink(ev);
  }

  const TaskSpec& spec(const std::string& task) const
  {
    auto it = tasks.find(task);
    if (it == tasks.end())
      throw RuntimeError("adaptive task '" + task + "' is not defined (no <AdaptiveTask name=\"" + task +
                         "\"> was loaded)");
    return it->second;
  }

  Condition& condition(const std::string& name) const
  {
    auto it = conditions.find(name);
    if (it == conditions.end())
      throw RuntimeError("no condition instance named '" + name + "'");
    return *it->second.plugin;
  }

  //---------------------------------------------------------------------------- instances
  template <typename T>
  std::string kindOf() const
  {
    if constexpr (std::is_same_v<T, Strategy>)
      return "strategy";
    else if constexpr (std::is_same_v<T, Condition>)
      return "condition";
    else if constexpr (std::is_same_v<T, StrategySelector>)
      return "selector";
    else
      return "estimator";
  }
  template <typename T>
  std::string baseClassOf() const
  {
    if constexpr (std::is_same_v<T, Strategy>)
      return "adaptive_bt::Strategy";
    else if constexpr (std::is_same_v<T, Condition>)
      return "adaptive_bt::Condition";
    else if constexpr (std::is_same_v<T, StrategySelector>)
      return "adaptive_bt::StrategySelector";
    else
      return "adaptive_bt::TaskStateEstimator";
  }
  template <typename T>
  std::map<std::string, Instance<T>>& instancesOf()
  {
    if constexpr (std::is_same_v<T, Strategy>)
      return strategies;
    else if constexpr (std::is_same_v<T, Condition>)
      return conditions;
    else if constexpr (std::is_same_v<T, StrategySelector>)
      return selectors;
    else
      return estimators;
  }

  template <typename T>
  void add(const std::string& name, std::shared_ptr<T> plugin, const std::string& type, const ParameterMap& params)
  {
    if (!plugin)
      throw LogicError("add" + kindOf<T>() + "('" + name + "'): null plugin");
    auto& map = instancesOf<T>();
    if (map.count(name))
      throw LogicError("a " + kindOf<T>() + " named '" + name + "' already exists");
    if (!plugin->isInitialized())
      plugin->initialize(name, type, params, *resources);
    map[name] = { plugin, type, params };
  }

  /// The instance a plugin element names: an existing one, or a new one from `type`.
  template <typename T>
  T& resolve(const XmlElement& e, const std::string& name, const std::string* type,
             const std::map<std::string, std::string>& param_values)
  {
    auto& map = instancesOf<T>();
    auto it = map.find(name);
    if (it != map.end())
    {
      if (type && *type != it->second.type)
        throw LoadError(e.fileName(), e.line,
                        kindOf<T>() + " '" + name + "' already exists with type " + it->second.type + ", not " + *type);
      if (!param_values.empty() && param_values != it->second.params.values())
        throw LoadError(e.fileName(), e.line,
                        kindOf<T>() + " '" + name + "' already exists with other parameters (" +
                            it->second.params.toString() + "); give each configuration its own name");
      return *it->second.plugin;
    }
    if (!type)
      throw LoadError(e.fileName(), e.line,
                      "<" + e.tag + " name=\"" + name + "\"> names no existing " + kindOf<T>() +
                          " instance and has no type attribute; give type=\"pkg/ClassName\" (known: " +
                          joinList(catalog->names<T>(baseClassOf<T>())) + ")");
    std::shared_ptr<T> plugin;
    try
    {
      plugin = catalog->create<T>(*type, baseClassOf<T>());
      ParameterMap params(param_values);
      plugin->initialize(name, *type, params, *resources);
    }
    catch (const LoadError&)
    {
      throw;
    }
    catch (const std::exception& ex)
    {
      throw LoadError(e.fileName(), e.line, ex.what());
    }
    map[name] = { plugin, *type, ParameterMap(param_values) };
    return *plugin;
  }

  static std::string joinList(const std::vector<std::string>& v)
  {
    std::string out;
    for (const auto& s : v)
      out += (out.empty() ? "" : ", ") + s;
    return out.empty() ? std::string("none") : out;
  }

  //----------------------------------------------------------------------------- expansion
  XmlElement expand(const XmlElement& e, ExpansionContext& ctx);

  //------------------------------------------------------------------------------ the run
  Run& run(const std::string& task) { return runs[task]; }

  void beginTask(const std::string& task, double now_s)
  {
    const TaskSpec& s = spec(task);
    Run fresh;
    fresh.report.task = task;
    fresh.report.running = true;
    fresh.report.start_s = now_s;
    if (store)
    {
      store->declareTask(task, s.bin_width, s.joint_names);
      TrialScope scope {
        options.run, task, options.ablation, options.device_instance, options.seed, options.trial_index
      };
      fresh.report.trial_id = store->beginTrial(scope);
    }
    runs[task] = std::move(fresh);
    auto est = estimators.find(s.estimator);
    if (est != estimators.end())
      est->second.plugin->beginTrial(known_initial.count(task) ? known_initial[task] : std::nullopt);
    RuntimeEvent ev;
    ev.type = RuntimeEvent::Type::TASK_STARTED;
    ev.task = task;
    ev.time_s = now_s;
    emit(ev);
  }

  TaskState estimate(const TaskSpec& s) const
  {
    auto est = estimators.find(s.estimator);
    if (est == estimators.end())
    {
      // No estimator: the task is one unit of work, not started.
      TaskState unknown;
      unknown.value = 0.0;
      unknown.goal = 1.0;
      unknown.known = false;
      return unknown;
    }
    return est->second.plugin->estimate();
  }

  void decidePending(Run& r, bool counted)
  {
    if (r.pending_switch_index < 0)
      return;
    auto& rep = r.report.attempts[size_t(r.pending_switch_index)];
    rep.counted = counted;
    rep.counted_decided = true;
    if (counted)
      r.report.counted_attempts++;
    if (store && r.pending_switch_id > 0)
      store->recordAccounting(r.pending_switch_id, counted);
    r.pending_switch_index = -1;
    r.pending_switch_id = 0;
  }

  /// SelectStrategy: FAILURE (false) when no strategy is feasible or the attempts are used up.
  bool select(const std::string& task, double now_s, std::string& strategy_out, double& parameter_out)
  {
    const TaskSpec& s = spec(task);
    Run& r = run(task);
    if (!r.report.running)
      throw RuntimeError("SelectStrategy of task '" + task + "' ticked outside its AttemptLoop");
    auto sel = selectors.find(s.selector);
    if (sel == selectors.end())
      throw RuntimeError("adaptive task '" + task + "': selector '" + s.selector + "' does not exist");
    SelectionRequest req;
    req.task = task;
    req.state = estimate(s);
    for (const auto& name : s.strategies)
      req.candidates.push_back(strategies.at(name).plugin.get());
    req.store = store.get();
    req.view = { r.report.trial_id, options.include_earlier_trials };
    req.joint_names = s.joint_names;
    req.window_lo = s.window_lo;
    req.window_hi = s.window_hi;
    req.trial_attempts = r.summaries;
    Selection choice = sel->second.plugin->select(req);

    RuntimeEvent ev;
    ev.task = task;
    ev.time_s = now_s;
    ev.attempt_index = int(r.report.attempts.size());
    if (!choice.feasible)
    {
      decidePending(r, true);
      r.aborted = true;
      r.report.exit_reason = "no feasible strategy: " + choice.reason;
      ev.type = RuntimeEvent::Type::SELECTION_FAILED;
      ev.counted_attempts = r.report.counted_attempts;
      ev.selection = std::move(choice);
      emit(ev);
      return false;
    }
    if (std::find(s.strategies.begin(), s.strategies.end(), choice.strategy) == s.strategies.end())
      throw RuntimeError("selector '" + s.selector + "' chose '" + choice.strategy +
                         "', which is not a strategy of task '" + task + "'");
    if (r.pending_switch_index >= 0)
    {
      const bool same = r.report.attempts[size_t(r.pending_switch_index)].record.strategy == choice.strategy;
      decidePending(r, same);
    }
    if (r.report.counted_attempts >= s.max_attempts)
    {
      r.aborted = true;
      r.report.exit_reason = "attempts exhausted: " + std::to_string(r.report.counted_attempts) +
                             " counted attempts of " + std::to_string(s.max_attempts) + " allowed";
      ev.type = RuntimeEvent::Type::SELECTION_FAILED;
      ev.counted_attempts = r.report.counted_attempts;
      ev.selection = std::move(choice);
      ev.selection.reason = r.report.exit_reason;
      emit(ev);
      return false;
    }

    // The attempt starts.
    const Strategy* strategy = strategies.at(choice.strategy).plugin.get();
    r.in_flight = true;
    r.task_done = false;
    r.condition_fired = false;
    r.strategy_finished = false;
    r.current = AttemptRecord();
    r.current.trial_id = r.report.trial_id;
    r.current.attempt_index = int(r.report.attempts.size());
    r.current.task = task;
    r.current.strategy = choice.strategy;
    r.current.parameter = choice.parameter;
    r.current.params = strategies.at(choice.strategy).params.toString();
    r.current.start_state = req.state.value;
    r.current.started_at_s = now_s;
    r.current.joint_names = s.joint_names;
    r.current_strategy = strategy;
    r.attempt_start_s = now_s;
    for (const auto& c : s.task_conditions)
      conditions.at(c).plugin->resetForAttempt();
    for (const auto& c : s.strategy_conditions)
      conditions.at(c).plugin->resetForAttempt();
    for (const auto& c : s.own_conditions)
      conditions.at(c).plugin->resetForAttempt();
    strategy_out = choice.strategy;
    parameter_out = choice.parameter;

    ev.type = RuntimeEvent::Type::STRATEGY_SELECTED;
    ev.counted_attempts = r.report.counted_attempts;
    ev.selection = std::move(choice);
    emit(ev);
    return true;
  }

  void sample(const std::string& task, double now_s)
  {
    Run& r = run(task);
    if (!r.in_flight)
      return;
    const TaskSpec& s = spec(task);
    EffortSample sm;
    sm.t_s = now_s - r.attempt_start_s;
    sm.state = estimate(s).value;
    sm.effort_nm.assign(s.joint_names.size(), std::numeric_limits<double>::quiet_NaN());
    if (const JointStateSource* js = resources->find<JointStateSource>())
    {
      const JointStateReading& reading = js->latest();
      if (reading.received())
      {
        if (reading.names != r.reading_names)
        {
          r.reading_names = reading.names;
          r.reading_index.assign(s.joint_names.size(), -1);
          for (size_t j = 0; j < s.joint_names.size(); ++j)
          {
            auto it = std::find(reading.names.begin(), reading.names.end(), s.joint_names[j]);
            if (it != reading.names.end())
              r.reading_index[j] = int(it - reading.names.begin());
          }
        }
        for (size_t j = 0; j < s.joint_names.size(); ++j)
        {
          const int idx = r.reading_index[j];
          if (idx >= 0 && size_t(idx) < reading.effort_nm.size())
            sm.effort_nm[j] = reading.effort_nm[size_t(idx)];
        }
      }
    }
    // The largest effort ratio against the active strategy's safe limits.
    if (r.current_strategy)
      for (const auto& lim : r.current_strategy->effortLimits())
      {
        auto it = std::find(s.joint_names.begin(), s.joint_names.end(), lim.joint);
        if (it == s.joint_names.end())
          continue;
        const double e = sm.effort_nm[size_t(it - s.joint_names.begin())];
        if (std::isfinite(e))
          r.report.max_effort_ratio = std::max(r.report.max_effort_ratio, std::fabs(e) / lim.limit_nm);
      }
    r.current.samples.push_back(std::move(sm));
  }

  ConditionResult check(const std::string& task, const std::string& name, double now_s)
  {
    Run& r = run(task);
    Condition& c = condition(name);
    ConditionContext ctx;
    ctx.task = &task;
    ctx.active_strategy = r.current_strategy;
    ctx.now_s = now_s;
    ctx.attempt_elapsed_s = now_s - r.attempt_start_s;
    ConditionResult result = c.check(ctx);
    if (c.kind() == ConditionKind::STRATEGY && !result.satisfied && r.in_flight && !r.condition_fired)
    {
      r.condition_fired = true;
      r.current.outcome = AttemptOutcome::CONDITION_FIRED;
      r.current.ended_by = name;
      r.current.reason = result.reason.empty() ? "condition '" + name + "' failed" : result.reason;
      r.current.cause = c.reattemptCause();
    }
    if (c.kind() == ConditionKind::TASK && result.satisfied && r.in_flight && !result.reason.empty())
      r.current.reason = result.reason;
    return result;
  }

  void markDone(const std::string& task) { run(task).task_done = true; }

  bool checkDone(const std::string& task)
  {
    const TaskSpec& s = spec(task);
    Run& r = run(task);
    if (s.task_conditions.empty())
      r.task_done = true;  // no task conditions: the strategy succeeding completes the task
    if (r.task_done)
      return true;
    if (!r.condition_fired)
      r.strategy_finished = true;
    return false;
  }

  /// The attempt loop's child completed. Returns true when the loop must stop.
  bool endAttempt(const std::string& task, double now_s, bool child_succeeded)
  {
    const TaskSpec& s = spec(task);
    Run& r = run(task);
    if (r.in_flight)
    {
      AttemptRecord& a = r.current;
      a.end_state = estimate(s).value;
      a.duration_s = now_s - r.attempt_start_s;
      if (child_succeeded)
      {
        a.outcome = AttemptOutcome::TASK_COMPLETE;
        a.cause = ReattemptCause::COUNTED;
        if (a.reason.empty())
          a.reason = "task complete";
      }
      else if (r.condition_fired)
      {
        // outcome, ended_by, cause were set when the condition fired
      }
      else if (r.strategy_finished)
      {
        a.outcome = AttemptOutcome::STRATEGY_FINISHED;
        a.cause = ReattemptCause::NOT_COUNTED;
        a.reason = "the strategy finished its motion before the task was complete";
      }
      else
      {
        a.outcome = AttemptOutcome::STRATEGY_FAILED;
        a.cause = ReattemptCause::COUNTED;
        a.reason = "strategy '" + a.strategy + "' failed";
      }
      finishRecord(r, now_s);
    }
    else if (!child_succeeded && !r.aborted)
    {
      // The attempt failed before a strategy was selected (the setup failed).
      AttemptRecord a;
      a.trial_id = r.report.trial_id;
      a.attempt_index = int(r.report.attempts.size());
      a.task = task;
      a.start_state = a.end_state = estimate(s).value;
      a.outcome = AttemptOutcome::STRATEGY_FAILED;
      a.ended_by = "setup";
      a.reason = "the setup subtree failed";
      a.cause = ReattemptCause::COUNTED;
      a.started_at_s = now_s;
      a.joint_names = s.joint_names;
      r.current = std::move(a);
      r.in_flight = true;
      finishRecord(r, now_s);
    }

    if (child_succeeded)
    {
      endTask(task, now_s, true, "");
      return true;
    }
    if (r.aborted)
    {
      endTask(task, now_s, false, r.report.exit_reason);
      return true;
    }
    if (r.report.counted_attempts >= s.max_attempts)
    {
      endTask(task, now_s, false,
              "attempts exhausted: " + std::to_string(r.report.counted_attempts) + " counted attempts of " +
                  std::to_string(s.max_attempts) + " allowed");
      return true;
    }
    if (int(r.report.attempts.size()) >= s.max_total_attempts)
    {
      endTask(task, now_s, false,
              "too many re-attempts: " + std::to_string(r.report.attempts.size()) +
                  " attempts in all (max_total_attempts=" + std::to_string(s.max_total_attempts) + ")");
      return true;
    }
    return false;
  }

  void finishRecord(Run& r, double now_s)
  {
    AttemptRecord& a = r.current;
    AttemptReport rep;
    rep.sample_count = a.samples.size();
    int64_t id = 0;
    if (store)
      id = store->recordAttempt(a);
    switch (a.cause)
    {
      case ReattemptCause::COUNTED:
        rep.counted = true;
        rep.counted_decided = true;
        r.report.counted_attempts++;
        break;
      case ReattemptCause::REGRASP:
      case ReattemptCause::NOT_COUNTED:
        rep.counted = false;
        rep.counted_decided = true;
        break;
      case ReattemptCause::STRATEGY_SWITCH:
        break;
    }
    if (store && rep.counted_decided)
      store->recordAccounting(id, rep.counted);
    AttemptSummary summary { a.strategy, a.outcome, a.cause, a.ended_by, a.start_state, a.end_state };
    r.summaries.push_back(summary);
    a.samples.clear();
    a.samples.shrink_to_fit();
    rep.record = std::move(a);
    r.report.attempts.push_back(std::move(rep));
    if (r.report.attempts.back().record.cause == ReattemptCause::STRATEGY_SWITCH)
    {
      r.pending_switch_index = int(r.report.attempts.size()) - 1;
      r.pending_switch_id = id;
    }
    r.in_flight = false;
    r.current_strategy = nullptr;
    r.current = AttemptRecord();

    RuntimeEvent ev;
    ev.type = RuntimeEvent::Type::ATTEMPT_ENDED;
    ev.task = r.report.task;
    ev.time_s = now_s;
    ev.attempt_index = int(r.report.attempts.size()) - 1;
    ev.counted_attempts = r.report.counted_attempts;
    ev.attempt = r.report.attempts.back();
    emit(ev);
  }

  void endTask(const std::string& task, double now_s, bool success, const std::string& reason)
  {
    const TaskSpec& s = spec(task);
    Run& r = run(task);
    decidePending(r, true);
    r.report.running = false;
    r.report.success = success;
    r.report.exit_reason = success ? "" : reason;
    r.report.end_s = now_s;
    if (success)
    {
      auto est = estimators.find(s.estimator);
      if (est != estimators.end())
      {
        std::optional<double> offset = est->second.plugin->taskCompleted();
        if (offset && store)
          store->recordStateOffset(r.report.trial_id, *offset);
      }
    }
    if (store)
      store->endTrial(r.report.trial_id, success, r.report.exit_reason, r.report.counted_attempts,
                      now_s - r.report.start_s);
    RuntimeEvent ev;
    ev.type = RuntimeEvent::Type::TASK_ENDED;
    ev.task = task;
    ev.time_s = now_s;
    ev.attempt_index = int(r.report.attempts.size());
    ev.counted_attempts = r.report.counted_attempts;
    ev.success = success;
    ev.reason = r.report.exit_reason;
    emit(ev);
  }

  void halted(const std::string& task, double now_s)
  {
    Run& r = run(task);
    if (!r.report.running)
      return;
    if (r.in_flight)
    {
      r.current.end_state = estimate(spec(task)).value;
      r.current.duration_s = now_s - r.attempt_start_s;
      r.current.outcome = AttemptOutcome::HALTED;
      r.current.cause = ReattemptCause::NOT_COUNTED;
      r.current.reason = "the task was halted";
      finishRecord(r, now_s);
    }
    endTask(task, now_s, false, "halted from outside");
  }
};

//------------------------------------------------------------------------------------ nodes
namespace
{
using ImplPtr = std::shared_ptr<AdaptiveRuntime::Impl>;

std::string requireText(const TreeNode& node, const char* port)
{
  auto v = node.getInput<std::string>(port);
  if (!v)
    throw RuntimeError(v.error());
  return v.value();
}

/// AttemptLoop(task, max_attempts): re-attempts its child until it succeeds; only counted
/// attempts use up max_attempts (the paper's protocol). Yields between attempts like
/// RetryUntilSuccessful.
class AttemptLoopNode : public DecoratorNode
{
public:
  AttemptLoopNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : DecoratorNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("task", "the adaptive task"),
             InputPort<int>("max_attempts", 5, "counted attempts allowed (as declared on the task)") };
  }

protected:
  NodeStatus tick() override
  {
    const std::string task = requireText(*this, "task");
    if (status() == NodeStatus::IDLE)
      impl_->beginTask(task, secondsOf(*this));
    setStatus(NodeStatus::RUNNING);
    while (true)
    {
      const NodeStatus prev = child_node_->status();
      const NodeStatus child = child_node_->executeTick();
      if (child == NodeStatus::RUNNING)
        return NodeStatus::RUNNING;
      if (child == NodeStatus::IDLE)
        throw RuntimeError("AttemptLoop '" + fullPath() + "': child returned IDLE");
      const bool succeeded = child == NodeStatus::SUCCESS;
      resetChild();
      if (impl_->endAttempt(task, secondsOf(*this), succeeded))
        return succeeded ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
      if (requiresWakeUp() && prev == NodeStatus::IDLE)
      {
        emitWakeUpSignal();
        return NodeStatus::RUNNING;
      }
    }
  }
  void halt() override
  {
    const bool was_running = status() == NodeStatus::RUNNING;
    DecoratorNode::halt();
    if (was_running)
    {
      auto task = getInput<std::string>("task");
      if (task)
        impl_->halted(task.value(), secondsOf(*this));
    }
  }

private:
  ImplPtr impl_;
};

class SelectStrategyNode : public SyncActionNode
{
public:
  SelectStrategyNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : SyncActionNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("task", "the adaptive task"),
             OutputPort<std::string>("strategy", "name of the selected strategy"),
             OutputPort<double>("parameter", "its continuous parameter (0 if none)") };
  }

protected:
  NodeStatus tick() override
  {
    const std::string task = requireText(*this, "task");
    std::string strategy;
    double parameter = 0.0;
    if (!impl_->select(task, secondsOf(*this), strategy, parameter))
      return NodeStatus::FAILURE;
    auto r1 = setOutput("strategy", strategy);
    auto r2 = setOutput("parameter", parameter);
    if (!r1)
      throw RuntimeError(r1.error());
    if (!r2)
      throw RuntimeError(r2.error());
    return NodeStatus::SUCCESS;
  }

private:
  ImplPtr impl_;
};

class CheckConditionNode : public ConditionNode
{
public:
  CheckConditionNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : ConditionNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts()
  {
    return { InputPort<std::string>("task", "the adaptive task checking it"),
             InputPort<std::string>("condition", "condition instance name") };
  }

protected:
  NodeStatus tick() override
  {
    if (task_.empty())
    {
      task_ = requireText(*this, "task");
      name_ = requireText(*this, "condition");
      condition_ = &impl_->condition(name_);
    }
    const ConditionResult r = impl_->check(task_, name_, secondsOf(*this));
    // Task conditions: SUCCESS = done. Strategy conditions: SUCCESS = no violation.
    return r.satisfied ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

private:
  ImplPtr impl_;
  std::string task_;
  std::string name_;
  const Condition* condition_ = nullptr;
};

class RecordAttemptSampleNode : public ConditionNode
{
public:
  RecordAttemptSampleNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : ConditionNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts() { return { InputPort<std::string>("task", "the adaptive task") }; }

protected:
  NodeStatus tick() override
  {
    if (task_.empty())
      task_ = requireText(*this, "task");
    impl_->sample(task_, secondsOf(*this));
    return NodeStatus::SUCCESS;
  }

private:
  ImplPtr impl_;
  std::string task_;
};

class MarkTaskDoneNode : public SyncActionNode
{
public:
  MarkTaskDoneNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : SyncActionNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts() { return { InputPort<std::string>("task", "the adaptive task") }; }

protected:
  NodeStatus tick() override
  {
    impl_->markDone(requireText(*this, "task"));
    return NodeStatus::SUCCESS;
  }

private:
  ImplPtr impl_;
};

class CheckTaskDoneNode : public ConditionNode
{
public:
  CheckTaskDoneNode(const std::string& name, const NodeConfig& config, ImplPtr impl)
      : ConditionNode(name, config), impl_(std::move(impl))
  {
  }
  static PortsList providedPorts() { return { InputPort<std::string>("task", "the adaptive task") }; }

protected:
  NodeStatus tick() override
  {
    return impl_->checkDone(requireText(*this, "task")) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

private:
  ImplPtr impl_;
};

template <typename T>
void registerRuntimeNode(NodeFactory& f, const ImplPtr& impl, const std::string& id, const std::string& description)
{
  f.registerBuilder(makeManifest<T>(id, description), [impl](const std::string& name, const NodeConfig& config)
                    { return std::make_unique<T>(name, config, impl); });
}

}  // namespace

//-------------------------------------------------------------------------------- expansion

XmlElement AdaptiveRuntime::Impl::expand(const XmlElement& e, ExpansionContext& ctx)
{
  const std::string& file = e.fileName();
  auto fail = [&](int line, const std::string& msg) { return LoadError(file, line, msg); };

  static const std::set<std::string> task_attrs = { "name",         "max_attempts",    "selector",          "estimator",
                                                    "state_window", "state_bin_width", "max_total_attempts" };
  for (const auto& [key, value] : e.attributes)
    if (!task_attrs.count(key))
      throw fail(e.line, "<AdaptiveTask>: unknown attribute '" + key +
                             "'; expected name, max_attempts, max_total_attempts, selector, estimator, state_window, "
                             "state_bin_width");
  TaskSpec s;
  const std::string* name = e.attribute("name");
  if (!name || !isIdentifier(*name))
    throw fail(e.line, "<AdaptiveTask> needs a name that is an identifier (letters, digits, _), found '" +
                           (name ? *name : std::string()) + "'");
  s.name = *name;
  s.where = (file.empty() ? std::string("<text>") : file) + ":" + std::to_string(e.line);
  try
  {
    if (const std::string* v = e.attribute("max_attempts"))
      s.max_attempts = convertFromString<int>(*v);
    s.max_total_attempts = s.max_attempts * 20;
    if (const std::string* v = e.attribute("max_total_attempts"))
      s.max_total_attempts = convertFromString<int>(*v);
    if (const std::string* v = e.attribute("state_window"))
    {
      const auto w = convertFromString<std::vector<double>>(*v);
      if (w.size() != 2 || !(w[0] <= w[1]))
        throw RuntimeError("state_window must be two numbers 's_L;s_U' with s_L <= s_U, found '" + *v + "'");
      s.window_lo = w[0];
      s.window_hi = w[1];
    }
    if (const std::string* v = e.attribute("state_bin_width"))
      s.bin_width = convertFromString<double>(*v);
  }
  catch (const LoadError&)
  {
    throw;
  }
  catch (const std::exception& ex)
  {
    throw fail(e.line, std::string("<AdaptiveTask name=\"") + s.name + "\">: " + ex.what());
  }
  if (s.max_attempts < 1)
    throw fail(e.line, "<AdaptiveTask>: max_attempts must be at least 1");
  if (s.max_total_attempts < s.max_attempts)
    throw fail(e.line, "<AdaptiveTask>: max_total_attempts must be at least max_attempts");
  if (!(s.bin_width > 0.0))
    throw fail(e.line, "<AdaptiveTask>: state_bin_width must be positive");
  if (const std::string* v = e.attribute("selector"))
    s.selector = *v;
  if (const std::string* v = e.attribute("estimator"))
    s.estimator = *v;

  const XmlElement* setup = nullptr;
  const XmlElement* exit = nullptr;
  const XmlElement* recovery = nullptr;
  auto pluginElement = [&](const XmlElement& c, std::string& name_out, const std::string*& type_out,
                           std::map<std::string, std::string>& params)
  {
    const std::string* n = c.attribute("name");
    if (!n || n->empty())
      throw fail(c.line, "<" + c.tag + "> needs a name attribute (the instance name)");
    name_out = *n;
    type_out = c.attribute("type");
    for (const auto& [key, value] : c.attributes)
      if (key != "name" && key != "type")
        params[key] = value;
    if (!c.children.empty())
      throw fail(c.line, "<" + c.tag + "> takes attributes (its parameters), not child elements");
  };

  for (const XmlElement& c : e.children)
  {
    std::string pname;
    const std::string* ptype = nullptr;
    std::map<std::string, std::string> params;
    if (c.tag == "Strategy")
    {
      pluginElement(c, pname, ptype, params);
      if (std::find(s.strategies.begin(), s.strategies.end(), pname) != s.strategies.end())
        throw fail(c.line, "strategy '" + pname + "' is listed twice");
      Strategy& strategy = resolve<Strategy>(c, pname, ptype, params);
      if (!strategies_with_nodes.count(pname))
      {
        if (!factory)
          throw fail(c.line, "the adaptive runtime is not installed into a factory");
        try
        {
          strategy.registerNodes(*factory);
        }
        catch (const std::exception& ex)
        {
          throw fail(c.line, strategy.describe() + ": cannot register its nodes: " + ex.what());
        }
        strategies_with_nodes.insert(pname);
      }
      s.strategies.push_back(pname);
    }
    else if (c.tag == "TaskCondition" || c.tag == "StrategyCondition")
    {
      pluginElement(c, pname, ptype, params);
      Condition& cond = resolve<Condition>(c, pname, ptype, params);
      const bool is_task = c.tag == "TaskCondition";
      if ((cond.kind() == ConditionKind::TASK) != is_task)
        throw fail(c.line, cond.describe() + " is a " + (is_task ? "strategy" : "task") + " condition; list it as <" +
                               (is_task ? "StrategyCondition" : "TaskCondition") + ">");
      (is_task ? s.task_conditions : s.strategy_conditions).push_back(pname);
    }
    else if (c.tag == "Selector")
    {
      pluginElement(c, pname, ptype, params);
      if (!s.selector.empty() && e.attribute("selector"))
        throw fail(c.line, "the selector is given twice (attribute and element)");
      resolve<StrategySelector>(c, pname, ptype, params);
      s.selector = pname;
    }
    else if (c.tag == "Estimator")
    {
      pluginElement(c, pname, ptype, params);
      if (!s.estimator.empty() && e.attribute("estimator"))
        throw fail(c.line, "the estimator is given twice (attribute and element)");
      resolve<TaskStateEstimator>(c, pname, ptype, params);
      s.estimator = pname;
    }
    else if (c.tag == "Setup" || c.tag == "Exit" || c.tag == "Recovery")
    {
      const XmlElement*& slot = c.tag == "Setup" ? setup : c.tag == "Exit" ? exit : recovery;
      if (slot)
        throw fail(c.line, "<" + c.tag + "> is given twice");
      if (c.children.size() != 1)
        throw fail(c.line, "<" + c.tag + "> must hold exactly one node (use a Sequence for several), found " +
                               std::to_string(c.children.size()));
      slot = &c;
    }
    else
    {
      throw fail(c.line, "<AdaptiveTask> cannot contain <" + c.tag +
                             ">; expected Strategy, TaskCondition, StrategyCondition, Selector, Estimator, Setup, "
                             "Exit or Recovery");
    }
  }
  if (s.strategies.empty())
    throw fail(e.line, "<AdaptiveTask name=\"" + s.name + "\"> has no <Strategy>");
  if (s.selector.empty())
    throw fail(e.line,
               "<AdaptiveTask name=\"" + s.name + "\"> names no selector (a <Selector> element or selector=\"NAME\")");
  if (!selectors.count(s.selector))
    throw fail(e.line, "<AdaptiveTask name=\"" + s.name + "\">: selector '" + s.selector + "' does not exist");
  if (!s.estimator.empty() && !estimators.count(s.estimator))
    throw fail(e.line, "<AdaptiveTask name=\"" + s.name + "\">: estimator '" + s.estimator + "' does not exist");

  // The joints whose efforts are recorded: every joint any strategy limits, in first-seen order.
  for (const auto& sn : s.strategies)
    for (const auto& lim : strategies.at(sn).plugin->effortLimits())
      if (std::find(s.joint_names.begin(), s.joint_names.end(), lim.joint) == s.joint_names.end())
        s.joint_names.push_back(lim.joint);

  s.definition = writeXml(e);
  auto existing = tasks.find(s.name);
  if (existing != tasks.end() && existing->second.definition != s.definition)
    throw fail(e.line, "adaptive task '" + s.name + "' is already defined differently (at " + existing->second.where +
                           "); give each task its own name");
  if (existing == tasks.end())
    tasks[s.name] = s;

  // The strategies' subtrees join the document.
  for (const auto& sn : s.strategies)
  {
    const Strategy& st = *strategies.at(sn).plugin;
    try
    {
      ctx.addTrees(st.subtreeXml(), "<" + st.describe() + " subtree>");
    }
    catch (const LoadError&)
    {
      throw;
    }
    catch (const std::exception& ex)
    {
      throw fail(e.line, st.describe() + ": its subtree XML: " + ex.what());
    }
  }

  //---- the tree of ARCHITECTURE §4
  const std::string& T = s.name;
  const std::string strategy_key = T + "_strategy";
  const std::string parameter_key = T + "_parameter";
  auto taskAttr = std::make_pair(std::string("task"), T);

  XmlElement loop = element("AttemptLoop", e, { taskAttr, { "max_attempts", std::to_string(s.max_attempts) } });
  loop.setAttribute("name", T);
  XmlElement attempt = element("Sequence", e, { { "name", T + ".Attempt" } });
  if (setup)
    attempt.children.push_back(setup->children.front());
  attempt.children.push_back(
      element("SelectStrategy", e,
              { taskAttr, { "strategy", "{" + strategy_key + "}" }, { "parameter", "{" + parameter_key + "}" } }));

  XmlElement strategy_conditions = element("ReactiveSequence", e, { { "name", T + ".StrategyConditions" } });
  strategy_conditions.children.push_back(element("RecordAttemptSample", e, { taskAttr }));
  for (const auto& c : s.strategy_conditions)
    strategy_conditions.children.push_back(element("CheckCondition", e, { taskAttr, { "condition", c } }));
  XmlElement database = element("Sequence", e, { { "name", T + ".StrategyDatabase" } });
  std::vector<std::string> own_condition_names;
  for (const auto& sn : s.strategies)
  {
    const Strategy& st = *strategies.at(sn).plugin;
    // Not selected: SUCCESS without ticking (the paper's "trivially return Success"). This uses
    // _successIf rather than a Precondition: BT.CPP's Precondition keeps its "child running"
    // flag when it is halted, so after a preemption it would tick the previous strategy
    // again without re-checking; _successIf is re-evaluated whenever the node is idle.
    const std::string not_selected = strategy_key + " != '" + sn + "'";
    XmlElement own_conditions =
        element("ReactiveSequence", e, { { "name", sn + ".Conditions" }, { "_successIf", not_selected } });
    for (const OwnCondition& oc : st.ownConditions())
    {
      const std::string instance = sn + "." + oc.name;
      if (!oc.condition)
        throw fail(e.line, st.describe() + ": its own condition '" + oc.name + "' is null");
      if (!conditions.count(instance))
      {
        try
        {
          if (!oc.condition->isInitialized())
            oc.condition->initialize(instance, st.type() + "#" + oc.name, oc.params, *resources);
        }
        catch (const std::exception& ex)
        {
          throw fail(e.line, ex.what());
        }
        if (oc.condition->kind() != ConditionKind::STRATEGY)
          throw fail(e.line, st.describe() + ": its own condition '" + oc.name + "' must be a strategy condition");
        conditions[instance] = { oc.condition, st.type() + "#" + oc.name, oc.params };
      }
      own_conditions.children.push_back(element("CheckCondition", e, { taskAttr, { "condition", instance } }));
      if (std::find(s.strategy_conditions.begin(), s.strategy_conditions.end(), instance) ==
          s.strategy_conditions.end())
        own_condition_names.push_back(instance);
    }
    if (!own_conditions.children.empty())
      strategy_conditions.children.push_back(std::move(own_conditions));
    const std::string own = st.conditionsXml();
    if (!own.empty())
    {
      XmlElement own_root;
      try
      {
        own_root = parseXml("<Conditions>" + own + "</Conditions>", "<" + st.describe() + " conditions>");
      }
      catch (const std::exception& ex)
      {
        throw fail(e.line, ex.what());
      }
      XmlElement seq =
          element("ReactiveSequence", e, { { "name", sn + ".Conditions" }, { "_successIf", not_selected } });
      for (auto& c : own_root.children)
      {
        if (c.tag == "CheckCondition" && !c.attribute("task"))
          c.attributes.insert(c.attributes.begin(), taskAttr);
        seq.children.push_back(c);
      }
      strategy_conditions.children.push_back(std::move(seq));
    }
    database.children.push_back(element("SubTree", e,
                                        { { "ID", st.subtreeId() },
                                          { "_successIf", not_selected },
                                          { "strategy", sn },
                                          { "parameter", "{" + parameter_key + "}" } }));
  }
  // Own conditions are reset at each attempt like the task's.
  auto& stored = tasks[s.name];
  for (const auto& n : own_condition_names)
    if (std::find(stored.own_conditions.begin(), stored.own_conditions.end(), n) == stored.own_conditions.end())
      stored.own_conditions.push_back(n);
  XmlElement guarded = element("ReactiveSequence", e, { { "name", T + ".GuardedStrategy" } });
  guarded.children.push_back(std::move(strategy_conditions));
  guarded.children.push_back(std::move(database));

  XmlElement monitor;
  if (s.task_conditions.empty())
  {
    monitor = std::move(guarded);
  }
  else
  {
    monitor = element("ReactiveFallback", e, { { "name", T + ".ConditionMonitor" } });
    XmlElement task_conditions = element("ReactiveSequence", e, { { "name", T + ".TaskConditions" } });
    for (const auto& c : s.task_conditions)
      task_conditions.children.push_back(element("CheckCondition", e, { taskAttr, { "condition", c } }));
    task_conditions.children.push_back(element("MarkTaskDone", e, { taskAttr }));
    monitor.children.push_back(std::move(task_conditions));
    monitor.children.push_back(std::move(guarded));
  }

  XmlElement run_and_exit = element("Sequence", e, { { "name", T + ".RunAndExit" } });
  run_and_exit.children.push_back(std::move(monitor));
  if (exit)
    run_and_exit.children.push_back(exit->children.front());
  run_and_exit.children.push_back(element("CheckTaskDone", e, { taskAttr }));

  XmlElement force_failure = element("ForceFailure", e, { { "name", T + ".Recovery" } });
  force_failure.children.push_back(recovery ? recovery->children.front() : element("AlwaysSuccess", e));

  XmlElement fallback = element("Fallback", e);
  fallback.children.push_back(std::move(run_and_exit));
  fallback.children.push_back(std::move(force_failure));
  attempt.children.push_back(std::move(fallback));
  loop.children.push_back(std::move(attempt));
  return loop;
}

//------------------------------------------------------------------------------ public API

AdaptiveRuntime::AdaptiveRuntime(std::shared_ptr<const ResourceRegistry> resources,
                                 std::shared_ptr<const PluginCatalog> catalog, std::shared_ptr<ExperienceStore> store)
    : impl_(std::make_shared<Impl>())
{
  impl_->resources = resources ? std::move(resources) : std::make_shared<ResourceRegistry>();
  impl_->catalog = catalog ? std::move(catalog) : std::make_shared<PluginCatalog>();
  impl_->store = std::move(store);
}

AdaptiveRuntime::~AdaptiveRuntime() = default;

void AdaptiveRuntime::install(NodeFactory& factory)
{
  if (impl_->factory)
    throw LogicError("AdaptiveRuntime::install(): already installed into a factory");
  impl_->factory = &factory;
  std::weak_ptr<Impl> weak = impl_;
  factory.registerExpander("AdaptiveTask",
                           [weak](const XmlElement& e, ExpansionContext& ctx)
                           {
                             auto impl = weak.lock();
                             if (!impl)
                               throw LoadError(e.fileName(), e.line,
                                               "<AdaptiveTask>: the adaptive runtime no longer exists");
                             return impl->expand(e, ctx);
                           });
  registerRuntimeNode<AttemptLoopNode>(factory, impl_, "AttemptLoop",
                                       "re-attempts an adaptive task; only counted attempts use up max_attempts");
  registerRuntimeNode<SelectStrategyNode>(factory, impl_, "SelectStrategy",
                                          "selects the next attempt's strategy; FAILURE if none is feasible");
  registerRuntimeNode<CheckConditionNode>(factory, impl_, "CheckCondition",
                                          "checks a task condition (SUCCESS = done) or strategy condition "
                                          "(FAILURE = violated)");
  registerRuntimeNode<RecordAttemptSampleNode>(factory, impl_, "RecordAttemptSample",
                                               "records joint efforts and task state of the running attempt");
  registerRuntimeNode<MarkTaskDoneNode>(factory, impl_, "MarkTaskDone", "latches that the task conditions succeeded");
  registerRuntimeNode<CheckTaskDoneNode>(factory, impl_, "CheckTaskDone",
                                         "SUCCESS if the task conditions succeeded during this attempt");
}

void AdaptiveRuntime::setOptions(const RuntimeOptions& options)
{
  impl_->options = options;
}
const RuntimeOptions& AdaptiveRuntime::options() const
{
  return impl_->options;
}

void AdaptiveRuntime::setKnownInitialState(const std::string& task, std::optional<double> state)
{
  impl_->known_initial[task] = state;
}

void AdaptiveRuntime::setEventSink(std::function<void(const RuntimeEvent&)> sink)
{
  impl_->sink = std::move(sink);
}

void AdaptiveRuntime::addStrategy(const std::string& name, std::shared_ptr<Strategy> strategy, const std::string& type,
                                  const ParameterMap& params)
{
  impl_->add<Strategy>(name, std::move(strategy), type, params);
}
void AdaptiveRuntime::addCondition(const std::string& name, std::shared_ptr<Condition> condition,
                                   const std::string& type, const ParameterMap& params)
{
  impl_->add<Condition>(name, std::move(condition), type, params);
}
void AdaptiveRuntime::addSelector(const std::string& name, std::shared_ptr<StrategySelector> selector,
                                  const std::string& type, const ParameterMap& params)
{
  impl_->add<StrategySelector>(name, std::move(selector), type, params);
}
void AdaptiveRuntime::addEstimator(const std::string& name, std::shared_ptr<TaskStateEstimator> estimator,
                                   const std::string& type, const ParameterMap& params)
{
  impl_->add<TaskStateEstimator>(name, std::move(estimator), type, params);
}

const TaskReport* AdaptiveRuntime::report(const std::string& task) const
{
  auto it = impl_->runs.find(task);
  return it == impl_->runs.end() ? nullptr : &it->second.report;
}

std::vector<std::string> AdaptiveRuntime::taskNames() const
{
  std::vector<std::string> out;
  for (const auto& kv : impl_->tasks)
    out.push_back(kv.first);
  return out;
}

ExperienceStore* AdaptiveRuntime::store() const
{
  return impl_->store.get();
}

}  // namespace adaptive_bt
