#pragma once

#include <functional>
#include <optional>
#include <string>
#include <typeindex>
#include <utility>
#include <vector>

#include "adaptive_bt/core/any.h"
#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
/// Marker type for a port or blackboard entry that accepts values of any type.
struct AnyTypeAllowed
{
};

/// The type of a port or blackboard entry, with the text -> value conversion for it.
class TypeInfo
{
public:
  using Converter = std::function<Any(StringView)>;

  TypeInfo() : type_(typeid(AnyTypeAllowed)), type_name_("AnyTypeAllowed") {}

  template <typename T>
  static TypeInfo create()
  {
    TypeInfo info;
    info.type_ = typeid(T);
    info.type_name_ = demangle(typeid(T));
    if constexpr (!std::is_same_v<T, AnyTypeAllowed> && !std::is_same_v<T, Any>)
    {
      info.converter_ = [](StringView text) -> Any { return Any(convertFromString<T>(text)); };
    }
    info.literal_checkable_ = std::is_arithmetic_v<T> || std::is_same_v<T, NodeStatus>;
    return info;
  }

  /// A type known only by its name, for models of elements that are not node ports (e.g. the
  /// parameters of an adaptive task's plugins in its Groot2 model): no converter, any value.
  static TypeInfo named(std::string type_name)
  {
    TypeInfo info;
    info.type_name_ = std::move(type_name);
    return info;
  }

  const std::type_index& type() const { return type_; }
  const std::string& typeName() const { return type_name_; }
  /// False for AnyTypeAllowed and Any: such entries take whatever is written first.
  bool isStronglyTyped() const { return type_ != typeid(AnyTypeAllowed) && type_ != typeid(Any); }
  const Converter& converter() const { return converter_; }
  /// Parses `text` into this type; a string stays a string when there is no converter.
  Any parseString(StringView text) const { return converter_ ? converter_(text) : Any(std::string(text)); }
  /// True for types whose literals can be checked when a tree loads (numbers, bool, NodeStatus).
  bool isLiteralCheckable() const { return literal_checkable_; }

private:
  std::type_index type_;
  std::string type_name_;
  Converter converter_;
  bool literal_checkable_ = false;
};

/// One declared port: direction, type, default value and description.
class PortInfo : public TypeInfo
{
public:
  PortInfo(PortDirection direction = PortDirection::INOUT) : direction_(direction) {}
  PortInfo(PortDirection direction, TypeInfo type) : TypeInfo(std::move(type)), direction_(direction) {}

  PortDirection direction() const { return direction_; }
  const std::string& description() const { return description_; }
  void setDescription(std::string d) { description_ = std::move(d); }
  /// Default as written in XML (a literal or a "{key}" blackboard reference).
  const std::optional<std::string>& defaultValue() const { return default_; }
  void setDefaultValue(std::string d) { default_ = std::move(d); }

private:
  PortDirection direction_;
  std::string description_;
  std::optional<std::string> default_;
};

/// The ports a node type declares, in declaration order.
using PortsList = std::vector<std::pair<std::string, PortInfo>>;

/// Finds a port by name in a list, or nullptr.
inline const PortInfo* findPort(const PortsList& ports, StringView name)
{
  for (const auto& p : ports)
    if (p.first == name)
      return &p.second;
  return nullptr;
}

namespace detail
{
template <typename T>
std::string defaultToString(const T& value)
{
  if constexpr (std::is_same_v<T, std::string>)
    return value;
  else if constexpr (std::is_convertible_v<T, StringView>)
    return std::string(StringView(value));
  else if constexpr (std::is_same_v<T, NodeStatus>)
    return toStr(value);
  else if constexpr (std::is_arithmetic_v<T>)
    return Any(value).toString();
  else
    return std::string(value);
}

template <typename T>
std::pair<std::string, PortInfo> makePort(PortDirection dir, StringView name, StringView description)
{
  PortInfo info(dir, TypeInfo::create<T>());
  info.setDescription(std::string(description));
  return { std::string(name), std::move(info) };
}
}  // namespace detail

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(StringView name, StringView description = {})
{
  return detail::makePort<T>(PortDirection::INPUT, name, description);
}

/// Input port with a default: a literal value or a "{key}" blackboard reference.
template <typename T = AnyTypeAllowed, typename D>
std::pair<std::string, PortInfo> InputPort(StringView name, const D& default_value, StringView description)
{
  auto port = detail::makePort<T>(PortDirection::INPUT, name, description);
  port.second.setDefaultValue(detail::defaultToString(default_value));
  return port;
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(StringView name, StringView description = {})
{
  return detail::makePort<T>(PortDirection::OUTPUT, name, description);
}

/// Output port with a default blackboard key, written "{key}".
template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(StringView name, StringView default_key, StringView description)
{
  auto port = detail::makePort<T>(PortDirection::OUTPUT, name, description);
  port.second.setDefaultValue(std::string(default_key));
  return port;
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(StringView name, StringView description = {})
{
  return detail::makePort<T>(PortDirection::INOUT, name, description);
}

/// True when `text` is a blackboard reference "{key}"; `key` receives the name inside.
inline bool isBlackboardPointer(StringView text, StringView* key = nullptr)
{
  if (text.size() >= 3 && text.front() == '{' && text.back() == '}')
  {
    if (key)
      *key = text.substr(1, text.size() - 2);
    return true;
  }
  return false;
}

}  // namespace adaptive_bt
