#include "adaptive_bt/core/script.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "adaptive_bt/core/blackboard.h"

namespace adaptive_bt
{
namespace script_ast
{
using ExprPtr = std::shared_ptr<const Expr>;

struct Expr
{
  virtual ~Expr() = default;
  virtual Any evaluate(const ScriptEnvironment& env) const = 0;
};

namespace
{
std::string notInitialized(const char* side, const char* op)
{
  return std::string("the ") + side + " operand of the operator [" + op + "] is not initialized";
}

/// A string read as a number in comparisons: "true"/"false", enum names, then numeric text.
double stringToDouble(const Any& value, const ScriptEnvironment& env)
{
  const std::string& str = value.rawString();
  if (str == "true")
    return 1.0;
  if (str == "false")
    return 0.0;
  if (env.enums)
  {
    auto it = env.enums->find(str);
    if (it != env.enums->end())
      return it->second;
  }
  return value.cast<double>();
}

bool isSameDouble(double a, double b)
{
  // BT.CPP compares doubles with float epsilon, so 0.1+0.2 == 0.3 holds in scripts.
  return std::abs(a - b) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}
}  // namespace

struct Literal : Expr
{
  Any value;
  explicit Literal(Any v) : value(std::move(v)) {}
  Any evaluate(const ScriptEnvironment&) const override { return value; }
};

struct Name : Expr
{
  std::string name;
  explicit Name(std::string n) : name(std::move(n)) {}
  Any evaluate(const ScriptEnvironment& env) const override
  {
    if (env.enums)
    {
      auto it = env.enums->find(name);
      if (it != env.enums->end())
        return Any(double(it->second));
    }
    const Blackboard::Entry* entry = env.vars ? env.vars->getEntry(name) : nullptr;
    if (!entry)
      throw RuntimeError("variable not found: " + name);
    return entry->value;
  }
};

struct Unary : Expr
{
  enum Op
  {
    NEGATE,
    COMPLEMENT,
    LOGICAL_NOT
  } op;
  ExprPtr rhs;
  Unary(Op o, ExprPtr e) : op(o), rhs(std::move(e)) {}
  Any evaluate(const ScriptEnvironment& env) const override
  {
    const Any v = rhs->evaluate(env);
    if (v.isNumber())
    {
      const double rv = v.cast<double>();
      switch (op)
      {
        case NEGATE:
          return Any(-rv);
        case COMPLEMENT:
          // Written so that NaN fails too; 2^63 is INT64_MAX rounded to double, and is out.
          if (!(rv >= -9223372036854775808.0 && rv < 9223372036854775808.0))
            throw RuntimeError("number out of range for the bitwise operator [~]");
          return Any(double(~static_cast<int64_t>(rv)));
        case LOGICAL_NOT:
          return Any(double(!static_cast<bool>(rv)));
      }
    }
    if (v.isString())
      throw RuntimeError("the unary operators - ~ ! are not defined for strings");
    if (v.empty())
      throw RuntimeError("the operand of a unary operator is not initialized");
    throw RuntimeError("the unary operators - ~ ! need a number, got [" + demangle(v.type()) + "]");
  }
};

struct Binary : Expr
{
  enum Op
  {
    PLUS,
    MINUS,
    TIMES,
    DIV,
    CONCAT,
    BIT_AND,
    BIT_OR,
    BIT_XOR,
    LOGIC_AND,
    LOGIC_OR
  } op;
  ExprPtr lhs, rhs;
  Binary(ExprPtr l, Op o, ExprPtr r) : op(o), lhs(std::move(l)), rhs(std::move(r)) {}

  const char* opStr() const
  {
    static const char* names[] = { "+", "-", "*", "/", "..", "&", "|", "^", "&&", "||" };
    return names[op];
  }

  Any evaluate(const ScriptEnvironment& env) const override
  {
    // Both sides are always evaluated (no short-circuit), as in BT.CPP.
    const Any lv = lhs->evaluate(env);
    const Any rv = rhs->evaluate(env);
    if (lv.empty())
      throw RuntimeError(notInitialized("left", opStr()));
    if (rv.empty())
      throw RuntimeError(notInitialized("right", opStr()));

    if (lv.isNumber() && rv.isNumber())
    {
      const double l = lv.cast<double>();
      const double r = rv.cast<double>();
      switch (op)
      {
        case PLUS:
          return Any(l + r);
        case MINUS:
          return Any(l - r);
        case TIMES:
          return Any(l * r);
        case DIV:
          return Any(l / r);
        case BIT_AND:
        case BIT_OR:
        case BIT_XOR:
        {
          int64_t li = 0, ri = 0;
          if (!lv.tryCast(li) || !rv.tryCast(ri))
            throw RuntimeError("bitwise operators need integer operands");
          const int64_t res = op == BIT_AND ? (li & ri) : op == BIT_OR ? (li | ri) : (li ^ ri);
          return Any(double(res));
        }
        case LOGIC_AND:
        case LOGIC_OR:
        {
          bool lb = false, rb = false;
          if (!lv.tryCast(lb) || !rv.tryCast(rb))
            throw RuntimeError(std::string("the operator [") + opStr() +
                               "] needs operands that convert to bool (0 or 1)");
          return Any(double(op == LOGIC_AND ? (lb && rb) : (lb || rb)));
        }
        case CONCAT:
          return Any(lv.toString() + rv.toString());
      }
    }
    if (lv.isString() && rv.isString() && op == PLUS)
      return Any(lv.rawString() + rv.rawString());
    if (op == CONCAT && (lv.isString() || lv.isNumber()) && (rv.isString() || rv.isNumber()))
      return Any(lv.toString() + rv.toString());
    throw RuntimeError(std::string("the operator [") + opStr() + "] is not permitted between [" + demangle(lv.type()) +
                       "] and [" + demangle(rv.type()) + "]");
  }
};

struct Comparison : Expr
{
  enum Op
  {
    EQ,
    NE,
    LT,
    GT,
    LE,
    GE
  };
  std::vector<Op> ops;
  std::vector<ExprPtr> operands;

  static const char* opStr(Op op)
  {
    static const char* names[] = { "==", "!=", "<", ">", "<=", ">=" };
    return names[op];
  }

  template <typename T>
  static bool compare(const T& l, const T& r, Op op)
  {
    bool same;
    if constexpr (std::is_same_v<T, double>)
      same = isSameDouble(l, r);
    else
      same = (l == r);
    switch (op)
    {
      case EQ:
        return same;
      case NE:
        return !same;
      case LT:
        return l < r;
      case GT:
        return l > r;
      case LE:
        return l <= r;
      case GE:
        return l >= r;
    }
    return false;
  }

  Any evaluate(const ScriptEnvironment& env) const override
  {
    Any lv = operands[0]->evaluate(env);
    for (size_t i = 0; i < ops.size(); ++i)
    {
      Any rv = operands[i + 1]->evaluate(env);
      if (lv.empty())
        throw RuntimeError(notInitialized("left", opStr(ops[i])));
      if (rv.empty())
        throw RuntimeError(notInitialized("right", opStr(ops[i])));
      bool ok;
      if (lv.isNumber() && rv.isNumber())
        ok = compare(lv.cast<double>(), rv.cast<double>(), ops[i]);
      else if (lv.isString() && rv.isString())
        ok = compare(lv.rawString(), rv.rawString(), ops[i]);
      else if (lv.isString() && rv.isNumber())
        ok = compare(stringToDouble(lv, env), rv.cast<double>(), ops[i]);
      else if (lv.isNumber() && rv.isString())
        ok = compare(lv.cast<double>(), stringToDouble(rv, env), ops[i]);
      else
        throw RuntimeError("cannot compare values of different types: left [" + demangle(lv.type()) + "], right [" +
                           demangle(rv.type()) + "]");
      if (!ok)
        return Any(0.0);
      lv = std::move(rv);
    }
    return Any(1.0);
  }
};

struct Conditional : Expr
{
  ExprPtr condition, then_branch, else_branch;
  Conditional(ExprPtr c, ExprPtr t, ExprPtr e)
      : condition(std::move(c)), then_branch(std::move(t)), else_branch(std::move(e))
  {
  }
  Any evaluate(const ScriptEnvironment& env) const override
  {
    const Any v = condition->evaluate(env);
    const bool valid = (v.isString() && !v.rawString().empty()) || (!v.isString() && v.cast<double>() != 0.0);
    return valid ? then_branch->evaluate(env) : else_branch->evaluate(env);
  }
};

struct Assignment : Expr
{
  enum Op
  {
    CREATE,
    EXISTING,
    PLUS,
    MINUS,
    TIMES,
    DIV
  } op;
  std::string key;
  ExprPtr rhs;
  Assignment(std::string k, Op o, ExprPtr r) : op(o), key(std::move(k)), rhs(std::move(r)) {}

  const char* opStr() const
  {
    static const char* names[] = { ":=", "=", "+=", "-=", "*=", "/=" };
    return names[op];
  }

  Any evaluate(const ScriptEnvironment& env) const override
  {
    if (!env.vars)
      throw RuntimeError("script assignment to [" + key + "] without a blackboard");
    Blackboard::Entry* entry = env.vars->getEntry(key);
    if (!entry)
    {
      if (op != CREATE)
        throw RuntimeError("the blackboard entry [" + key +
                           "] doesn't exist yet; to create it, use the operator [:=] instead of [" + opStr() + "]");
      entry = env.vars->createEntry(key, TypeInfo());
    }
    Any value = rhs->evaluate(env);
    if (value.empty())
      throw RuntimeError(notInitialized("right", opStr()));
    Any& dst = entry->value;
    const auto prefix = [&]()
    { return "error assigning a value to entry [" + key + "] of type [" + entry->info.typeName() + "]: "; };

    if (op == CREATE || op == EXISTING)
    {
      if (dst.empty() && !entry->info.isStronglyTyped())
      {
        dst = std::move(value);
      }
      else if (value.isString() && !dst.isString() && entry->info.type() != typeid(std::string))
      {
        if (entry->info.converter())
          dst = entry->info.converter()(value.rawString());
        else if (dst.isNumber())
          dst = Any(stringToDouble(value, env));
        else
          throw RuntimeError(prefix() + "the right operand is a string and cannot be converted");
      }
      else
      {
        try
        {
          value.copyInto(dst);
        }
        catch (const std::exception& ex)
        {
          throw RuntimeError(prefix() + ex.what());
        }
      }
      entry->sequence_id++;
      return dst;
    }

    if (dst.empty())
      throw RuntimeError(notInitialized("left", opStr()));
    Any result;
    if (value.isNumber())
    {
      if (!dst.isNumber())
        throw RuntimeError(prefix() + "the operator [" + opStr() + "] needs a numeric entry");
      const double l = dst.cast<double>();
      const double r = value.cast<double>();
      result = Any(op == PLUS ? l + r : op == MINUS ? l - r : op == TIMES ? l * r : l / r);
    }
    else if (value.isString() && op == PLUS)
    {
      result = Any(dst.toString() + value.rawString());
    }
    else
    {
      throw RuntimeError(prefix() + "the operator [" + opStr() + "] is not supported for this type");
    }
    try
    {
      result.copyInto(dst);
    }
    catch (const std::exception& ex)
    {
      throw RuntimeError(prefix() + ex.what());
    }
    entry->sequence_id++;
    return dst;
  }
};

//----------------------------------------------------------------------------------------------
namespace
{
enum class Tok
{
  END,
  NUMBER,
  STRING,
  NAME,
  TRUE_LIT,
  FALSE_LIT,
  OP,
};

struct Token
{
  Tok kind = Tok::END;
  std::string text;
  Any value;
  size_t pos = 0;
};

class Lexer
{
public:
  explicit Lexer(StringView src) : src_(src) {}

  std::vector<Token> run()
  {
    std::vector<Token> out;
    while (true)
    {
      skipSpace();
      Token t;
      t.pos = pos_;
      if (pos_ >= src_.size())
      {
        out.push_back(t);
        return out;
      }
      const char c = src_[pos_];
      if (std::isdigit(static_cast<unsigned char>(c)))
        lexNumber(t);
      else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@')
        lexName(t);
      else if (c == '\'' || c == '"')
        lexString(t);
      else
        lexOperator(t);
      out.push_back(std::move(t));
    }
  }

private:
  void skipSpace()
  {
    while (pos_ < src_.size())
    {
      const char c = src_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
        ++pos_;
      else if (c == '\\' && pos_ + 1 < src_.size() && (src_[pos_ + 1] == '\n' || src_[pos_ + 1] == '\r'))
        pos_ += 2;
      else
        break;
    }
  }

  [[noreturn]] void fail(const std::string& what, size_t at) const
  {
    throw ScriptError("script error at column " + std::to_string(at + 1) + ": " + what, at + 1);
  }

  void lexNumber(Token& t)
  {
    const size_t start = pos_;
    t.kind = Tok::NUMBER;
    if (src_[pos_] == '0' && pos_ + 1 < src_.size() && (src_[pos_ + 1] == 'x' || src_[pos_ + 1] == 'X'))
    {
      pos_ += 2;
      const size_t digits = pos_;
      while (pos_ < src_.size() && std::isxdigit(static_cast<unsigned char>(src_[pos_])))
        ++pos_;
      if (pos_ == digits)
        fail("expected hexadecimal digits after 0x", start);
      t.text = std::string(src_.substr(start, pos_ - start));
      t.value = Any(static_cast<int64_t>(std::strtoull(t.text.c_str() + 2, nullptr, 16)));
      return;
    }
    bool real = false;
    while (pos_ < src_.size() && std::isdigit(static_cast<unsigned char>(src_[pos_])))
      ++pos_;
    // A '.' starts a fraction only when a digit follows ("1..2" is 1 concatenated with 2).
    if (pos_ + 1 < src_.size() && src_[pos_] == '.' && std::isdigit(static_cast<unsigned char>(src_[pos_ + 1])))
    {
      real = true;
      ++pos_;
      while (pos_ < src_.size() && std::isdigit(static_cast<unsigned char>(src_[pos_])))
        ++pos_;
    }
    if (pos_ < src_.size() && (src_[pos_] == 'e' || src_[pos_] == 'E'))
    {
      size_t p = pos_ + 1;
      if (p < src_.size() && (src_[p] == '+' || src_[p] == '-'))
        ++p;
      if (p < src_.size() && std::isdigit(static_cast<unsigned char>(src_[p])))
      {
        real = true;
        pos_ = p;
        while (pos_ < src_.size() && std::isdigit(static_cast<unsigned char>(src_[pos_])))
          ++pos_;
      }
    }
    if (pos_ < src_.size() && (std::isalpha(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_'))
      fail("invalid character '" + std::string(1, src_[pos_]) + "' in a number", pos_);
    t.text = std::string(src_.substr(start, pos_ - start));
    if (real)
    {
      t.value = Any(std::strtod(t.text.c_str(), nullptr));
    }
    else
    {
      errno = 0;
      const long long v = std::strtoll(t.text.c_str(), nullptr, 10);
      if (errno == ERANGE)
        t.value = Any(std::strtod(t.text.c_str(), nullptr));
      else
        t.value = Any(static_cast<int64_t>(v));
    }
  }

  void lexName(Token& t)
  {
    const size_t start = pos_;
    ++pos_;
    while (pos_ < src_.size() && (std::isalnum(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_'))
      ++pos_;
    t.text = std::string(src_.substr(start, pos_ - start));
    if (t.text == "@")
      fail("expected a name after '@'", start);
    if (t.text == "true")
      t.kind = Tok::TRUE_LIT;
    else if (t.text == "false")
      t.kind = Tok::FALSE_LIT;
    else
      t.kind = Tok::NAME;
  }

  void lexString(Token& t)
  {
    const char quote = src_[pos_];
    const size_t start = pos_++;
    const size_t close = src_.find(quote, pos_);
    if (close == StringView::npos)
      fail(std::string("unterminated string: missing closing ") + quote, start);
    t.kind = Tok::STRING;
    t.text = std::string(src_.substr(pos_, close - pos_));
    t.value = Any(t.text);
    pos_ = close + 1;
  }

  void lexOperator(Token& t)
  {
    static const char* two[] = { ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", ".." };
    t.kind = Tok::OP;
    for (const char* op : two)
    {
      if (src_.substr(pos_, 2) == op)
      {
        t.text = op;
        pos_ += 2;
        return;
      }
    }
    const char c = src_[pos_];
    static const std::string singles = "=<>&|^~!+-*/?:();";
    if (singles.find(c) == std::string::npos)
      fail("unexpected character '" + std::string(1, c) + "'", pos_);
    t.text = std::string(1, c);
    ++pos_;
  }

  StringView src_;
  size_t pos_ = 0;
};

class Parser
{
public:
  explicit Parser(std::vector<Token> tokens) : toks_(std::move(tokens)) {}

  std::vector<ExprPtr> program()
  {
    std::vector<ExprPtr> stmts;
    while (true)
    {
      while (isOp(";"))
        ++i_;
      if (peek().kind == Tok::END)
        break;
      stmts.push_back(expression());
      if (peek().kind == Tok::END)
        break;
      if (!isOp(";"))
        fail("expected ';' or the end of the script");
    }
    return stmts;
  }

private:
  const Token& peek() const { return toks_[i_]; }
  bool isOp(const char* op) const { return peek().kind == Tok::OP && peek().text == op; }

  [[noreturn]] void fail(const std::string& what) const
  {
    const Token& t = peek();
    const std::string found = t.kind == Tok::END ? "the end of the script" : "'" + t.text + "'";
    throw ScriptError("script error at column " + std::to_string(t.pos + 1) + ": " + what + ", found " + found,
                      t.pos + 1);
  }

  ExprPtr expression()
  {
    // Every recursive path (parentheses, nested conditionals) passes here: bound the depth so
    // a hostile script cannot overflow the stack.
    if (++depth_ > kMaxDepth)
      fail("expression nested too deeply");
    ExprPtr e = assignment();
    --depth_;
    return e;
  }

  ExprPtr assignment()
  {
    const size_t start = i_;
    ExprPtr lhs = conditional();
    if (peek().kind != Tok::OP)
      return lhs;
    static const std::pair<const char*, Assignment::Op> ops[] = {
      { ":=", Assignment::CREATE }, { "=", Assignment::EXISTING }, { "+=", Assignment::PLUS },
      { "-=", Assignment::MINUS },  { "*=", Assignment::TIMES },   { "/=", Assignment::DIV },
    };
    for (const auto& [text, op] : ops)
    {
      if (peek().text == text)
      {
        const auto* name = dynamic_cast<const Name*>(lhs.get());
        if (!name || i_ != start + 1)
        {
          i_ = start;
          fail(std::string("the left side of [") + text + "] must be a blackboard entry name");
        }
        ++i_;
        ExprPtr rhs = conditional();
        return std::make_shared<Assignment>(name->name, op, rhs);
      }
    }
    return lhs;
  }

  ExprPtr conditional()
  {
    ExprPtr cond = logical();
    if (!isOp("?"))
      return cond;
    ++i_;
    ExprPtr then_branch = expression();
    if (!isOp(":"))
      fail("expected ':' in the conditional operator");
    ++i_;
    ExprPtr else_branch = logical();
    return std::make_shared<Conditional>(cond, then_branch, else_branch);
  }

  ExprPtr logical()
  {
    ExprPtr lhs = comparison();
    while (isOp("&&") || isOp("||"))
    {
      const Binary::Op op = isOp("&&") ? Binary::LOGIC_AND : Binary::LOGIC_OR;
      ++i_;
      lhs = std::make_shared<Binary>(lhs, op, comparison());
    }
    return lhs;
  }

  ExprPtr comparison()
  {
    ExprPtr first = bitOr();
    static const std::pair<const char*, Comparison::Op> ops[] = {
      { "==", Comparison::EQ }, { "!=", Comparison::NE }, { "<=", Comparison::LE },
      { ">=", Comparison::GE }, { "<", Comparison::LT },  { ">", Comparison::GT },
    };
    std::shared_ptr<Comparison> cmp;
    while (peek().kind == Tok::OP)
    {
      bool matched = false;
      for (const auto& [text, op] : ops)
      {
        if (peek().text == text)
        {
          if (!cmp)
          {
            cmp = std::make_shared<Comparison>();
            cmp->operands.push_back(first);
          }
          ++i_;
          cmp->ops.push_back(op);
          cmp->operands.push_back(bitOr());
          matched = true;
          break;
        }
      }
      if (!matched)
        break;
    }
    if (cmp)
      return cmp;
    return first;
  }

  ExprPtr bitOr()
  {
    ExprPtr lhs = bitAnd();
    while (isOp("|") || isOp("^"))
    {
      const Binary::Op op = isOp("|") ? Binary::BIT_OR : Binary::BIT_XOR;
      ++i_;
      lhs = std::make_shared<Binary>(lhs, op, bitAnd());
    }
    return lhs;
  }

  ExprPtr bitAnd()
  {
    ExprPtr lhs = concat();
    while (isOp("&"))
    {
      ++i_;
      lhs = std::make_shared<Binary>(lhs, Binary::BIT_AND, concat());
    }
    return lhs;
  }

  ExprPtr concat()
  {
    ExprPtr lhs = sum();
    while (isOp(".."))
    {
      ++i_;
      lhs = std::make_shared<Binary>(lhs, Binary::CONCAT, sum());
    }
    return lhs;
  }

  ExprPtr sum()
  {
    ExprPtr lhs = product();
    while (isOp("+") || isOp("-"))
    {
      const Binary::Op op = isOp("+") ? Binary::PLUS : Binary::MINUS;
      ++i_;
      lhs = std::make_shared<Binary>(lhs, op, product());
    }
    return lhs;
  }

  ExprPtr product()
  {
    ExprPtr lhs = unary();
    while (isOp("*") || isOp("/"))
    {
      const Binary::Op op = isOp("*") ? Binary::TIMES : Binary::DIV;
      ++i_;
      lhs = std::make_shared<Binary>(lhs, op, unary());
    }
    return lhs;
  }

  ExprPtr unary()
  {
    if (isOp("-") || isOp("!") || isOp("~"))
    {
      const Unary::Op op = isOp("-") ? Unary::NEGATE : isOp("!") ? Unary::LOGICAL_NOT : Unary::COMPLEMENT;
      ++i_;
      if (++depth_ > kMaxDepth)
        fail("expression nested too deeply");
      ExprPtr operand = unary();
      --depth_;
      return std::make_shared<Unary>(op, operand);
    }
    return atom();
  }

  ExprPtr atom()
  {
    const Token& t = peek();
    switch (t.kind)
    {
      case Tok::NUMBER:
      case Tok::STRING:
        ++i_;
        return std::make_shared<Literal>(t.value);
      case Tok::TRUE_LIT:
        ++i_;
        return std::make_shared<Literal>(Any(true));
      case Tok::FALSE_LIT:
        ++i_;
        return std::make_shared<Literal>(Any(false));
      case Tok::NAME:
        ++i_;
        return std::make_shared<Name>(t.text);
      case Tok::OP:
        if (t.text == "(")
        {
          ++i_;
          ExprPtr inner = expression();
          if (!isOp(")"))
            fail("expected ')'");
          ++i_;
          return inner;
        }
        break;
      case Tok::END:
        break;
    }
    fail("expected an operand (a number, a string, true/false, a name or '(')");
  }

  static constexpr int kMaxDepth = 200;
  std::vector<Token> toks_;
  size_t i_ = 0;
  int depth_ = 0;
};
}  // namespace
}  // namespace script_ast

Script::Script() = default;
Script::~Script() = default;
Script::Script(const Script&) = default;
Script& Script::operator=(const Script&) = default;
Script::Script(Script&&) noexcept = default;
Script& Script::operator=(Script&&) noexcept = default;

Script Script::parse(StringView source)
{
  Script script;
  script.source_ = std::string(source);
  script_ast::Lexer lexer(source);
  script_ast::Parser parser(lexer.run());
  script.statements_ = parser.program();
  return script;
}

Any Script::evaluate(const ScriptEnvironment& env) const
{
  Any last;
  for (const auto& stmt : statements_)
    last = stmt->evaluate(env);
  return last;
}

bool Script::evaluateBool(const ScriptEnvironment& env) const
{
  const Any v = evaluate(env);
  if (v.empty())
    throw RuntimeError("the script '" + source_ + "' gives no value; a condition needs true or false");
  try
  {
    return v.cast<bool>();
  }
  catch (const std::exception& ex)
  {
    throw RuntimeError("the script '" + source_ + "' does not give a boolean: " + ex.what());
  }
}

std::string validateScript(StringView source)
{
  try
  {
    Script::parse(source);
    return {};
  }
  catch (const std::exception& ex)
  {
    return ex.what();
  }
}

}  // namespace adaptive_bt
