#include "adaptive_bt/report/report_documents.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "common/fixed_decimals.h"

namespace adaptive_bt::report
{
namespace
{
using tools::fixedDecimals;

/// A Markdown table cell: '|' and line breaks would break the row.
std::string cell(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out.empty() ? std::string("—") : out;
}

std::string jsonString(const std::string& text)
{
  std::string out = "\"";
  for (unsigned char c : text)
  {
    if (c == '"' || c == '\\')
      out += std::string("\\") + char(c);
    else if (c == '\n')
      out += "\\n";
    else if (c < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
      out += escaped;
    }
    else
      out += char(c);
  }
  return out + "\"";
}

/// JSON has no NaN or infinity: an unknown number is null.
std::string jsonNumber(double value)
{
  if (!std::isfinite(value))
    return "null";
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

const RecordedLimit* limitOf(const RecordedAttempt& attempt, const std::string& joint)
{
  for (const RecordedLimit& limit : attempt.limits)
    if (limit.joint == joint)
      return &limit;
  return nullptr;
}

std::string peakVersusLimit(const TrialRecord& trial, const RecordedAttempt& attempt)
{
  const std::string joint = limitingJoint(trial, attempt);
  if (joint.empty())
    return "— (no limit)";
  const double peak = peakAbsEffort(trial, attempt, joint);
  const double limit = limitOf(attempt, joint)->limit_nm;
  if (std::isnan(peak))
    return joint + " — / " + fixedDecimals(limit, 2) + " N·m (no samples)";
  return joint + " " + fixedDecimals(peak, 2) + " / " + fixedDecimals(limit, 2) + " N·m (" +
         fixedDecimals(100.0 * peak / limit, 0) + " %)";
}

std::string counted(const RecordedAttempt& attempt)
{
  if (!attempt.counted)
    return "undecided";
  return *attempt.counted ? "yes" : "no";
}

std::string trialSummary(const TrialRecord& t)
{
  int attempts_counted = 0;
  for (const auto& a : t.attempts)
    attempts_counted += a.counted.value_or(false) ? 1 : 0;
  std::string s = "Run `" + t.run + "`, trial index " + std::to_string(t.trial_index) + ", device `" +
                  t.device_instance + "`" + (t.ablation.empty() ? "" : ", ablation " + t.ablation) + ", started " +
                  t.started_utc + ": ";
  if (!t.success)
    return s + "**no result recorded** (the trial was cut off); " + std::to_string(t.attempts.size()) +
           " attempt(s) recorded, " + std::to_string(attempts_counted) + " counted.";
  s += *t.success ? "**succeeded**" : "**failed**";
  s += " after " + std::to_string(t.counted_attempts) + " counted attempt(s) of " + std::to_string(t.attempts.size()) +
       " in " + fixedDecimals(t.duration_s, 1) + " s";
  return s + (t.result_reason.empty() ? "." : ": " + t.result_reason + ".");
}
}  // namespace

std::string attemptTableMarkdown(const std::string& title, const std::vector<TrialRecord>& trials)
{
  std::ostringstream o;
  o << "# " << title << "\n";
  if (trials.empty())
    o << "\nNo adaptive task ran: no attempt was recorded.\n";
  for (const TrialRecord& t : trials)
  {
    o << "\n## Task `" << t.task << "`, trial " << t.id << "\n\n" << trialSummary(t) << "\n\n";
    o << "| attempt | strategy | outcome | ended by | duration (s) | peak effort vs limit | counted | reason |\n";
    o << "|---:|---|---|---|---:|---|---|---|\n";
    for (const RecordedAttempt& a : t.attempts)
      o << "| " << a.index + 1 << " | " << cell(a.strategy) << " | " << cell(a.outcome) << " | " << cell(a.ended_by)
        << " | " << fixedDecimals(a.duration_s, 2) << " | " << cell(peakVersusLimit(t, a)) << " | " << counted(a)
        << " | " << cell(a.reason) << " |\n";
  }
  return o.str();
}

std::string trialLimitingJoint(const TrialRecord& trial)
{
  std::string by_ratio, by_effort;
  double best_ratio = -1.0, best_effort = -1.0;
  for (const RecordedAttempt& a : trial.attempts)
  {
    for (const RecordedLimit& limit : a.limits)
    {
      const double peak = peakAbsEffort(trial, a, limit.joint);
      if (!std::isnan(peak) && peak / limit.limit_nm > best_ratio)
      {
        best_ratio = peak / limit.limit_nm;
        by_ratio = limit.joint;
      }
    }
    for (const std::string& joint : trial.joint_names)
    {
      const double peak = peakAbsEffort(trial, a, joint);
      if (!std::isnan(peak) && peak > best_effort)
      {
        best_effort = peak;
        by_effort = joint;
      }
    }
  }
  return by_ratio.empty() ? by_effort : by_ratio;
}

std::string timelineJson(const std::string& title, const std::vector<TrialRecord>& trials)
{
  std::ostringstream o;
  o << "{\"title\":" << jsonString(title) << ",\"trials\":[";
  for (size_t i = 0; i < trials.size(); ++i)
  {
    const TrialRecord& t = trials[i];
    const std::string joint = trialLimitingJoint(t);
    size_t column = t.joint_names.size();
    for (size_t j = 0; j < t.joint_names.size(); ++j)
      if (t.joint_names[j] == joint)
        column = j;
    const double t0_s = t.attempts.empty() ? 0.0 : t.attempts.front().started_at_s;
    o << (i ? "," : "") << "\n{\"trial\":" << t.id << ",\"task\":" << jsonString(t.task)
      << ",\"joint\":" << jsonString(joint) << ",\"success\":" << (t.success ? (*t.success ? "true" : "false") : "null")
      << ",\"attempts\":[";
    for (size_t k = 0; k < t.attempts.size(); ++k)
    {
      const RecordedAttempt& a = t.attempts[k];
      const RecordedLimit* limit = limitOf(a, joint);
      o << (k ? "," : "") << "\n {\"attempt\":" << a.index + 1 << ",\"strategy\":" << jsonString(a.strategy)
        << ",\"outcome\":" << jsonString(a.outcome) << ",\"ended_by\":" << jsonString(a.ended_by)
        << ",\"counted\":" << (a.counted ? (*a.counted ? "true" : "false") : "null")
        << ",\"start_s\":" << jsonNumber(a.started_at_s - t0_s) << ",\"duration_s\":" << jsonNumber(a.duration_s)
        << ",\"limit_nm\":" << (limit ? jsonNumber(limit->limit_nm) : "null") << ",\"t_s\":[";
      for (size_t s = 0; s < a.t_s.size(); ++s)
        o << (s ? "," : "") << jsonNumber(a.started_at_s - t0_s + a.t_s[s]);
      o << "],\"effort_nm\":[";
      for (size_t s = 0; s < a.effort_nm.size(); ++s)
        o << (s ? "," : "")
          << jsonNumber(column < a.effort_nm[s].size() ? a.effort_nm[s][column]
                                                       : std::numeric_limits<double>::quiet_NaN());
      o << "]}";
    }
    o << "]}";
  }
  o << "\n]}\n";
  return o.str();
}

}  // namespace adaptive_bt::report
