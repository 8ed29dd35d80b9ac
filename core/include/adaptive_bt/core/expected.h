#pragma once

#include <string>
#include <utility>
#include <variant>

#include "adaptive_bt/core/exceptions.h"

namespace adaptive_bt
{
/// A value or the reason there is none (what getInput() and setOutput() return).
template <typename T>
class Expected
{
public:
  Expected(T value) : data_(std::in_place_index<0>, std::move(value)) {}
  static Expected failure(std::string error) { return Expected(std::in_place_index<1>, std::move(error)); }

  bool has_value() const { return data_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  /// The value; throws RuntimeError carrying the error message when there is none.
  const T& value() const
  {
    if (!has_value())
      throw RuntimeError(std::get<1>(data_));
    return std::get<0>(data_);
  }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  const std::string& error() const
  {
    static const std::string none;
    return has_value() ? none : std::get<1>(data_);
  }
  T value_or(T fallback) const { return has_value() ? std::get<0>(data_) : std::move(fallback); }

private:
  template <size_t I, typename V>
  Expected(std::in_place_index_t<I> idx, V&& v) : data_(idx, std::forward<V>(v))
  {
  }
  std::variant<T, std::string> data_;
};

/// Success or an error message (what setOutput() returns).
class Result
{
public:
  Result() = default;
  static Result failure(std::string error)
  {
    Result r;
    r.error_ = std::move(error);
    r.ok_ = false;
    return r;
  }
  explicit operator bool() const { return ok_; }
  const std::string& error() const { return error_; }

private:
  bool ok_ = true;
  std::string error_;
};

}  // namespace adaptive_bt
