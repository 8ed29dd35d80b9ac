#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace adaptive_bt
{
/// How serious a diagnostic of the engine is.
enum class LogLevel : unsigned char
{
  INFO,
  WARNING,
  ERROR,
};

inline const char* toStr(LogLevel level)
{
  switch (level)
  {
    case LogLevel::INFO:
      return "INFO";
    case LogLevel::WARNING:
      return "WARNING";
    case LogLevel::ERROR:
      return "ERROR";
  }
  return "";
}

/// Where the engine sends diagnostics that are not errors of the caller (for example a
/// tickOnce() that stopped re-ticking a tree that never yields). Called on the thread that
/// ticks the tree, inside the tick: it must not block for long and must not tick the tree.
/// An executor routes it to its own logger (ROS_WARN, a JSON event stream...).
using LogSink = std::function<void(LogLevel level, const std::string& message)>;

/// The default sink: one line "[adaptive_bt] LEVEL: message" on stderr (never stdout, which
/// tools such as bt_run reserve for their contract's output).
inline void logToStderr(LogLevel level, const std::string& message)
{
  std::fprintf(stderr, "[adaptive_bt] %s: %s\n", toStr(level), message.c_str());
}

}  // namespace adaptive_bt
