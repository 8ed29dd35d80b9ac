#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/core/xml_document.h"

namespace adaptive_bt
{
/// Where something was written: file and line ("<text>" for a document without a file).
struct SourceLocation
{
  std::string file;
  int line = 0;
  std::string str() const { return (file.empty() ? std::string("<text>") : file) + ":" + std::to_string(line); }
};

/// A problem found in an <AdaptiveTask> element, with where it was written.
struct SpecProblem
{
  SourceLocation where;
  std::string message;
};

/// The kinds of adaptive-BT plugin an <AdaptiveTask> names.
enum class PluginKind
{
  STRATEGY,
  CONDITION,
  SELECTOR,
  ESTIMATOR,
};
const char* toStr(PluginKind kind);
/// "adaptive_bt::Strategy" ...: the pluginlib base class of a kind.
const char* baseClassOf(PluginKind kind);

/// A plugin element of a task: `<Strategy name="low" type="pkg/Class" param="..."/>`.
struct PluginElementSpec
{
  std::string tag;  ///< Strategy, TaskCondition, StrategyCondition, Selector or Estimator
  PluginKind kind = PluginKind::STRATEGY;
  std::string name;                 ///< the instance name
  std::optional<std::string> type;  ///< absent: an instance created in code or by another task
  std::map<std::string, std::string> params;
  SourceLocation where;
  /// From a selector="NAME" or estimator="NAME" attribute of the task, not an element.
  bool from_attribute = false;
};

/// An <AdaptiveTask> element as plain data (stage 1 of the runtime's pipeline: parse; then
/// validate, instantiate, expand). Values are as written; checks on them belong to
/// validation, so the whole element can be reported at once.
struct AdaptiveTaskSpec
{
  std::string name;
  int max_attempts = 5;
  /// Every attempt, counted or not (a guard against endless regrasps); 0: 20 × max_attempts.
  int max_total_attempts = 0;
  double state_window_lo = 0.0;  ///< s_L of the appendix's window s_L <= s' − s <= s_U
  double state_window_hi = 0.0;  ///< s_U
  double state_bin_width = 0.05;
  /// After an attempt ended sensor_fault: how long (tree clock) the next attempt waits for the
  /// condition that fired to judge again before the task ends failed.
  double sensor_timeout_s = 2.0;
  std::vector<PluginElementSpec> strategies;
  std::vector<PluginElementSpec> task_conditions;
  std::vector<PluginElementSpec> strategy_conditions;
  /// From a <Selector>/<Estimator> element or a selector="NAME"/estimator="NAME" attribute
  /// (the latter without type: an existing instance).
  std::optional<PluginElementSpec> selector;
  std::optional<PluginElementSpec> estimator;
  /// The one node inside <Setup>, <Exit>, <Recovery>.
  std::optional<XmlElement> setup;
  std::optional<XmlElement> exit;
  std::optional<XmlElement> recovery;
  SourceLocation where;
  /// The element as written (writeXml), to tell a reload from a redefinition.
  std::string definition;

  int effectiveMaxTotalAttempts() const { return max_total_attempts > 0 ? max_total_attempts : 20 * max_attempts; }
  /// Every plugin element, in the order written.
  std::vector<const PluginElementSpec*> pluginElements() const;
};

struct ParsedAdaptiveTask
{
  AdaptiveTaskSpec spec;
  std::vector<SpecProblem> problems;  ///< empty when the element is well formed
};

/// Stage 1: reads an <AdaptiveTask> element into a spec. Never throws on bad content: every
/// problem of the element (unknown attribute or child, a value that does not convert, a plugin
/// element without a name...) is collected with its line.
///
/// \code
///   <AdaptiveTask name="tighten" max_attempts="5" max_total_attempts="100"
///                 state_window="-0.3;0.3" state_bin_width="0.05" selector="NAME" estimator="NAME">
///     <Selector .../> <Estimator .../> <Strategy .../>... <TaskCondition .../>...
///     <StrategyCondition .../>... <Setup>node</Setup> <Exit>node</Exit> <Recovery>node</Recovery>
///   </AdaptiveTask>
/// \endcode
ParsedAdaptiveTask parseAdaptiveTask(const XmlElement& element);

/// Throws LoadError naming every problem (the first one's file and line lead) when `problems`
/// is not empty.
void throwIfProblems(const std::vector<SpecProblem>& problems, const std::string& task_name);

}  // namespace adaptive_bt
