#pragma once

#include <memory>
#include <string>
#include <vector>

#include "adaptive_bt/core/any.h"
#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
class Blackboard;

/// What a script reads and writes: a blackboard (with its scoping) and the scripting enums.
struct ScriptEnvironment
{
  Blackboard* vars = nullptr;
  const ScriptingEnums* enums = nullptr;
};

/// A syntax error in a script, with the 1-based column where it was found.
class ScriptError : public RuntimeError
{
public:
  ScriptError(const std::string& message, size_t column) : RuntimeError(message), column_(column) {}
  size_t column() const { return column_; }

private:
  size_t column_;
};

namespace script_ast
{
struct Expr;
}

/// A compiled script in the BehaviorTree.CPP 4 scripting language.
///
/// \code
///   statements separated by ';'
///   x := 1            create or assign      x = 2     assign an existing entry
///   x += 1  -= *= /=  compound assignment   @x        the root blackboard's x
///   + - * /  ..       arithmetic, string concatenation
///   & | ^ ~           bitwise (integers)    == != < <= > >=  comparison (chainable)
///   && || !           logic (&& and || have equal precedence, left to right, as in BT.CPP)
///   c ? a : b         conditional           'text' "text"  42  3.5  0xFF  true  false
///   RUNNING, MY_ENUM  enum names registered in the factory
/// \endcode
///
/// Numbers computed by a script are doubles, comparisons give 1.0 or 0.0, as in BT.CPP.
/// Parsing happens once (at tree load); evaluate() runs on the tick path.
class Script
{
public:
  Script();
  ~Script();
  Script(const Script&);
  Script& operator=(const Script&);
  Script(Script&&) noexcept;
  Script& operator=(Script&&) noexcept;

  /// Parses `source`; throws ScriptError naming the column and what was expected.
  static Script parse(StringView source);

  /// Runs every statement; returns the value of the last one (empty Any for an empty script).
  /// Throws RuntimeError for undefined variables, type errors and failed conversions.
  Any evaluate(const ScriptEnvironment& env) const;

  /// evaluate() converted to bool the way BT.CPP does for conditions (0/1 numbers, "true"/"false").
  bool evaluateBool(const ScriptEnvironment& env) const;

  bool empty() const { return statements_.empty(); }
  const std::string& source() const { return source_; }

private:
  std::string source_;
  std::vector<std::shared_ptr<const script_ast::Expr>> statements_;
};

/// Returns an empty string when `source` parses, else the error message.
std::string validateScript(StringView source);

}  // namespace adaptive_bt
