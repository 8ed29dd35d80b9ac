#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
/// A type-erased value as stored on the blackboard and produced by scripts.
///
/// Like BehaviorTree.CPP's BT::Any: every integral type (bool and enums included) is held as
/// int64, unsigned 64-bit as uint64, floating point as double, text as std::string, and any
/// other type by value behind an immutable shared pointer. The original C++ type is kept, so
/// cast<T>() can convert between numbers with range checks and parse strings into T.
class Any
{
public:
  enum class Kind : uint8_t
  {
    EMPTY,
    INT,
    UINT,
    DOUBLE,
    STRING,
    CUSTOM,
  };

  Any() = default;

  template <typename T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, uint64_t>, int> = 0>
  Any(T value) : kind_(Kind::INT), type_(&typeid(T))
  {
    num_.i = static_cast<int64_t>(value);
  }
  template <typename T, std::enable_if_t<std::is_enum_v<T>, int> = 0>
  Any(T value) : kind_(Kind::INT), type_(&typeid(T))
  {
    num_.i = static_cast<int64_t>(value);
  }
  Any(uint64_t value) : kind_(Kind::UINT), type_(&typeid(uint64_t)) { num_.u = value; }
  Any(double value) : kind_(Kind::DOUBLE), type_(&typeid(double)) { num_.d = value; }
  Any(float value) : kind_(Kind::DOUBLE), type_(&typeid(float)) { num_.d = value; }
  Any(std::string value) : kind_(Kind::STRING), type_(&typeid(std::string)), str_(std::move(value)) {}
  Any(const char* value) : Any(std::string(value)) {}
  Any(StringView value) : Any(std::string(value)) {}

  template <typename T,
            std::enable_if_t<!std::is_arithmetic_v<T> && !std::is_enum_v<T> &&
                                 !std::is_same_v<std::decay_t<T>, std::string> &&
                                 !std::is_same_v<std::decay_t<T>, Any> && !std::is_convertible_v<T, StringView>,
                             int> = 0>
  Any(const T& value) : kind_(Kind::CUSTOM), type_(&typeid(T)), custom_(std::make_shared<const T>(value))
  {
  }

  bool empty() const { return kind_ == Kind::EMPTY; }
  bool isNumber() const { return kind_ == Kind::INT || kind_ == Kind::UINT || kind_ == Kind::DOUBLE; }
  bool isIntegral() const { return kind_ == Kind::INT || kind_ == Kind::UINT; }
  bool isString() const { return kind_ == Kind::STRING; }
  Kind kind() const { return kind_; }

  /// The C++ type the value was created from (typeid(void) when empty).
  const std::type_info& type() const { return type_ ? *type_ : typeid(void); }

  /// The type the value is stored as (int64_t, uint64_t, double, std::string, or the custom type).
  const std::type_info& castedType() const;

  /// Converts to T. Throws RuntimeError with a message naming both types when that is not
  /// possible (out of range, a fractional double to an integer, unparsable text...).
  template <typename T>
  T cast() const;

  /// Like cast(), but returns false and fills `error` instead of throwing.
  template <typename T>
  bool tryCast(T& out, std::string* error = nullptr) const
  {
    try
    {
      out = cast<T>();
      return true;
    }
    catch (const std::exception& ex)
    {
      if (error)
        *error = ex.what();
      return false;
    }
  }

  /// Assigns this value into `dst`, converting to dst's stored type where BehaviorTree.CPP does:
  /// an empty dst takes the value as is, numbers convert into numbers, strings into strings.
  void copyInto(Any& dst) const;

  /// Human-readable text of the value (numbers formatted, custom types as "<Type>").
  std::string toString() const;

  int64_t rawInt() const { return num_.i; }
  uint64_t rawUInt() const { return num_.u; }
  double rawDouble() const { return num_.d; }
  const std::string& rawString() const { return str_; }

private:
  template <typename T>
  T castNumber() const;

  Kind kind_ = Kind::EMPTY;
  const std::type_info* type_ = nullptr;
  union
  {
    int64_t i;
    uint64_t u;
    double d;
  } num_ {};
  std::string str_;
  std::shared_ptr<const void> custom_;
};

//----------------------------------------------------------------------------------------------
namespace detail
{
[[noreturn]] void throwCastError(const std::type_info& from, const std::type_info& to, const std::string& why);

template <typename To, typename From>
To convertNumberChecked(From from)
{
  if constexpr (std::is_same_v<To, bool>)
  {
    if (from != From(0) && from != From(1))
      throwCastError(typeid(From), typeid(bool), "only 0 and 1 convert to bool");
    return from != From(0);
  }
  else if constexpr (std::is_floating_point_v<To>)
  {
    return static_cast<To>(from);
  }
  else
  {
    if constexpr (std::is_floating_point_v<From>)
    {
      if (!std::isfinite(from) || std::trunc(from) != from)
        throwCastError(typeid(From), typeid(To), "the value " + formatDouble(double(from)) + " is not an integer");
      // The bound is 2^digits, exact in floating point; max() rounded to From may be 2^digits
      // itself (int64, uint64), which a "> max" test would let through.
      const From upper = std::ldexp(From(1), std::numeric_limits<To>::digits);
      if (from < static_cast<From>(std::numeric_limits<To>::lowest()) || from >= upper)
        throwCastError(typeid(From), typeid(To), "the value is out of range");
      return static_cast<To>(from);
    }
    else
    {
      if constexpr (std::is_signed_v<From> && !std::is_signed_v<To>)
      {
        if (from < 0)
          throwCastError(typeid(From), typeid(To), "a negative value cannot become unsigned");
      }
      if constexpr (std::is_signed_v<From> == std::is_signed_v<To>)
      {
        if (from < static_cast<From>(std::numeric_limits<To>::lowest()) ||
            from > static_cast<From>(std::numeric_limits<To>::max()))
          throwCastError(typeid(From), typeid(To), "the value is out of range");
      }
      else if constexpr (std::is_signed_v<From>)
      {
        if (static_cast<uint64_t>(from) > static_cast<uint64_t>(std::numeric_limits<To>::max()))
          throwCastError(typeid(From), typeid(To), "the value is out of range");
      }
      else
      {
        if (from > static_cast<uint64_t>(std::numeric_limits<To>::max()))
          throwCastError(typeid(From), typeid(To), "the value is out of range");
      }
      return static_cast<To>(from);
    }
  }
}
}  // namespace detail

template <typename T>
T Any::castNumber() const
{
  switch (kind_)
  {
    case Kind::INT:
      return detail::convertNumberChecked<T>(num_.i);
    case Kind::UINT:
      return detail::convertNumberChecked<T>(num_.u);
    case Kind::DOUBLE:
      return detail::convertNumberChecked<T>(num_.d);
    default:
      break;
  }
  detail::throwCastError(type(), typeid(T), "not a number");
}

template <typename T>
T Any::cast() const
{
  if (kind_ == Kind::EMPTY)
    detail::throwCastError(typeid(void), typeid(T), "the value is empty (never assigned)");

  if constexpr (std::is_same_v<T, Any>)
  {
    return *this;
  }
  else if constexpr (std::is_same_v<T, std::string>)
  {
    if (kind_ == Kind::CUSTOM)
      detail::throwCastError(type(), typeid(std::string), "no conversion from a custom type to text");
    return toString();
  }
  else if constexpr (std::is_enum_v<T>)
  {
    if (kind_ == Kind::STRING)
      return convertFromString<T>(str_);
    if (kind_ == Kind::CUSTOM)
      detail::throwCastError(type(), typeid(T), "incompatible types");
    return static_cast<T>(castNumber<int64_t>());
  }
  else if constexpr (std::is_arithmetic_v<T>)
  {
    if (kind_ == Kind::STRING)
      return convertFromString<T>(str_);
    if (kind_ == Kind::CUSTOM)
      detail::throwCastError(type(), typeid(T), "incompatible types");
    return castNumber<T>();
  }
  else
  {
    if (kind_ == Kind::CUSTOM && *type_ == typeid(T))
      return *static_cast<const T*>(custom_.get());
    if (kind_ == Kind::STRING)
      return convertFromString<T>(str_);
    detail::throwCastError(type(), typeid(T), "incompatible types");
  }
}

}  // namespace adaptive_bt
