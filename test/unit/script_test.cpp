// The scripting language: BT.CPP 4 operators, precedence, types and every error path.
#include "adaptive_bt/core/script.h"

#include <gtest/gtest.h>

#include "adaptive_bt/core/blackboard.h"

using namespace adaptive_bt;

namespace
{
struct Env
{
  Blackboard::Ptr bb = Blackboard::create();
  ScriptingEnums enums { { "RED", 1 }, { "GREEN", 2 } };
  Any eval(const std::string& code) { return Script::parse(code).evaluate({ bb.get(), &enums }); }
  std::string error(const std::string& code)
  {
    try
    {
      eval(code);
    }
    catch (const std::exception& ex)
    {
      return ex.what();
    }
    return "NO ERROR";
  }
};
}  // namespace

TEST(Script, ArithmeticIsDoubleAndComparisonsGiveOneOrZero)
{
  Env e;
  EXPECT_DOUBLE_EQ(e.eval("1 + 2 * 3").cast<double>(), 7.0);
  EXPECT_DOUBLE_EQ(e.eval("(1 + 2) * 3").cast<double>(), 9.0);
  EXPECT_DOUBLE_EQ(e.eval("7 / 2").cast<double>(), 3.5);
  EXPECT_DOUBLE_EQ(e.eval("-2 - -3").cast<double>(), 1.0);
  EXPECT_EQ(e.eval("3 > 2").kind(), Any::Kind::DOUBLE);
  EXPECT_DOUBLE_EQ(e.eval("1 < 2 < 3").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(e.eval("3 > 2 > 1").cast<double>(), 1.0);  // chained: 3>2 and 2>1
  EXPECT_DOUBLE_EQ(e.eval("0.1 + 0.2 == 0.3").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(e.eval("0x10 | 1").cast<double>(), 17.0);
  EXPECT_DOUBLE_EQ(e.eval("6 & 3").cast<double>(), 2.0);
  EXPECT_DOUBLE_EQ(e.eval("6 ^ 3").cast<double>(), 5.0);
  EXPECT_DOUBLE_EQ(e.eval("~0").cast<double>(), -1.0);
}

TEST(Script, LogicHasEqualPrecedenceLeftToRightAsInBehaviorTreeCpp)
{
  Env e;
  // (true || false) && false: && does not bind tighter than ||.
  EXPECT_DOUBLE_EQ(e.eval("true || false && false").cast<double>(), 0.0);
  EXPECT_DOUBLE_EQ(e.eval("!false && true").cast<double>(), 1.0);
  EXPECT_NE(e.error("2 && true").find("convert to bool"), std::string::npos);
}

TEST(Script, AssignmentsAndCompoundOperators)
{
  Env e;
  e.eval("a := 1; a += 4; a *= 2; a -= 1; a /= 3");
  EXPECT_DOUBLE_EQ(e.bb->get<double>("a"), 3.0);
  EXPECT_EQ(e.bb->getEntry("a")->value.kind(), Any::Kind::INT);  // created as int, stays int
  e.eval("s := 'ab'; s += 'cd'");
  EXPECT_EQ(e.bb->get<std::string>("s"), "abcd");
  EXPECT_NE(e.error("b = 1").find("doesn't exist yet; to create it, use the operator [:=]"), std::string::npos);
  EXPECT_NE(e.error("a := 2.5").find("error assigning a value to entry [a]"), std::string::npos);
  e.eval("@root_key := 5");
  EXPECT_EQ(e.bb->get<int>("root_key"), 5);
}

TEST(Script, ConditionalStringsAndEnums)
{
  Env e;
  EXPECT_EQ(e.eval("1 < 2 ? 'yes' : 'no'").cast<std::string>(), "yes");
  EXPECT_EQ(e.eval("'a' .. 'b' .. 3").cast<std::string>(), "ab3");
  EXPECT_EQ(e.eval("\"dq\" + 'sq'").cast<std::string>(), "dqsq");
  EXPECT_DOUBLE_EQ(e.eval("GREEN == 2").cast<double>(), 1.0);
  e.eval("color := 'RED'");
  EXPECT_DOUBLE_EQ(e.eval("color == RED").cast<double>(), 1.0);  // a string compared with a number: enum lookup
  EXPECT_DOUBLE_EQ(e.eval("'true' == 1").cast<double>(), 1.0);
  EXPECT_DOUBLE_EQ(e.eval("'abc' < 'abd'").cast<double>(), 1.0);
}

TEST(Script, RuntimeErrors)
{
  Env e;
  EXPECT_NE(e.error("missing + 1").find("variable not found: missing"), std::string::npos);
  EXPECT_NE(e.error("'a' - 1").find("not permitted"), std::string::npos);
  EXPECT_NE(e.error("-'a'").find("not defined for strings"), std::string::npos);
  EXPECT_NE(e.error("1.5 | 1").find("integer operands"), std::string::npos);
  e.bb->createEntry("empty", TypeInfo());
  EXPECT_NE(e.error("empty + 1").find("not initialized"), std::string::npos);
}

TEST(Script, SyntaxErrorsGiveTheColumn)
{
  const auto err = [](const std::string& code) { return validateScript(code); };
  EXPECT_EQ(err("a := 1; b := a + 2"), "");
  EXPECT_EQ(err(""), "");
  EXPECT_EQ(err("a := 1;"), "");
  EXPECT_NE(err("a := ").find("column 6: expected an operand"), std::string::npos) << err("a := ");
  EXPECT_NE(err("(1 + 2").find("expected ')'"), std::string::npos);
  EXPECT_NE(err("1 + 2 = 3").find("must be a blackboard entry name"), std::string::npos);
  EXPECT_NE(err("'open").find("unterminated string"), std::string::npos);
  EXPECT_NE(err("a $ b").find("unexpected character '$'"), std::string::npos);
  EXPECT_NE(err("1 2").find("expected ';'"), std::string::npos);
  EXPECT_NE(err("a ? b").find("expected ':'"), std::string::npos);
  EXPECT_NE(err("12abc").find("invalid character"), std::string::npos);
  EXPECT_NE(err(std::string(500, '(') + "1" + std::string(500, ')')).find("nested too deeply"), std::string::npos);
  EXPECT_NE(err(std::string(500, '-') + "1").find("nested too deeply"), std::string::npos);
}

// Found by fuzz_script_parser (UBSan: "-nan is outside the range of representable values of
// type 'long'"): ~ converted its operand to int64 without rejecting NaN, nor 2^63, which
// passes a "> INT64_MAX" test once INT64_MAX is rounded to double.
TEST(Script, ComplementOfANumberWithoutAnInt64ValueIsAnError)
{
  Env e;
  const std::string expected = "number out of range for the bitwise operator [~]";
  EXPECT_NE(e.error("~(0/0)").find(expected), std::string::npos) << e.error("~(0/0)");
  EXPECT_NE(e.error("~9223372036854775807").find(expected), std::string::npos) << e.error("~9223372036854775807");
  EXPECT_NE(e.error("~(1/0)").find(expected), std::string::npos);
  EXPECT_EQ(e.eval("~(0 - 9223372036854775807 - 1)").cast<double>(), 9223372036854775807.0);
  EXPECT_EQ(e.eval("~5").cast<double>(), -6.0);
}
