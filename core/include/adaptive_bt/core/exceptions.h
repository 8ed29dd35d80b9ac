#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace adaptive_bt
{
/// Base of every exception the engine throws.
class BehaviorTreeException : public std::runtime_error
{
public:
  explicit BehaviorTreeException(const std::string& message) : std::runtime_error(message) {}
};

/// A run-time problem: a missing port value, a failed conversion, a script error.
class RuntimeError : public BehaviorTreeException
{
public:
  using BehaviorTreeException::BehaviorTreeException;
};

/// A programming error: a node broke the tick/halt contract (for example returned IDLE).
class LogicError : public BehaviorTreeException
{
public:
  using BehaviorTreeException::BehaviorTreeException;
};

/// A tree that cannot be loaded. The message starts with "FILE:LINE: " when the location is known.
class LoadError : public BehaviorTreeException
{
public:
  LoadError(std::string file, int line, const std::string& message)
      : BehaviorTreeException(format(file, line, message)), file_(std::move(file)), line_(line), detail_(message)
  {
  }
  explicit LoadError(const std::string& message) : BehaviorTreeException(message), line_(0), detail_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The message without the location prefix.
  const std::string& detail() const { return detail_; }

private:
  static std::string format(const std::string& file, int line, const std::string& message)
  {
    std::string out = file.empty() ? std::string("<text>") : file;
    if (line > 0)
      out += ":" + std::to_string(line);
    return out + ": " + message;
  }
  std::string file_;
  int line_;
  std::string detail_;
};

}  // namespace adaptive_bt
