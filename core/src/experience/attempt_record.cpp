#include "adaptive_bt/experience/attempt_record.h"

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
const char* toStr(AttemptOutcome outcome)
{
  switch (outcome)
  {
    case AttemptOutcome::TASK_COMPLETE:
      return "task_complete";
    case AttemptOutcome::CONDITION_FIRED:
      return "condition_fired";
    case AttemptOutcome::STRATEGY_FINISHED:
      return "strategy_finished";
    case AttemptOutcome::STRATEGY_FAILED:
      return "strategy_failed";
    case AttemptOutcome::HALTED:
      return "halted";
    case AttemptOutcome::SENSOR_FAULT:
      return "sensor_fault";
  }
  return "?";
}

const char* toStr(ReattemptCause cause)
{
  switch (cause)
  {
    case ReattemptCause::COUNTED:
      return "counted";
    case ReattemptCause::REGRASP:
      return "regrasp";
    case ReattemptCause::STRATEGY_SWITCH:
      return "strategy_switch";
    case ReattemptCause::NOT_COUNTED:
      return "not_counted";
  }
  return "?";
}

AttemptOutcome attemptOutcomeFromString(const std::string& text)
{
  for (auto o : { AttemptOutcome::TASK_COMPLETE, AttemptOutcome::CONDITION_FIRED, AttemptOutcome::STRATEGY_FINISHED,
                  AttemptOutcome::STRATEGY_FAILED, AttemptOutcome::HALTED, AttemptOutcome::SENSOR_FAULT })
    if (text == toStr(o))
      return o;
  throw RuntimeError("unknown attempt outcome '" + text +
                     "'; expected task_complete, condition_fired, strategy_finished, strategy_failed, halted or "
                     "sensor_fault");
}

ReattemptCause reattemptCauseFromString(const std::string& text)
{
  for (auto c : { ReattemptCause::COUNTED, ReattemptCause::REGRASP, ReattemptCause::STRATEGY_SWITCH,
                  ReattemptCause::NOT_COUNTED })
    if (text == toStr(c))
      return c;
  throw RuntimeError("unknown re-attempt cause '" + text +
                     "'; expected counted, regrasp, strategy_switch or not_counted");
}

}  // namespace adaptive_bt
