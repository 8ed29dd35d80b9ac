#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "adaptive_bt/runtime/adaptive_task_spec.h"

namespace adaptive_bt
{
/// What validation may ask about the plugin instances that exist and the types that can be
/// created (the runtime's instances and its PluginCatalog).
class PluginDirectory
{
public:
  struct Instance
  {
    std::string type;
    std::map<std::string, std::string> params;
  };
  virtual ~PluginDirectory() = default;
  virtual std::optional<Instance> findInstance(PluginKind kind, const std::string& name) const = 0;
  virtual std::vector<std::string> instanceNames(PluginKind kind) const = 0;
  /// Lookup names that can be created (in-process and through pluginlib).
  virtual std::vector<std::string> knownTypes(PluginKind kind) const = 0;
  /// A task loaded before under that name, or nullptr.
  virtual const AdaptiveTaskSpec* findTask(const std::string& name) const = 0;
};

/// Stage 2: checks the whole spec against what exists, without creating anything. Returns
/// every problem, each with the file and line of the element it concerns and what was
/// expected: numbers out of range, no strategy, no selector, a name used twice, an element
/// without type naming no existing instance, an unknown type (listing the known ones), an
/// existing instance named with another type or other parameters, a task redefined
/// differently. Problems that need the plugin itself (parameters, resources, the kind of a
/// condition) are found when instantiating.
/// The most strategies one adaptive task may list (the shipped selectors plan over strategy
/// sets held as 64-bit masks).
constexpr size_t kMaxStrategiesPerTask = 64;

std::vector<SpecProblem> validateAdaptiveTask(const AdaptiveTaskSpec& spec, const PluginDirectory& directory);

}  // namespace adaptive_bt
