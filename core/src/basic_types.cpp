#include "adaptive_bt/core/basic_types.h"

#include <cxxabi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "adaptive_bt/core/any.h"

namespace adaptive_bt
{
const char* toStr(NodeStatus status)
{
  switch (status)
  {
    case NodeStatus::IDLE:
      return "IDLE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
  }
  return "UNDEFINED";
}

const char* toStr(NodeType type)
{
  switch (type)
  {
    case NodeType::ACTION:
      return "Action";
    case NodeType::CONDITION:
      return "Condition";
    case NodeType::CONTROL:
      return "Control";
    case NodeType::DECORATOR:
      return "Decorator";
    case NodeType::SUBTREE:
      return "SubTree";
    case NodeType::UNDEFINED:
      break;
  }
  return "Undefined";
}

const char* toStr(PortDirection direction)
{
  switch (direction)
  {
    case PortDirection::INPUT:
      return "Input";
    case PortDirection::OUTPUT:
      return "Output";
    case PortDirection::INOUT:
      return "InOut";
  }
  return "Unknown";
}

std::string demangle(const std::type_info& type)
{
  if (type == typeid(std::string))
    return "std::string";
  if (type == typeid(void))
    return "void";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  if (status == 0 && name)
  {
    std::string out = name.get();
    // Spell the standard containers the way a person writes them.
    const std::string long_string = "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >";
    for (size_t pos = out.find(long_string); pos != std::string::npos; pos = out.find(long_string))
      out.replace(pos, long_string.size(), "std::string");
    return out;
  }
  return type.name();
}

std::vector<StringView> splitString(StringView text, char delimiter)
{
  std::vector<StringView> pieces;
  size_t start = 0;
  while (true)
  {
    const size_t pos = text.find(delimiter, start);
    if (pos == StringView::npos)
    {
      pieces.push_back(text.substr(start));
      break;
    }
    pieces.push_back(text.substr(start, pos - start));
    start = pos + 1;
  }
  return pieces;
}

StringView trim(StringView text)
{
  size_t b = 0;
  size_t e = text.size();
  while (b < e && (text[b] == ' ' || text[b] == '\t' || text[b] == '\n' || text[b] == '\r'))
    ++b;
  while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\n' || text[e - 1] == '\r'))
    --e;
  return text.substr(b, e - b);
}

StringConverterRegistry& StringConverterRegistry::instance()
{
  static StringConverterRegistry registry;
  return registry;
}

template <>
NodeStatus convertFromString<NodeStatus>(StringView text)
{
  const StringView t = trim(text);
  if (t == "IDLE")
    return NodeStatus::IDLE;
  if (t == "RUNNING")
    return NodeStatus::RUNNING;
  if (t == "SUCCESS")
    return NodeStatus::SUCCESS;
  if (t == "FAILURE")
    return NodeStatus::FAILURE;
  if (t == "SKIPPED")
    return NodeStatus::SKIPPED;
  throw RuntimeError("cannot convert '" + std::string(text) +
                     "' to NodeStatus: expected IDLE, RUNNING, SUCCESS, FAILURE or SKIPPED");
}

template <>
NodeType convertFromString<NodeType>(StringView text)
{
  const StringView t = trim(text);
  if (t == "Action")
    return NodeType::ACTION;
  if (t == "Condition")
    return NodeType::CONDITION;
  if (t == "Control")
    return NodeType::CONTROL;
  if (t == "Decorator")
    return NodeType::DECORATOR;
  if (t == "SubTree")
    return NodeType::SUBTREE;
  throw RuntimeError("cannot convert '" + std::string(text) +
                     "' to NodeType: expected Action, Condition, Control, Decorator or SubTree");
}

template <>
PortDirection convertFromString<PortDirection>(StringView text)
{
  const StringView t = trim(text);
  if (t == "Input" || t == "INPUT")
    return PortDirection::INPUT;
  if (t == "Output" || t == "OUTPUT")
    return PortDirection::OUTPUT;
  if (t == "InOut" || t == "INOUT")
    return PortDirection::INOUT;
  throw RuntimeError("cannot convert '" + std::string(text) + "' to PortDirection: expected Input, Output or InOut");
}

std::string formatDouble(double value)
{
  char buffer[40];
  // The shortest text that reads back as the same double; plain notation where that is as
  // exact ("50", not "5e+01"), exponents only for very large or small magnitudes.
  const double magnitude = std::fabs(value);
  const bool plain_ok = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  for (int precision = 1; precision <= 17; ++precision)
  {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value && (!plain_ok || !std::strchr(buffer, 'e')))
      return buffer;
  }
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

std::string formatRounded(double value, int significant_digits)
{
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significant_digits, value);
  return buffer;
}

//----------------------------------------------------------------------------------------------
namespace detail
{
void throwCastError(const std::type_info& from, const std::type_info& to, const std::string& why)
{
  throw RuntimeError("cannot convert a value of type [" + demangle(from) + "] to [" + demangle(to) + "]: " + why);
}
}  // namespace detail

const std::type_info& Any::castedType() const
{
  switch (kind_)
  {
    case Kind::EMPTY:
      return typeid(void);
    case Kind::INT:
      return typeid(int64_t);
    case Kind::UINT:
      return typeid(uint64_t);
    case Kind::DOUBLE:
      return typeid(double);
    case Kind::STRING:
      return typeid(std::string);
    case Kind::CUSTOM:
      return *type_;
  }
  return typeid(void);
}

std::string Any::toString() const
{
  switch (kind_)
  {
    case Kind::EMPTY:
      return "";
    case Kind::INT:
      if (type_ && *type_ == typeid(bool))
        return num_.i ? "true" : "false";
      return std::to_string(num_.i);
    case Kind::UINT:
      return std::to_string(num_.u);
    case Kind::DOUBLE:
      return formatDouble(num_.d);
    case Kind::STRING:
      return str_;
    case Kind::CUSTOM:
      return "<" + demangle(*type_) + ">";
  }
  return "";
}

void Any::copyInto(Any& dst) const
{
  if (dst.empty())
  {
    dst = *this;
    return;
  }
  const std::type_info& dst_type = dst.castedType();
  if (castedType() == dst_type || (isString() && dst.isString()))
  {
    const std::type_info* keep_type = dst.type_;
    dst = *this;
    // Keep the declared type of the destination (an int entry stays int after `x = 3.0`).
    if (isNumber())
      dst.type_ = keep_type;
    return;
  }
  if (isNumber() && dst.isNumber())
  {
    const std::type_info* keep_type = dst.type_;
    switch (dst.kind_)
    {
      case Kind::INT:
        dst.num_.i = castNumber<int64_t>();
        break;
      case Kind::UINT:
        dst.num_.u = castNumber<uint64_t>();
        break;
      case Kind::DOUBLE:
        dst.num_.d = castNumber<double>();
        break;
      default:
        break;
    }
    dst.type_ = keep_type;
    return;
  }
  detail::throwCastError(type(), dst.type(), "incompatible types");
}

}  // namespace adaptive_bt
