#include "executor_parameters.h"

#include <ros/names.h>
#include <ros/param.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "adaptive_bt/core/factory.h"

namespace adaptive_bt::nodelets
{
namespace
{
std::string typeName(const XmlRpc::XmlRpcValue& v)
{
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a number";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a dictionary";
    default:
      return "a value of another type";
  }
}

[[noreturn]] void fail(const std::string& name, const std::string& what)
{
  throw std::runtime_error("parameter ~" + name + ": " + what);
}

/// Reads ~name when it is set; false when it is not. Only names of executorParameterNames(): a
/// name read but not listed there would be refused as unknown when set.
bool lookup(const ros::NodeHandle& pnh, const std::string& name, XmlRpc::XmlRpcValue& value)
{
  const std::vector<std::string>& known = executorParameterNames();
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw std::logic_error("readExecutorParameters: ~" + name + " is read but missing from executorParameterNames()");
  return pnh.getParam(name, value);
}

/// $ROS_HOME/reports, or $HOME/.ros/reports as ROS itself defaults ROS_HOME.
std::string defaultReportDir()
{
  const char* ros_home = std::getenv("ROS_HOME");
  if (ros_home && *ros_home)
    return std::string(ros_home) + "/reports";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/.ros/reports";
}

void readString(const ros::NodeHandle& pnh, const std::string& name, std::string& out, bool required = false)
{
  XmlRpc::XmlRpcValue v;
  if (!lookup(pnh, name, v))
  {
    if (required)
      fail(name, "not set; expected a string");
    return;
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
    fail(name, "is " + typeName(v) + "; expected a string");
  out = static_cast<std::string>(v);
  if (required && out.empty())
    fail(name, "is empty; expected a string");
}

void readBool(const ros::NodeHandle& pnh, const std::string& name, bool& out)
{
  XmlRpc::XmlRpcValue v;
  if (!lookup(pnh, name, v))
    return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean)
    fail(name, "is " + typeName(v) + "; expected true or false");
  out = static_cast<bool>(v);
}

void readRate(const ros::NodeHandle& pnh, const std::string& name, double& out)
{
  XmlRpc::XmlRpcValue v;
  if (!lookup(pnh, name, v))
    return;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
    out = static_cast<int>(v);
  else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    out = static_cast<double>(v);
  else
    fail(name, "is " + typeName(v) + "; expected a rate in Hz");
  if (!(out > 0.0) || !std::isfinite(out))
    fail(name, "is " + std::to_string(out) + "; expected a rate above 0 Hz");
}

int64_t readInt(const ros::NodeHandle& pnh, const std::string& name, int64_t fallback, int64_t min_value)
{
  XmlRpc::XmlRpcValue v;
  if (!lookup(pnh, name, v))
    return fallback;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeInt)
    fail(name, "is " + typeName(v) + "; expected a whole number");
  const int64_t out = static_cast<int>(v);
  if (out < min_value)
    fail(name, "is " + std::to_string(out) + "; expected at least " + std::to_string(min_value));
  return out;
}

/// "my_pkg/ToolChangerProvider" → "tool_changer_provider".
std::string defaultProviderName(const std::string& type)
{
  const std::string cls = type.substr(type.find('/') == std::string::npos ? 0 : type.find('/') + 1);
  std::string out;
  for (size_t i = 0; i < cls.size(); ++i)
  {
    const char c = cls[i];
    if (std::isupper(static_cast<unsigned char>(c)))
    {
      if (i > 0)
        out += '_';
      out += char(std::tolower(static_cast<unsigned char>(c)));
    }
    else
      out += c;
  }
  return out;
}

/// ~resource_providers: read first, since the providers' names are namespaces of their own.
std::vector<ProviderSpec> readProviders(const ros::NodeHandle& pnh)
{
  std::vector<ProviderSpec> providers;
  XmlRpc::XmlRpcValue v;
  if (lookup(pnh, "resource_providers", v))
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
      fail("resource_providers", "is " + typeName(v) + "; expected a list of {name: N, type: pkg/Class} or pkg/Class");
    for (int i = 0; i < v.size(); ++i)
    {
      const std::string where = "resource_providers[" + std::to_string(i) + "]";
      ProviderSpec spec;
      if (v[i].getType() == XmlRpc::XmlRpcValue::TypeString)
      {
        spec.type = static_cast<std::string>(v[i]);
        spec.name = defaultProviderName(spec.type);
      }
      else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeStruct)
      {
        for (auto it = v[i].begin(); it != v[i].end(); ++it)
          if (it->first != "name" && it->first != "type")
            fail(where, "has the key '" + it->first + "'; expected only name and type");
        if (!v[i].hasMember("type") || v[i]["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
          fail(where, "has no string 'type'; expected {name: N, type: pkg/Class}");
        spec.type = static_cast<std::string>(v[i]["type"]);
        if (v[i].hasMember("name"))
        {
          if (v[i]["name"].getType() != XmlRpc::XmlRpcValue::TypeString)
            fail(where + ".name", "is " + typeName(v[i]["name"]) + "; expected a string");
          spec.name = static_cast<std::string>(v[i]["name"]);
        }
        else
          spec.name = defaultProviderName(spec.type);
      }
      else
        fail(where, "is " + typeName(v[i]) + "; expected {name: N, type: pkg/Class} or pkg/Class");
      if (spec.type.empty() || spec.name.empty())
        fail(where, "has an empty name or type");
      for (const auto& other : providers)
        if (other.name == spec.name)
          fail(where, "repeats the name '" + spec.name + "'; each provider needs its own (its parameters are ~NAME/)");
      providers.push_back(spec);
    }
  }
  return providers;
}

/// The executor's private parameters as the master has them: the top-level names under its
/// private namespace (a provider's ~NAME/… counts once, as NAME).
std::vector<std::string> privateParameterNames(const ros::NodeHandle& pnh)
{
  std::vector<std::string> names;
  XmlRpc::XmlRpcValue all;
  if (!ros::param::get(pnh.getNamespace(), all) || all.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    return names;
  for (auto it = all.begin(); it != all.end(); ++it)
    names.push_back(it->first);
  return names;
}
}  // namespace

const std::vector<std::string>& executorParameterNames()
{
  // What readExecutorParameters() reads, in the order of docs/executor.md's table.
  static const std::vector<std::string> names = {
    "tree",
    "plugins",
    "experience",
    "report_dir",
    "run",
    "ablation",
    "device_instance",
    "seed",
    "trial_index",
    "include_earlier_trials",
    "min_tick_rate_hz",
    "heartbeat_rate_hz",
    "status_rate_hz",
    "tick_thread_priority",
    "resource_providers",
    "joint_states_topic",
    "arm_action",
    "gripper_action",
    "base_action",
    "heartbeat_topic",
    "fault_topic",
    "gripper_joint",
    "perception_action",
    "planning_action",
    "wait_for_perception_planning",
    "direct_stop",
    "arm_stop_topic",
  };
  return names;
}

const std::vector<std::string>& rosPrivateParameterNames()
{
  // actionlib's server of ~run_task reads ~run_task/status_frequency and
  // ~run_task/status_list_timeout, and searches upwards for actionlib_status_frequency.
  static const std::vector<std::string> names = { "run_task", "actionlib_status_frequency" };
  return names;
}

std::string checkParameterNames(const std::vector<std::string>& names, const std::vector<ProviderSpec>& providers)
{
  std::vector<std::string> known = executorParameterNames();
  for (const ProviderSpec& provider : providers)
    known.push_back(provider.name);
  const std::vector<std::string>& ros_names = rosPrivateParameterNames();
  std::vector<std::string> unknown;
  for (const std::string& name : names)
    if (std::find(known.begin(), known.end(), name) == known.end() &&
        std::find(ros_names.begin(), ros_names.end(), name) == ros_names.end())
      unknown.push_back(name);
  if (unknown.empty())
    return "";
  const std::vector<std::string> close = closeMatches(unknown.front(), known, 1);
  std::string message =
      "parameter ~" + unknown.front() + ": not a parameter of the executor (" +
      (close.empty() ? std::string("no known name is close") : "did you mean ~" + close.front() + "?") +
      "); its parameters are listed in docs/executor.md (\"Parameters\"), and a resource provider's "
      "go under ~NAME/ of its name in ~resource_providers";
  if (unknown.size() > 1)
  {
    message += "; also unknown:";
    for (size_t i = 1; i < unknown.size(); ++i)
      message += " ~" + unknown[i];
  }
  return message;
}

ExecutorParameters readExecutorParameters(const ros::NodeHandle& pnh)
{
  ExecutorParameters p;
  // The names first: a misspelt ~tre is reported as such, not as a missing ~tree.
  p.resource_providers = readProviders(pnh);
  const std::string unknown = checkParameterNames(privateParameterNames(pnh), p.resource_providers);
  if (!unknown.empty())
    throw std::runtime_error(unknown);
  readString(pnh, "tree", p.tree, true);

  XmlRpc::XmlRpcValue v;
  if (lookup(pnh, "plugins", v) && v.getType() == XmlRpc::XmlRpcValue::TypeString)
  {
    // From the command line (_plugins:="[a, b]") or a launch file's <param value="a b"/> the
    // list arrives as text: names separated by commas, semicolons or blanks, brackets optional.
    std::string text = static_cast<std::string>(v), name;
    for (char& c : text)
      if (c == '[' || c == ']' || c == ',' || c == ';')
        c = ' ';
    std::istringstream names(text);
    while (names >> name)
      p.plugins.push_back(name);
  }
  else if (lookup(pnh, "plugins", v))
  {
    if (v.getType() != XmlRpc::XmlRpcValue::TypeArray)
      fail("plugins", "is " + typeName(v) + "; expected a list of lookup names, e.g. [my_pkg/MyNodes]");
    for (int i = 0; i < v.size(); ++i)
    {
      if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString || static_cast<std::string>(v[i]).empty())
        fail("plugins[" + std::to_string(i) + "]", "is " + typeName(v[i]) + "; expected a lookup name (pkg/Class)");
      p.plugins.push_back(static_cast<std::string>(v[i]));
    }
  }
  readString(pnh, "experience", p.experience);
  if (p.experience.empty())
    fail("experience", "is empty; expected an SQLite file, or :memory:");
  p.report_dir = defaultReportDir();
  readString(pnh, "report_dir", p.report_dir);
  readString(pnh, "run", p.runtime.run);
  p.runtime.run = p.runtime.run.empty() ? "executor" : p.runtime.run;
  readString(pnh, "ablation", p.runtime.ablation);
  readString(pnh, "device_instance", p.runtime.device_instance);
  p.runtime.seed = uint64_t(readInt(pnh, "seed", 0, 0));
  p.runtime.trial_index = int(readInt(pnh, "trial_index", 0, 0));
  readBool(pnh, "include_earlier_trials", p.runtime.include_earlier_trials);
  readRate(pnh, "min_tick_rate_hz", p.min_tick_rate_hz);
  readRate(pnh, "heartbeat_rate_hz", p.heartbeat_rate_hz);
  readRate(pnh, "status_rate_hz", p.status_rate_hz);
  p.tick_thread_priority = int(readInt(pnh, "tick_thread_priority", 0, 0));
  if (p.tick_thread_priority > 99)
    fail("tick_thread_priority", "is " + std::to_string(p.tick_thread_priority) +
                                     "; expected 0 (default scheduling) or a SCHED_FIFO priority 1-99");
  readBool(pnh, "direct_stop", p.direct_stop);
  const std::pair<const char*, std::string*> names[] = {
    { "joint_states_topic", &p.joint_states_topic }, { "arm_action", &p.arm_action },
    { "gripper_action", &p.gripper_action },         { "base_action", &p.base_action },
    { "heartbeat_topic", &p.heartbeat_topic },       { "fault_topic", &p.fault_topic },
    { "gripper_joint", &p.gripper_joint },           { "arm_stop_topic", &p.arm_stop_topic },
  };
  // roscpp would refuse a malformed name only when a client or subscriber is made from it, in
  // words that name no parameter: checked here.
  const auto checkGraphName = [](const char* name, const std::string& value)
  {
    std::string why;
    if (!value.empty() && !ros::names::validate(value, why))
      fail(name, "is '" + value + "', not a valid ROS name (" + why + "); expected e.g. arm/execute_trajectory");
  };
  for (const auto& [name, value] : names)
  {
    readString(pnh, name, *value);
    if (value->empty())
      fail(name, "is empty; expected a name");
    checkGraphName(name, *value);
  }
  readString(pnh, "perception_action", p.perception_action);
  readString(pnh, "planning_action", p.planning_action);
  checkGraphName("perception_action", p.perception_action);
  checkGraphName("planning_action", p.planning_action);
  readBool(pnh, "wait_for_perception_planning", p.wait_for_perception_planning);
  if (p.wait_for_perception_planning && (p.perception_action.empty() || p.planning_action.empty()))
    fail("wait_for_perception_planning",
         "is true while ~perception_action or ~planning_action is empty; expected "
         "both actions named to wait for them");
  return p;
}

}  // namespace adaptive_bt::nodelets
