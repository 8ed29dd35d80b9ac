#pragma once

#include <charconv>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <unordered_map>
#include <vector>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
using StringView = std::string_view;

/// The status a node returns from a tick. Same values and meaning as BehaviorTree.CPP 4.
enum class NodeStatus : uint8_t
{
  IDLE = 0,
  RUNNING = 1,
  SUCCESS = 2,
  FAILURE = 3,
  SKIPPED = 4,
};

enum class NodeType : uint8_t
{
  UNDEFINED = 0,
  ACTION,
  CONDITION,
  CONTROL,
  DECORATOR,
  SUBTREE,
};

enum class PortDirection : uint8_t
{
  INPUT,
  OUTPUT,
  INOUT,
};

inline bool isStatusActive(NodeStatus s)
{
  return s != NodeStatus::IDLE && s != NodeStatus::SKIPPED;
}
inline bool isStatusCompleted(NodeStatus s)
{
  return s == NodeStatus::SUCCESS || s == NodeStatus::FAILURE;
}

const char* toStr(NodeStatus status);
const char* toStr(NodeType type);
const char* toStr(PortDirection direction);

/// Scripting enums: name -> integer value, shared by a factory and every tree it builds.
using ScriptingEnums = std::unordered_map<std::string, int>;

/// Readable name of a C++ type ("int", "std::string", "double", or the demangled name).
std::string demangle(const std::type_info& type);

/// Splits on `delimiter`, keeping empty pieces between consecutive delimiters.
std::vector<StringView> splitString(StringView text, char delimiter);

StringView trim(StringView text);

template <typename T>
struct StringConverterTrait;

/// Converts the text of a port into a value of type T.
/// Numbers, bool, std::string, NodeStatus and `;`-separated vectors of those are built in.
/// For a custom type, specialize this function in namespace adaptive_bt (as with
/// BehaviorTree.CPP's BT::convertFromString) or register a converter at run time with
/// registerStringConverter<T>().
template <typename T>
T convertFromString(StringView text)
{
  return StringConverterTrait<T>::convert(text);
}

/// Run-time registry of string converters for custom types (keyed by type).
class StringConverterRegistry
{
public:
  using Converter = std::function<void(StringView, void* out)>;
  static StringConverterRegistry& instance();
  void add(std::type_index type, Converter converter) { converters_[type] = std::move(converter); }
  const Converter* find(std::type_index type) const
  {
    auto it = converters_.find(type);
    return it == converters_.end() ? nullptr : &it->second;
  }

private:
  std::unordered_map<std::type_index, Converter> converters_;
};

/// Registers `fn` as the text -> T conversion used by ports of type T.
template <typename T, typename Fn>
void registerStringConverter(Fn fn)
{
  StringConverterRegistry::instance().add(typeid(T),
                                          [fn](StringView text, void* out) { *static_cast<T*>(out) = fn(text); });
}

namespace detail
{
template <typename T>
T parseNumber(StringView text)
{
  const StringView t = trim(text);
  T value {};
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (!t.empty() && t.front() == '+')
    ++first;
  std::from_chars_result res {};
  if constexpr (std::is_floating_point_v<T>)
    res = std::from_chars(first, last, value);
  else if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X'))
    res = std::from_chars(first + 2, last, value, 16);
  else
    res = std::from_chars(first, last, value);
  if (res.ec == std::errc::result_out_of_range)
    throw RuntimeError("number out of range for " + demangle(typeid(T)) + ": '" + std::string(text) + "'");
  if (res.ec != std::errc() || res.ptr != last || t.empty())
    throw RuntimeError("cannot convert '" + std::string(text) + "' to " + demangle(typeid(T)) + ": expected a number");
  return value;
}

template <typename T>
struct IsVector : std::false_type
{
};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type
{
};
}  // namespace detail

template <typename T>
struct StringConverterTrait
{
  static T convert(StringView text)
  {
    if constexpr (std::is_same_v<T, bool>)
    {
      const StringView t = trim(text);
      if (t == "true" || t == "TRUE" || t == "True" || t == "1")
        return true;
      if (t == "false" || t == "FALSE" || t == "False" || t == "0")
        return false;
      throw RuntimeError("cannot convert '" + std::string(text) + "' to bool: expected true or false");
    }
    else if constexpr (std::is_arithmetic_v<T>)
    {
      return detail::parseNumber<T>(text);
    }
    else if constexpr (std::is_same_v<T, std::string>)
    {
      return std::string(text);
    }
    else if constexpr (detail::IsVector<T>::value)
    {
      T out;
      if (text.empty())
        return out;
      for (StringView piece : splitString(text, ';'))
        out.push_back(convertFromString<typename T::value_type>(piece));
      return out;
    }
    else
    {
      if (const auto* conv = StringConverterRegistry::instance().find(typeid(T)))
      {
        if constexpr (std::is_default_constructible_v<T>)
        {
          T value {};
          (*conv)(text, &value);
          return value;
        }
      }
      throw RuntimeError("no string conversion for type [" + demangle(typeid(T)) +
                         "]: specialize adaptive_bt::convertFromString<T>() or call "
                         "registerStringConverter<T>()");
    }
  }
};

template <>
NodeStatus convertFromString<NodeStatus>(StringView text);
template <>
NodeType convertFromString<NodeType>(StringView text);
template <>
PortDirection convertFromString<PortDirection>(StringView text);

/// Formats a double with the fewest digits that read back to the same value.
std::string formatDouble(double value);
/// `value` rounded to `significant_digits` for messages ("13.5", not "13.500000000012").
std::string formatRounded(double value, int significant_digits = 4);

}  // namespace adaptive_bt
