#include <cmath>
#include <cstdio>
#include <sstream>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/runtime_event.h"

namespace adaptive_bt
{
namespace
{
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

/// JSON has no NaN or infinity: they are written as null.
std::string number(double v)
{
  return std::isfinite(v) ? formatDouble(v) : std::string("null");
}

std::string quoted(const std::string& s)
{
  return "\"" + jsonEscape(s) + "\"";
}

void writeSelection(std::ostringstream& o, const Selection& selection)
{
  o << ",\"strategy\":" << quoted(selection.strategy) << ",\"parameter\":" << number(selection.parameter)
    << ",\"why\":" << quoted(selection.reason) << ",\"candidates\":[";
  for (size_t i = 0; i < selection.assessments.size(); ++i)
  {
    const auto& a = selection.assessments[i];
    o << (i ? "," : "") << "{\"strategy\":" << quoted(a.strategy) << ",\"feasible\":" << (a.feasible ? "true" : "false")
      << ",\"t_est_s\":" << number(a.t_est_s) << ",\"samples\":" << a.samples;
    if (!a.limiting_joint.empty())
      o << ",\"limiting_joint\":" << quoted(a.limiting_joint) << ",\"effort_nm\":" << number(a.effort_nm)
        << ",\"limit_nm\":" << number(a.limit_nm);
    if (!a.note.empty())
      o << ",\"note\":" << quoted(a.note);
    o << "}";
  }
  o << "]";
}

void writeAttempt(std::ostringstream& o, const AttemptReport& attempt)
{
  const auto& r = attempt.record;
  o << ",\"strategy\":" << quoted(r.strategy) << ",\"parameter\":" << number(r.parameter)
    << ",\"outcome\":" << quoted(toStr(r.outcome)) << ",\"ended_by\":" << quoted(r.ended_by)
    << ",\"reason\":" << quoted(r.reason) << ",\"cause\":" << quoted(toStr(r.cause))
    << ",\"state_known\":" << (r.state_known ? "true" : "false");
  // An unknown state is null, never a made-up number.
  o << ",\"start_state\":" << (r.state_known ? number(r.start_state) : "null")
    << ",\"end_state\":" << (r.state_known ? number(r.end_state) : "null") << ",\"duration_s\":" << number(r.duration_s)
    << ",\"samples\":" << attempt.sample_count;
  if (attempt.counted_decided)
    o << ",\"counted\":" << (attempt.counted ? "true" : "false");
  else
    o << ",\"counted\":null";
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
    case RuntimeEvent::Type::PLUGIN_ERROR:
      return "plugin_error";
    case RuntimeEvent::Type::STOP_REQUESTED:
      return "stop_requested";
    case RuntimeEvent::Type::NODE_FAILED:
      return "node_failed";
  }
  return "?";
}

std::string RuntimeEvent::toJson() const
{
  std::ostringstream o;
  o << "{\"event\":" << quoted(toStr(type)) << ",\"task\":" << quoted(task) << ",\"time_s\":" << number(time_s)
    << ",\"attempt\":" << attempt_index << ",\"counted_attempts\":" << counted_attempts;
  switch (type)
  {
    case Type::STRATEGY_SELECTED:
    case Type::SELECTION_FAILED:
      writeSelection(o, selection);
      break;
    case Type::ATTEMPT_ENDED:
      writeAttempt(o, attempt);
      break;
    case Type::TASK_ENDED:
      o << ",\"success\":" << (success ? "true" : "false");
      if (!reason.empty())
        o << ",\"reason\":" << quoted(reason);
      break;
    case Type::PLUGIN_ERROR:
    case Type::NODE_FAILED:
      o << ",\"plugin\":" << quoted(plugin) << ",\"reason\":" << quoted(reason);
      break;
    case Type::TASK_STARTED:
    case Type::STOP_REQUESTED:
      if (!reason.empty())
        o << ",\"reason\":" << quoted(reason);
      break;
  }
  o << "}";
  return o.str();
}

}  // namespace adaptive_bt
