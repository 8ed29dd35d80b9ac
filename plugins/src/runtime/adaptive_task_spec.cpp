#include "adaptive_bt/runtime/adaptive_task_spec.h"

#include <cctype>
#include <set>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
const char* toStr(PluginKind kind)
{
  switch (kind)
  {
    case PluginKind::STRATEGY:
      return "strategy";
    case PluginKind::CONDITION:
      return "condition";
    case PluginKind::SELECTOR:
      return "selector";
    case PluginKind::ESTIMATOR:
      return "estimator";
  }
  return "?";
}

const char* baseClassOf(PluginKind kind)
{
  switch (kind)
  {
    case PluginKind::STRATEGY:
      return "adaptive_bt::Strategy";
    case PluginKind::CONDITION:
      return "adaptive_bt::Condition";
    case PluginKind::SELECTOR:
      return "adaptive_bt::StrategySelector";
    case PluginKind::ESTIMATOR:
      return "adaptive_bt::TaskStateEstimator";
  }
  return "?";
}

std::vector<const PluginElementSpec*> AdaptiveTaskSpec::pluginElements() const
{
  std::vector<const PluginElementSpec*> out;
  if (selector)
    out.push_back(&*selector);
  if (estimator)
    out.push_back(&*estimator);
  for (const auto* list : { &strategies, &task_conditions, &strategy_conditions })
    for (const auto& p : *list)
      out.push_back(&p);
  return out;
}

namespace
{
bool isIdentifier(const std::string& s)
{
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
    return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  return true;
}

SourceLocation whereOf(const XmlElement& e)
{
  return { e.fileName(), e.line };
}

/// Reads one attribute into `out`, or records why it does not convert.
template <typename T>
void readAttribute(const XmlElement& e, const char* key, T& out, const std::string& owner,
                   std::vector<SpecProblem>& problems)
{
  const std::string* text = e.attribute(key);
  if (!text)
    return;
  try
  {
    out = convertFromString<T>(*text);
  }
  catch (const std::exception& ex)
  {
    problems.push_back({ whereOf(e), owner + ": " + key + "=\"" + *text + "\": " + ex.what() });
  }
}

PluginElementSpec pluginElement(const XmlElement& c, PluginKind kind, std::vector<SpecProblem>& problems)
{
  PluginElementSpec p;
  p.tag = c.tag;
  p.kind = kind;
  p.where = whereOf(c);
  const std::string* name = c.attribute("name");
  if (!name || name->empty())
    problems.push_back({ p.where, "<" + c.tag + "> needs a name attribute (the instance name)" });
  else if (kind == PluginKind::STRATEGY && !isIdentifier(*name))
    // A strategy's name becomes part of its node IDs and of the scripts the task expands to.
    problems.push_back(
        { p.where, "<Strategy> needs a name that is an identifier (letters, digits, _), found '" + *name + "'" });
  else
    p.name = *name;
  if (const std::string* type = c.attribute("type"))
    p.type = *type;
  for (const auto& [key, value] : c.attributes)
    if (key != "name" && key != "type")
      p.params[key] = value;
  if (!c.children.empty())
    problems.push_back({ p.where, "<" + c.tag + "> takes attributes (its parameters), not child elements" });
  return p;
}

}  // namespace

ParsedAdaptiveTask parseAdaptiveTask(const XmlElement& e)
{
  ParsedAdaptiveTask out;
  AdaptiveTaskSpec& s = out.spec;
  auto& problems = out.problems;
  s.where = whereOf(e);
  s.definition = writeXml(e);

  static const std::set<std::string> kTaskAttributes = {
    "name",      "max_attempts", "max_total_attempts", "selector",
    "estimator", "state_window", "state_bin_width",    "sensor_timeout_s"
  };
  for (const auto& [key, value] : e.attributes)
    if (!kTaskAttributes.count(key))
      problems.push_back({ s.where, "<AdaptiveTask>: unknown attribute '" + key +
                                        "'; expected name, max_attempts, max_total_attempts, selector, estimator, "
                                        "state_window, state_bin_width, sensor_timeout_s" });
  const std::string* name = e.attribute("name");
  if (!name || !isIdentifier(*name))
    problems.push_back({ s.where, "<AdaptiveTask> needs a name that is an identifier (letters, digits, _), found '" +
                                      (name ? *name : std::string()) + "'" });
  else
    s.name = *name;
  const std::string owner = "<AdaptiveTask name=\"" + s.name + "\">";
  readAttribute(e, "max_attempts", s.max_attempts, owner, problems);
  readAttribute(e, "max_total_attempts", s.max_total_attempts, owner, problems);
  readAttribute(e, "state_bin_width", s.state_bin_width, owner, problems);
  readAttribute(e, "sensor_timeout_s", s.sensor_timeout_s, owner, problems);
  if (const std::string* w = e.attribute("state_window"))
  {
    std::vector<double> window;
    readAttribute(e, "state_window", window, owner, problems);
    if (window.size() == 2)
    {
      s.state_window_lo = window[0];
      s.state_window_hi = window[1];
    }
    else if (!window.empty())
      problems.push_back({ s.where, owner + ": state_window must be two numbers 's_L;s_U', found '" + *w + "'" });
  }
  if (const std::string* v = e.attribute("selector"))
  {
    PluginElementSpec p;
    p.tag = "Selector";
    p.kind = PluginKind::SELECTOR;
    p.name = *v;
    p.where = s.where;
    p.from_attribute = true;
    s.selector = p;
  }
  if (const std::string* v = e.attribute("estimator"))
  {
    PluginElementSpec p;
    p.tag = "Estimator";
    p.kind = PluginKind::ESTIMATOR;
    p.name = *v;
    p.where = s.where;
    p.from_attribute = true;
    s.estimator = p;
  }

  for (const XmlElement& c : e.children)
  {
    if (c.tag == "Strategy")
      s.strategies.push_back(pluginElement(c, PluginKind::STRATEGY, problems));
    else if (c.tag == "TaskCondition")
      s.task_conditions.push_back(pluginElement(c, PluginKind::CONDITION, problems));
    else if (c.tag == "StrategyCondition")
      s.strategy_conditions.push_back(pluginElement(c, PluginKind::CONDITION, problems));
    else if (c.tag == "Selector" || c.tag == "Estimator")
    {
      const bool is_selector = c.tag == "Selector";
      auto& slot = is_selector ? s.selector : s.estimator;
      if (slot)
      {
        const bool from_attribute = slot->from_attribute;
        problems.push_back({ whereOf(c), std::string("the ") + (is_selector ? "selector" : "estimator") +
                                             " is given twice (" +
                                             (from_attribute ? "attribute and element" : "two elements") + ")" });
      }
      else
        slot = pluginElement(c, is_selector ? PluginKind::SELECTOR : PluginKind::ESTIMATOR, problems);
    }
    else if (c.tag == "Setup" || c.tag == "Exit" || c.tag == "Recovery")
    {
      auto& slot = c.tag == "Setup" ? s.setup : c.tag == "Exit" ? s.exit : s.recovery;
      if (slot)
        problems.push_back({ whereOf(c), "<" + c.tag + "> is given twice" });
      else if (c.children.size() != 1)
        problems.push_back({ whereOf(c), "<" + c.tag +
                                             "> must hold exactly one node (use a Sequence for several), found " +
                                             std::to_string(c.children.size()) });
      else
        slot = c.children.front();
    }
    else
      problems.push_back({ whereOf(c), "<AdaptiveTask> cannot contain <" + c.tag +
                                           ">; expected Strategy, TaskCondition, StrategyCondition, Selector, "
                                           "Estimator, Setup, Exit or Recovery" });
  }
  return out;
}

void throwIfProblems(const std::vector<SpecProblem>& problems, const std::string& task_name)
{
  if (problems.empty())
    return;
  const SpecProblem& first = problems.front();
  std::string message = first.message;
  if (problems.size() > 1)
  {
    message += "\n  and " + std::to_string(problems.size() - 1) + " more problem" + (problems.size() > 2 ? "s" : "") +
               " in <AdaptiveTask name=\"" + task_name + "\">:";
    for (size_t i = 1; i < problems.size(); ++i)
      message += "\n  " + problems[i].where.str() + ": " + problems[i].message;
  }
  throw LoadError(first.where.file, first.where.line, message);
}

}  // namespace adaptive_bt
