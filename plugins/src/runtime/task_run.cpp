#include "task_run.h"

#include <algorithm>
#include <cmath>

namespace adaptive_bt::runtime
{
namespace
{
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

int TaskDefinition::strategyIndex(const std::string& name) const
{
  for (size_t i = 0; i < strategy_names.size(); ++i)
    if (strategy_names[i] == name)
      return int(i);
  return -1;
}

TaskRun::TaskRun(std::string name, std::shared_ptr<RuntimeContext> context)
    : name_(std::move(name)), context_(std::move(context))
{
  report_.task = name_;
}

void TaskRun::bindCondition(const NamedCondition& condition)
{
  for (const auto& c : bound_conditions_)
    if (c.name == condition.name)
      return;
  bound_conditions_.push_back(condition);
}

void TaskRun::pluginError(const std::string& plugin, const std::string& what, double now_s)
{
  RuntimeEvent ev;
  ev.type = RuntimeEvent::Type::PLUGIN_ERROR;
  ev.task = name_;
  ev.time_s = now_s;
  ev.attempt_index = ledger_.totalAttempts();
  ev.counted_attempts = ledger_.countedAttempts();
  ev.plugin = plugin;
  ev.reason = what;
  context_->emit(ev);
}

TaskState TaskRun::estimate(double now_s)
{
  const TaskDefinition& d = *definition_;
  if (!d.estimator)
  {
    // No estimator: the task is one unit of work, not started.
    TaskState unknown;
    unknown.value = 0.0;
    unknown.goal = 1.0;
    unknown.known = false;
    return unknown;
  }
  std::string error;
  try
  {
    TaskState s = d.estimator->estimate();
    if (std::isfinite(s.value) && std::isfinite(s.goal))
      return s;
    error =
        "estimate() gave a non-finite state (value " + formatDouble(s.value) + ", goal " + formatDouble(s.goal) + ")";
  }
  catch (const std::exception& ex)
  {
    error = std::string("estimate() threw: ") + ex.what();
  }
  // The state is unknown for this attempt: nothing is invented, the record says so.
  if (!estimator_error_reported_)
  {
    estimator_error_reported_ = true;
    pluginError(d.estimator->describe(), error + "; the task state is unknown for this attempt", now_s);
  }
  if (in_flight_)
    current_.state_known = false;
  TaskState unavailable;
  unavailable.value = kNaN;
  unavailable.goal = kNaN;
  unavailable.known = false;
  unavailable.available = false;
  return unavailable;
}

//------------------------------------------------------------------------------ the trial

void TaskRun::beginTrial(double now_s, int max_attempts)
{
  if (!definition_)
    throw RuntimeError("adaptive task '" + name_ + "' is not defined (no <AdaptiveTask name=\"" + name_ +
                       "\"> was loaded)");
  if (report_.running)
    throw RuntimeError("adaptive task '" + name_ +
                       "' is already running (two AttemptLoops of one task cannot run at the same time)");
  if (max_attempts < 1)
    throw RuntimeError("AttemptLoop of task '" + name_ + "': max_attempts must be at least 1, got " +
                       std::to_string(max_attempts));
  const TaskDefinition& d = *definition_;
  const int max_total =
      d.spec.max_total_attempts > 0 ? std::max(d.spec.max_total_attempts, max_attempts) : 20 * max_attempts;
  started_ = true;
  report_ = TaskReport();
  report_.task = name_;
  report_.running = true;
  report_.start_s = now_s;
  ledger_.beginTrial(max_attempts, max_total);
  summaries_.clear();
  attempt_ids_.clear();
  unwritten_decisions_.clear();
  aborted_ = false;
  stop_requested_ = false;
  stop_reason_.clear();
  stopped_attempt_.reset();
  sensor_wait_.reset();
  sensor_fault_in_attempt_.reset();
  in_flight_ = false;
  estimator_error_reported_ = false;
  if (ExperienceStore* store = context_->store.get())
  {
    try
    {
      const RuntimeOptions& o = context_->options;
      store->declareTask(name_, d.spec.state_bin_width, d.joint_names);
      report_.trial_id = store->beginTrial({ o.run, name_, o.ablation, o.device_instance, o.seed, o.trial_index });
    }
    catch (const std::exception& ex)
    {
      // Recording is lost, the robot keeps working; the operator is told.
      pluginError("experience store", std::string(ex.what()) + "; this trial is not recorded", now_s);
      report_.trial_id = 0;
    }
  }
  if (d.estimator)
  {
    auto known = context_->known_initial.find(name_);
    try
    {
      d.estimator->beginTrial(known != context_->known_initial.end() ? known->second : std::nullopt);
    }
    catch (const std::exception& ex)
    {
      pluginError(d.estimator->describe(), std::string("beginTrial() threw: ") + ex.what(), now_s);
    }
  }
  RuntimeEvent ev;
  ev.type = RuntimeEvent::Type::TASK_STARTED;
  ev.task = name_;
  ev.time_s = now_s;
  context_->emit(ev);
}

void TaskRun::queueDecisions(const std::vector<AttemptLedger::Decision>& decisions)
{
  for (const auto& d : decisions)
  {
    if (d.attempt_index >= 0 && size_t(d.attempt_index) < report_.attempts.size())
    {
      auto& rep = report_.attempts[size_t(d.attempt_index)];
      rep.counted = d.counted;
      rep.counted_decided = true;
    }
    unwritten_decisions_.push_back(d);
  }
  report_.counted_attempts = ledger_.countedAttempts();
}

TaskRun::Selected TaskRun::select(double now_s, std::string& strategy_out, double& parameter_out)
{
  if (!report_.running)
    throw RuntimeError("SelectStrategy of task '" + name_ + "' ticked outside its AttemptLoop");
  const TaskDefinition& d = *definition_;
  estimator_error_reported_ = false;
  SelectionRequest req;
  req.task = name_;
  req.state = estimate(now_s);
  for (const auto& s : d.strategies)
    req.candidates.push_back(s.get());
  req.store = context_->store.get();
  req.view = { report_.trial_id, context_->options.include_earlier_trials };
  req.joint_names = d.joint_names;
  req.window_lo = d.spec.state_window_lo;
  req.window_hi = d.spec.state_window_hi;
  req.trial_attempts = summaries_;

  RuntimeEvent ev;
  ev.task = name_;
  ev.time_s = now_s;
  ev.attempt_index = ledger_.totalAttempts();

  Selection choice;
  std::string selector_error;
  try
  {
    choice = d.selector->select(req);
    if (choice.feasible && d.strategyIndex(choice.strategy) < 0)
      selector_error = "chose '" + choice.strategy + "', which is not a strategy of task '" + name_ + "'";
    else if (choice.feasible && !std::isfinite(choice.parameter))
      selector_error = "chose a non-finite parameter for '" + choice.strategy + "'";
  }
  catch (const std::exception& ex)
  {
    selector_error = std::string("select() threw: ") + ex.what();
  }
  if (!selector_error.empty())
  {
    // The attempt ends as a counted failure and the next attempt goes ahead as usual.
    pluginError(d.selector->describe(), selector_error, now_s);
    startAttempt(now_s, -1, 0.0, req.state);
    current_.outcome = AttemptOutcome::STRATEGY_FAILED;
    current_.cause = ReattemptCause::COUNTED;
    current_.ended_by = d.selector_name;
    current_.reason = "selector '" + d.selector_name + "' " + selector_error;
    condition_fired_ = true;
    return Selected::ATTEMPT_FAILED;
  }

  if (!choice.feasible)
  {
    queueDecisions(ledger_.trialEnded());
    aborted_ = true;
    report_.exit_reason = "no feasible strategy: " + choice.reason;
    ev.type = RuntimeEvent::Type::SELECTION_FAILED;
    ev.counted_attempts = ledger_.countedAttempts();
    ev.selection = std::move(choice);
    context_->emit(ev);
    return Selected::TASK_ENDS;
  }
  queueDecisions(ledger_.strategySelected(choice.strategy));
  if (ledger_.attemptsExhausted())
  {
    aborted_ = true;
    report_.exit_reason = ledger_.exhaustedReason();
    ev.type = RuntimeEvent::Type::SELECTION_FAILED;
    ev.counted_attempts = ledger_.countedAttempts();
    ev.selection = std::move(choice);
    ev.selection.reason = report_.exit_reason;
    context_->emit(ev);
    return Selected::TASK_ENDS;
  }

  startAttempt(now_s, d.strategyIndex(choice.strategy), choice.parameter, req.state);
  strategy_out = choice.strategy;
  parameter_out = choice.parameter;
  ev.type = RuntimeEvent::Type::STRATEGY_SELECTED;
  ev.counted_attempts = ledger_.countedAttempts();
  ev.selection = std::move(choice);
  context_->emit(ev);
  return Selected::STRATEGY;
}

void TaskRun::startAttempt(double now_s, int strategy_index, double parameter, const TaskState& state)
{
  const TaskDefinition& d = *definition_;
  in_flight_ = true;
  sensor_fault_in_attempt_.reset();
  task_done_ = false;
  condition_fired_ = false;
  strategy_finished_ = false;
  end_now_ = false;
  conditions_failed_to_reset_.clear();
  last_sample_stamp_s_ = -std::numeric_limits<double>::infinity();
  current_ = AttemptRecord();
  current_.trial_id = report_.trial_id;
  current_.attempt_index = ledger_.totalAttempts();
  current_.task = name_;
  current_.parameter = parameter;
  current_.state_known = state.available;
  current_.start_state = state.available ? state.value : kNaN;
  current_.started_at_s = now_s;
  current_.joint_names = d.joint_names;
  attempt_start_s_ = now_s;
  current_strategy_ = nullptr;
  setup_end_s_ = kNaN;
  current_limits_.clear();
  current_limit_slots_.clear();
  if (strategy_index >= 0)
  {
    Strategy& s = *d.strategies[size_t(strategy_index)];
    s.resetAttemptNotes();
    current_strategy_ = &s;
    current_.strategy = d.strategy_names[size_t(strategy_index)];
    current_.params = s.parameters().toString();
    try
    {
      current_limits_ = s.effortLimits();
    }
    catch (const std::exception& ex)
    {
      // Without its limits nothing can guard the strategy: it does not run.
      pluginError(s.describe(), std::string("effortLimits() threw: ") + ex.what(), now_s);
      current_.outcome = AttemptOutcome::STRATEGY_FAILED;
      current_.cause = ReattemptCause::COUNTED;
      current_.ended_by = current_.strategy;
      current_.reason = "strategy '" + current_.strategy + "' cannot tell its effort limits: " + ex.what();
      condition_fired_ = true;
      end_now_ = true;
    }
    std::vector<std::string> limited;
    for (const auto& lim : current_limits_)
      limited.push_back(lim.joint);
    current_limit_slots_ = JointIndexMap(std::move(limited)).indicesIn(d.joint_names);
  }
  for (const auto& c : bound_conditions_)
  {
    try
    {
      c.condition->resetForAttempt();
    }
    catch (const std::exception& ex)
    {
      conditions_failed_to_reset_.insert(c.name);
      pluginError(c.condition->describe(), std::string("resetForAttempt() threw: ") + ex.what(), now_s);
    }
  }
}

void TaskRun::sample(double now_s)
{
  if (!in_flight_)
    return;
  if (current_strategy_ && current_strategy_->takeSetupDone() && std::isnan(setup_end_s_))
  {
    setup_end_s_ = now_s;
    current_.setup_duration_s = now_s - attempt_start_s_;
  }
  const TaskDefinition& d = *definition_;
  const JointStateReading* reading = context_->joints ? &context_->joints->latest() : nullptr;
  // One sample per new reading: a tick that sees the same reading again adds nothing. Without
  // a joint-state source the clock is the only measurement: one sample per instant.
  const double stamp_s = reading ? reading->stamp_s : now_s;
  if ((reading && !reading->received()) || stamp_s == last_sample_stamp_s_)
    return;
  last_sample_stamp_s_ = stamp_s;
  EffortSample sm;
  sm.t_s = now_s - attempt_start_s_;
  const TaskState state = estimate(now_s);
  sm.state = state.available ? state.value : kNaN;
  sm.effort_nm.assign(d.joint_names.size(), kNaN);
  if (reading)
  {
    if (sample_index_.wanted() != d.joint_names)
      sample_index_.setWanted(d.joint_names);
    const std::vector<int>& index = sample_index_.indicesIn(reading->names);
    for (size_t j = 0; j < index.size(); ++j)
      sm.effort_nm[j] = JointIndexMap::valueAt(reading->effort_nm, index[j]);
  }
  // The largest effort ratio against the active strategy's safe limits.
  for (size_t k = 0; k < current_limits_.size(); ++k)
  {
    const int slot = current_limit_slots_[k];
    const double e = slot >= 0 ? sm.effort_nm[size_t(slot)] : kNaN;
    if (std::isfinite(e))
      report_.max_effort_ratio = std::max(report_.max_effort_ratio, std::fabs(e) / current_limits_[k].limit_nm);
  }
  current_.samples.push_back(std::move(sm));
}

ReattemptCause TaskRun::causeOf(const NamedCondition& c)
{
  return c.condition->reattemptCause();
}

bool TaskRun::check(const NamedCondition& c, double now_s)
{
  ConditionContext cc;
  cc.task = &name_;
  cc.active_strategy = current_strategy_;
  cc.now_s = now_s;
  cc.attempt_elapsed_s = now_s - attempt_start_s_;
  TaskState state;
  if (definition_->estimator)
  {
    state = estimate(now_s);
    if (state.available)
      cc.task_state = &state;
  }
  const bool is_task = c.kind == ConditionKind::TASK;
  ConditionResult result;
  std::string error;
  if (conditions_failed_to_reset_.count(c.name))
  {
    error = "its resetForAttempt() threw";
  }
  else
  {
    try
    {
      result = c.condition->check(cc);
    }
    catch (const std::exception& ex)
    {
      error = std::string("check() threw: ") + ex.what();
      pluginError(c.condition->describe(), error, now_s);
    }
  }
  if (!error.empty())
  {
    // Fail closed: a strategy condition that cannot be checked is violated; a task condition
    // is not done, and since nobody can tell whether the task is done the attempt ends too.
    if (in_flight_ && !condition_fired_)
    {
      condition_fired_ = true;
      current_.outcome = AttemptOutcome::CONDITION_FIRED;
      current_.ended_by = c.name;
      current_.reason = std::string(is_task ? "task condition '" : "condition '") + c.name + "' " + error;
      current_.cause = ReattemptCause::COUNTED;
    }
    if (is_task)
      end_now_ = true;
    return false;
  }
  if (!is_task && !result.satisfied && in_flight_ && !condition_fired_)
  {
    condition_fired_ = true;
    current_.ended_by = c.name;
    current_.reason = result.reason.empty() ? "condition '" + c.name + "' failed" : result.reason;
    if (result.sensor_fault)
    {
      // Not the strategy's doing: not counted, not learned from, and the next attempt waits
      // until the condition can judge again (awaitSensors()).
      current_.outcome = AttemptOutcome::SENSOR_FAULT;
      current_.cause = ReattemptCause::NOT_COUNTED;
      sensor_fault_in_attempt_ = SensorWait { c, current_strategy_, now_s, current_.reason };
    }
    else
    {
      current_.outcome = AttemptOutcome::CONDITION_FIRED;
      current_.cause = causeOf(c);
    }
  }
  if (is_task && result.satisfied && in_flight_ && !result.reason.empty())
    current_.reason = result.reason;
  return result.satisfied;
}

bool TaskRun::checkDone()
{
  if (definition_->spec.task_conditions.empty())
    task_done_ = true;  // no task conditions: the strategy succeeding completes the task
  if (task_done_)
    return true;
  if (!condition_fired_)
    strategy_finished_ = true;
  return false;
}

void TaskRun::stopArm(double now_s)
{
  if (!context_->arm)
    return;
  try
  {
    context_->arm->cancel();
  }
  catch (const std::exception& ex)
  {
    pluginError("ArmMotion", std::string("cancel() threw: ") + ex.what(), now_s);
  }
}

void TaskRun::strategyThrew(const std::string& strategy, const std::string& what, double now_s)
{
  const int index = definition_->strategyIndex(strategy);
  pluginError(index >= 0 ? definition_->strategies[size_t(index)]->describe() : "strategy '" + strategy + "'", what,
              now_s);
  // Whatever the strategy's own halt did, the arm must not keep moving.
  stopArm(now_s);
  if (in_flight_ && !condition_fired_)
  {
    condition_fired_ = true;
    current_.outcome = AttemptOutcome::STRATEGY_FAILED;
    current_.cause = ReattemptCause::COUNTED;
    current_.ended_by = strategy;
    current_.reason = "strategy '" + strategy + "' threw: " + what;
  }
}

//---------------------------------------------------------------------- ending attempts

AttemptReport TaskRun::closeAttempt(double now_s)
{
  AttemptRecord& a = current_;
  const TaskState end = estimate(now_s);
  a.end_state = a.state_known && end.available ? end.value : kNaN;
  if (!end.available)
    a.state_known = false;
  if (!a.state_known)
    a.start_state = a.end_state = kNaN;
  // From the end of the strategy's setup (its approach and grasp), when it had one.
  a.duration_s = now_s - (std::isnan(setup_end_s_) ? attempt_start_s_ : setup_end_s_);
  setup_end_s_ = kNaN;
  AttemptReport rep;
  rep.sample_count = a.samples.size();
  rep.record = std::move(a);
  in_flight_ = false;
  current_strategy_ = nullptr;
  current_limits_.clear();
  current_limit_slots_.clear();
  current_ = AttemptRecord();
  return rep;
}

bool TaskRun::endAttempt(double now_s, bool child_succeeded)
{
  std::optional<AttemptReport> finished;
  if (in_flight_)
  {
    AttemptRecord& a = current_;
    if (child_succeeded)
    {
      a.outcome = AttemptOutcome::TASK_COMPLETE;
      a.cause = ReattemptCause::COUNTED;
      if (a.reason.empty())
        a.reason = "task complete";
    }
    else if (condition_fired_)
    {
      // outcome, ended_by, cause were set when the condition fired or the plugin threw
    }
    else if (strategy_finished_)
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
      const int index = definition_->strategyIndex(a.strategy);
      if (index >= 0 && !definition_->strategies[size_t(index)]->failureNote().empty())
        a.reason += ": " + definition_->strategies[size_t(index)]->failureNote();
    }
    finished = closeAttempt(now_s);
  }
  else if (!child_succeeded && !aborted_)
  {
    // The attempt failed before a strategy was selected: the setup failed.
    startAttempt(now_s, -1, 0.0, estimate(now_s));
    current_.outcome = AttemptOutcome::STRATEGY_FAILED;
    current_.ended_by = "setup";
    current_.reason = "the setup subtree failed";
    current_.cause = ReattemptCause::COUNTED;
    finished = closeAttempt(now_s);
  }
  if (finished)
    queueDecisions(ledger_.endAttempt(finished->record.strategy, finished->record.cause));
  if (finished && finished->record.outcome == AttemptOutcome::SENSOR_FAULT && sensor_fault_in_attempt_)
    sensor_wait_ = std::move(sensor_fault_in_attempt_);
  sensor_fault_in_attempt_.reset();

  PendingEnd end;
  if (child_succeeded)
    end = { true, true, "" };
  else if (aborted_)
    end = { true, false, report_.exit_reason };
  else if (stop_requested_)
    end = { true, false, "stopped: " + stop_reason_ };
  else if (ledger_.attemptsExhausted())
    end = { true, false, ledger_.exhaustedReason() };
  else if (ledger_.tooManyAttempts())
    end = { true, false, ledger_.tooManyReason() };
  if (end.ends && stop_requested_ && !child_succeeded)
    report_.stopped = true;
  if (end.ends)
    sensor_wait_.reset();
  commit(now_s, std::move(finished), end);
  return end.ends;
}

TaskRun::SensorGate TaskRun::awaitSensors(double now_s)
{
  if (!sensor_wait_)
    return SensorGate::READY;
  SensorWait& w = *sensor_wait_;
  ConditionContext cc;
  cc.task = &name_;
  cc.active_strategy = w.strategy;
  cc.now_s = now_s;
  ConditionResult result;
  try
  {
    result = w.condition.condition->check(cc);
  }
  catch (const std::exception&)
  {
    // The next attempt's own check meets the exception again and fails closed (counted).
    sensor_wait_.reset();
    return SensorGate::READY;
  }
  if (result.satisfied || !result.sensor_fault)
  {
    sensor_wait_.reset();
    return SensorGate::READY;
  }
  if (!result.reason.empty())
    w.reason = result.reason;
  return now_s - w.since_s > definition_->spec.sensor_timeout_s ? SensorGate::TIMED_OUT : SensorGate::WAITING;
}

void TaskRun::endSensorTimeout(double now_s)
{
  if (!report_.running)
    return;
  std::string reason = "condition '" + (sensor_wait_ ? sensor_wait_->condition.name : std::string("?")) +
                       "' could not judge for " + formatRounded(definition_->spec.sensor_timeout_s) +
                       " s (sensor_timeout_s): " + (sensor_wait_ ? sensor_wait_->reason : std::string());
  sensor_wait_.reset();
  aborted_ = true;
  report_.exit_reason = reason;
  commit(now_s, std::nullopt, { true, false, reason });
}

void TaskRun::halted(double now_s)
{
  if (!report_.running)
    return;
  // Halted while recovering after a stop: the stopped attempt is closed and accounted already.
  std::optional<AttemptReport> finished = std::move(stopped_attempt_);
  stopped_attempt_.reset();
  sensor_wait_.reset();
  if (in_flight_)
  {
    current_.outcome = AttemptOutcome::HALTED;
    current_.cause = ReattemptCause::NOT_COUNTED;
    current_.reason = "the task was halted";
    finished = closeAttempt(now_s);
    queueDecisions(ledger_.endAttempt(finished->record.strategy, finished->record.cause));
  }
  commit(now_s, std::move(finished), { true, false, "halted from outside" });
}

bool TaskRun::requestStop(const std::string& reason, double now_s)
{
  if (!report_.running || stop_requested_)
    return report_.running;
  stop_requested_ = true;
  stop_reason_ = reason.empty() ? std::string("stop requested") : reason;
  RuntimeEvent ev;
  ev.type = RuntimeEvent::Type::STOP_REQUESTED;
  ev.task = name_;
  ev.time_s = now_s;
  ev.attempt_index = ledger_.totalAttempts();
  ev.counted_attempts = ledger_.countedAttempts();
  ev.reason = stop_reason_;
  context_->emit(ev);
  return true;
}

void TaskRun::attemptHaltedForStop(double now_s)
{
  if (!in_flight_)
    return;
  // The strategy's subtree was just halted; whatever its leaves did on halt, a stop stops the
  // arm (a strategy whose leaves forget to cancel must not keep it moving).
  stopArm(now_s);
  current_.outcome = AttemptOutcome::HALTED;
  current_.cause = ReattemptCause::NOT_COUNTED;
  current_.reason = "stopped: " + stop_reason_;
  stopped_attempt_ = closeAttempt(now_s);
  queueDecisions(ledger_.endAttempt(stopped_attempt_->record.strategy, stopped_attempt_->record.cause));
}

void TaskRun::endStopped(double now_s, bool recovery_succeeded)
{
  std::optional<AttemptReport> finished = std::move(stopped_attempt_);
  stopped_attempt_.reset();
  report_.stopped = true;
  commit(now_s, std::move(finished),
         { true, false, "stopped: " + stop_reason_ + (recovery_succeeded ? "" : " (the recovery failed)") });
}

//------------------------------------------------------------------------------- writing

void TaskRun::commit(double now_s, std::optional<AttemptReport> attempt, const PendingEnd& end)
{
  const TaskDefinition& d = *definition_;
  if (end.ends)
    queueDecisions(ledger_.trialEnded());
  std::optional<double> offset;
  if (end.ends && end.success && d.estimator)
  {
    try
    {
      offset = d.estimator->taskCompleted();
      if (offset && !std::isfinite(*offset))
      {
        pluginError(d.estimator->describe(), "taskCompleted() gave a non-finite offset; none is recorded", now_s);
        offset.reset();
      }
    }
    catch (const std::exception& ex)
    {
      pluginError(d.estimator->describe(), std::string("taskCompleted() threw: ") + ex.what(), now_s);
    }
  }

  // The attempt's own decision, and every earlier one not written yet.
  const int attempt_index = attempt ? attempt->record.attempt_index : -1;
  if (attempt)
  {
    const std::optional<bool> counted = ledger_.counted(attempt_index);
    attempt->counted = counted.value_or(false);
    attempt->counted_decided = counted.has_value();
  }
  int64_t id = 0;
  if (ExperienceStore* store = context_->store.get(); store && report_.trial_id > 0)
  {
    AttemptCommit c;
    c.trial_id = report_.trial_id;
    if (attempt)
      c.attempt = &attempt->record;
    for (const auto& dec : unwritten_decisions_)
    {
      if (dec.attempt_index == attempt_index)
        c.attempt_counted = dec.counted;
      else if (size_t(dec.attempt_index) < attempt_ids_.size() && attempt_ids_[size_t(dec.attempt_index)] > 0)
        c.earlier_decisions.push_back({ attempt_ids_[size_t(dec.attempt_index)], dec.counted });
    }
    c.state_offset = offset;
    if (end.ends)
      c.trial_result = TrialResult { end.success, end.reason, ledger_.countedAttempts(), now_s - report_.start_s };
    try
    {
      id = store->commit(c);
    }
    catch (const std::exception& ex)
    {
      pluginError("experience store", std::string(ex.what()) + "; this attempt is not recorded", now_s);
    }
  }
  unwritten_decisions_.clear();

  if (attempt)
  {
    AttemptRecord& a = attempt->record;
    attempt_ids_.resize(size_t(attempt_index) + 1, 0);
    attempt_ids_[size_t(attempt_index)] = id;
    summaries_.push_back({ a.strategy, a.outcome, a.cause, a.ended_by, a.start_state, a.end_state });
    a.samples.clear();
    a.samples.shrink_to_fit();
    report_.attempts.push_back(std::move(*attempt));
    report_.counted_attempts = ledger_.countedAttempts();
  }
  if (end.ends)
  {
    report_.running = false;
    report_.success = end.success;
    report_.exit_reason = end.success ? "" : end.reason;
    report_.end_s = now_s;
    report_.counted_attempts = ledger_.countedAttempts();
  }
  // The state is complete before anyone hears of it.
  if (attempt)
  {
    RuntimeEvent ev;
    ev.type = RuntimeEvent::Type::ATTEMPT_ENDED;
    ev.task = name_;
    ev.time_s = now_s;
    ev.attempt_index = attempt_index;
    ev.counted_attempts = ledger_.countedAttempts();
    ev.attempt = report_.attempts.back();
    context_->emit(ev);
  }
  if (end.ends)
  {
    RuntimeEvent ev;
    ev.type = RuntimeEvent::Type::TASK_ENDED;
    ev.task = name_;
    ev.time_s = now_s;
    ev.attempt_index = int(report_.attempts.size());
    ev.counted_attempts = ledger_.countedAttempts();
    ev.success = end.success;
    ev.reason = report_.exit_reason;
    context_->emit(ev);
  }
}

std::vector<JointHeadroom> TaskRun::headroom() const
{
  std::vector<JointHeadroom> out;
  if (!in_flight_ || !current_strategy_ || !context_->joints)
    return out;
  const JointStateReading& r = context_->joints->latest();
  std::vector<std::string> joints;
  for (const auto& lim : current_limits_)
    joints.push_back(lim.joint);
  if (headroom_index_.wanted() != joints)
    headroom_index_.setWanted(joints);
  const std::vector<int>& index = headroom_index_.indicesIn(r.names);
  for (size_t k = 0; k < current_limits_.size(); ++k)
  {
    JointHeadroom h;
    h.joint = current_limits_[k].joint;
    h.limit_nm = current_limits_[k].limit_nm;
    h.effort_nm = JointIndexMap::valueAt(r.effort_nm, index[k]);
    h.headroom_nm = h.limit_nm - std::fabs(h.effort_nm);
    h.ratio = std::fabs(h.effort_nm) / h.limit_nm;
    out.push_back(h);
  }
  return out;
}

}  // namespace adaptive_bt::runtime
