#include "hardware_parameters.h"

#include <ros/param.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

#include "adaptive_bt/core/factory.h"

namespace adaptive_bt::nodelets
{
namespace
{
using XmlRpc::XmlRpcValue;

/// A parameter's value in words, for messages: 150, 0.5, true, the string 'fast', a list...
std::string describeValue(XmlRpcValue& value)
{
  switch (value.getType())
  {
    case XmlRpcValue::TypeBoolean:
      return static_cast<bool>(value) ? "true" : "false";
    case XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(value));
    case XmlRpcValue::TypeDouble:
    {
      char text[32];
      std::snprintf(text, sizeof(text), "%g", static_cast<double>(value));
      return text;
    }
    case XmlRpcValue::TypeString:
      return "the string '" + static_cast<std::string>(value) + "'";
    case XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpcValue::TypeStruct:
      return "a namespace of parameters";
    default:
      return "a value of another type (date or binary)";
  }
}

[[noreturn]] void refuse(const std::string& name, XmlRpcValue& value, const std::string& expected)
{
  throw std::runtime_error("parameter ~" + name + " is " + describeValue(value) + "; expected " + expected);
}

double readNumber(const std::string& name, XmlRpcValue& value, const std::string& expected)
{
  if (value.getType() == XmlRpcValue::TypeDouble)
    return static_cast<double>(value);
  if (value.getType() == XmlRpcValue::TypeInt)
    return static_cast<int>(value);
  refuse(name, value, expected);
}

/// How one known parameter is read into HardwareParameters.
struct KnownParameter
{
  std::string name;
  std::function<void(XmlRpcValue&, HardwareParameters&)> read;
};

/// A number above 0 and at most `max` (finite) into `field`.
KnownParameter positiveNumber(const std::string& name, double HardwareParameters::*field, const std::string& expected,
                              double max = std::numeric_limits<double>::max())
{
  return { name, [name, field, expected, max](XmlRpcValue& v, HardwareParameters& p)
           {
             const double number = readNumber(name, v, expected);
             if (!(number > 0.0) || !(number <= max))  // NaN and infinity too
               refuse(name, v, expected);
             p.*field = number;
           } };
}

const std::vector<KnownParameter>& knownParameterReaders()
{
  static const std::vector<KnownParameter> known = {
    { "hardware",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        if (v.getType() != XmlRpcValue::TypeString || static_cast<std::string>(v).empty())
          refuse("hardware", v, "the Hardware plugin's lookup name, pkg/Class");
        p.hardware = static_cast<std::string>(v);
      } },
    { "scene",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        if (v.getType() != XmlRpcValue::TypeString)
          refuse("scene", v, "the path of a scene YAML file");
        p.scene = static_cast<std::string>(v);
      } },
    { "seed",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        if (v.getType() != XmlRpcValue::TypeInt)
          refuse("seed", v, "an integer (the simulator's random seed)");
        p.seed = static_cast<int>(v);
      } },
    positiveNumber("real_time_factor", &HardwareParameters::real_time_factor,
                   "a number above 0 (simulated seconds per wall second)"),
    positiveNumber("tf_rate_hz", &HardwareParameters::tf_rate_hz, "a rate above 0 and at most 100 Hz", 100.0),
    positiveNumber("heartbeat_timeout_s", &HardwareParameters::heartbeat_timeout_s,
                   "a time above 0 s (the arm stops when no heartbeat came for that long)"),
    { "require_heartbeat",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        if (v.getType() != XmlRpcValue::TypeBoolean)
          refuse("require_heartbeat", v, "true or false");
        p.require_heartbeat = static_cast<bool>(v);
      } },
    { "driver",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        const std::string expected = "a namespace of the driver's own parameters (~driver/NAME: a string, number or "
                                     "true/false)";
        if (v.getType() != XmlRpcValue::TypeStruct)
          refuse("driver", v, expected);
        for (auto& [name, value] : v)
        {
          if (name == "scene" || name == "seed")
            refuse("driver/" + name, value, "nothing: set ~" + name + ", which the backend gets as '" + name + "'");
          switch (value.getType())
          {
            case XmlRpcValue::TypeString:
              p.driver[name] = static_cast<std::string>(value);
              break;
            case XmlRpcValue::TypeBoolean:
              p.driver[name] = static_cast<bool>(value) ? "true" : "false";
              break;
            case XmlRpcValue::TypeInt:
              p.driver[name] = std::to_string(static_cast<int>(value));
              break;
            case XmlRpcValue::TypeDouble:
            {
              char text[32];
              std::snprintf(text, sizeof(text), "%.17g", static_cast<double>(value));
              p.driver[name] = text;
              break;
            }
            default:
              refuse("driver/" + name, value, "a string, a number or true/false");
          }
        }
      } },
    { "arm_thread_priority",
      [](XmlRpcValue& v, HardwareParameters& p)
      {
        const std::string expected = "0 (default scheduling) or a SCHED_FIFO priority 1-99";
        if (v.getType() != XmlRpcValue::TypeInt || static_cast<int>(v) < 0 || static_cast<int>(v) > 99)
          refuse("arm_thread_priority", v, expected);
        p.arm_thread_priority = static_cast<int>(v);
      } },
  };
  return known;
}

std::string joined(const std::vector<std::string>& names)
{
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The known name with the smallest edit distance to `unknown` (the first of equals).
std::string closestKnown(const std::string& unknown)
{
  const std::vector<std::string>& known = knownHardwareParameters();
  return *std::min_element(known.begin(), known.end(),
                           [&](const std::string& a, const std::string& b)
                           { return editDistance(unknown, a) < editDistance(unknown, b); });
}
}  // namespace

const std::vector<std::string>& knownHardwareParameters()
{
  static const std::vector<std::string> names = []
  {
    std::vector<std::string> out;
    for (const auto& k : knownParameterReaders())
      out.push_back(k.name);
    return out;
  }();
  return names;
}

HardwareParameters readHardwareParameters(const ros::NodeHandle& private_handle)
{
  HardwareParameters params;
  // The whole private namespace at once: one call to the master, and its names, so that an
  // unknown one is refused rather than ignored for a default.
  XmlRpcValue all;
  if (!ros::param::get(private_handle.getNamespace(), all))
    return params;  // no private parameters: the defaults
  if (all.getType() != XmlRpcValue::TypeStruct)
    throw std::runtime_error("the private namespace " + private_handle.getNamespace() +
                             " is itself a parameter; expected a namespace of parameters");
  for (auto& entry : all)
  {
    const auto& known = knownParameterReaders();
    const auto reader =
        std::find_if(known.begin(), known.end(), [&](const KnownParameter& k) { return k.name == entry.first; });
    if (reader == known.end())
      throw std::runtime_error("unknown parameter ~" + entry.first + "; the closest known one is ~" +
                               closestKnown(entry.first) + " (known: " + joined(knownHardwareParameters()) + ")");
    reader->read(entry.second, params);
  }
  return params;
}

}  // namespace adaptive_bt::nodelets
