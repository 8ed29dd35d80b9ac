#include "adaptive_bt/runtime/adaptive_task_validation.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace adaptive_bt
{
namespace
{
std::string joined(const std::vector<std::string>& names)
{
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("none") : out;
}

std::string paramsText(const std::map<std::string, std::string>& params)
{
  std::string out;
  for (const auto& [k, v] : params)
    out += (out.empty() ? "" : ";") + k + "=" + v;
  return out.empty() ? std::string("none") : out;
}

void checkPluginElement(const PluginElementSpec& p, const PluginDirectory& directory, std::vector<SpecProblem>& out)
{
  if (p.name.empty())
    return;  // reported by the parser
  const std::string kind = toStr(p.kind);
  if (const auto existing = directory.findInstance(p.kind, p.name))
  {
    if (p.type && *p.type != existing->type)
      out.push_back({ p.where, kind + " '" + p.name + "' already exists with type " + existing->type + ", not " +
                                   *p.type + "; give each its own name" });
    // With a type the element is a whole definition, so no parameters means the defaults; a
    // reference to an existing instance is the bare name (or the same parameters again).
    else if ((p.type || !p.params.empty()) && p.params != existing->params)
      out.push_back({ p.where, kind + " '" + p.name + "' already exists with other parameters (" +
                                   paramsText(existing->params) + "); give each configuration its own name" });
    return;
  }
  if (!p.type)
  {
    if (p.from_attribute)
      out.push_back({ p.where, kind + " '" + p.name + "' (" + kind + "=\"" + p.name +
                                   "\" of the task) does not exist; existing " + kind +
                                   " instances: " + joined(directory.instanceNames(p.kind)) });
    else
      out.push_back({ p.where, "<" + p.tag + " name=\"" + p.name + "\"> names no existing " + kind +
                                   " instance and has no type attribute; give type=\"pkg/ClassName\" (known: " +
                                   joined(directory.knownTypes(p.kind)) + ")" });
    return;
  }
  const auto known = directory.knownTypes(p.kind);
  if (std::find(known.begin(), known.end(), *p.type) == known.end())
    out.push_back({ p.where, std::string("no ") + baseClassOf(p.kind) + " plugin named '" + *p.type + "'; " +
                                 (known.empty() ? std::string("none are known") : "known: " + joined(known)) });
}

}  // namespace

std::vector<SpecProblem> validateAdaptiveTask(const AdaptiveTaskSpec& s, const PluginDirectory& directory)
{
  std::vector<SpecProblem> out;
  const std::string owner = "<AdaptiveTask name=\"" + s.name + "\">";
  if (s.max_attempts < 1)
    out.push_back({ s.where, owner + ": max_attempts must be at least 1, found " + std::to_string(s.max_attempts) });
  if (s.max_total_attempts != 0 && s.max_total_attempts < s.max_attempts)
    out.push_back({ s.where, owner + ": max_total_attempts (" + std::to_string(s.max_total_attempts) +
                                 ") must be at least max_attempts (" + std::to_string(s.max_attempts) + ")" });
  if (s.max_total_attempts < 0)
    out.push_back({ s.where, owner + ": max_total_attempts must not be negative" });
  if (!(s.sensor_timeout_s >= 0.0) || !std::isfinite(s.sensor_timeout_s))
    out.push_back({ s.where, owner + ": sensor_timeout_s must be a number >= 0 (seconds), found " +
                                 formatDouble(s.sensor_timeout_s) });
  if (!(s.state_bin_width > 0.0) || !std::isfinite(s.state_bin_width))
    out.push_back(
        { s.where, owner + ": state_bin_width must be a positive number, found " + formatDouble(s.state_bin_width) });
  if (!(s.state_window_lo <= s.state_window_hi) || !std::isfinite(s.state_window_lo) ||
      !std::isfinite(s.state_window_hi))
    out.push_back({ s.where, owner + ": state_window must be 's_L;s_U' with s_L <= s_U, found " +
                                 formatDouble(s.state_window_lo) + ";" + formatDouble(s.state_window_hi) });
  if (s.strategies.empty())
    out.push_back({ s.where, owner + " has no <Strategy>" });
  if (s.strategies.size() > kMaxStrategiesPerTask)
    out.push_back({ s.where, owner + " lists " + std::to_string(s.strategies.size()) + " strategies; at most " +
                                 std::to_string(kMaxStrategiesPerTask) +
                                 " are supported (the selectors' strategy sets)" });
  if (!s.selector)
    out.push_back({ s.where, owner + " names no selector (a <Selector> element or selector=\"NAME\")" });

  std::set<std::string> strategy_names;
  for (const auto& p : s.strategies)
    if (!p.name.empty() && !strategy_names.insert(p.name).second)
      out.push_back({ p.where, "strategy '" + p.name + "' is listed twice" });
  std::set<std::string> condition_names;
  for (const auto* list : { &s.task_conditions, &s.strategy_conditions })
    for (const auto& p : *list)
      if (!p.name.empty() && !condition_names.insert(p.name).second)
        out.push_back({ p.where, "condition '" + p.name + "' is listed twice" });

  for (const PluginElementSpec* p : s.pluginElements())
    checkPluginElement(*p, directory, out);

  if (!s.name.empty())
    if (const AdaptiveTaskSpec* earlier = directory.findTask(s.name))
      if (earlier->definition != s.definition)
        out.push_back({ s.where, "adaptive task '" + s.name + "' is already defined differently (at " +
                                     earlier->where.str() + "); give each task its own name" });
  return out;
}

}  // namespace adaptive_bt
