#include "adaptive_bt/core/any.h"

#include <gtest/gtest.h>

using namespace adaptive_bt;

TEST(Any, NumbersConvertWithRangeChecks)
{
  EXPECT_EQ(Any(42).cast<int>(), 42);
  EXPECT_EQ(Any(true).cast<int>(), 1);
  EXPECT_TRUE(Any(1.0).cast<bool>());
  EXPECT_THROW(Any(2.0).cast<bool>(), RuntimeError);
  EXPECT_THROW(Any(2.5).cast<int>(), RuntimeError);
  EXPECT_EQ(Any(3.0).cast<int>(), 3);
  EXPECT_THROW(Any(-1).cast<unsigned>(), RuntimeError);
  EXPECT_THROW(Any(int64_t(1) << 40).cast<int32_t>(), RuntimeError);
  EXPECT_DOUBLE_EQ(Any(7).cast<double>(), 7.0);
  EXPECT_TRUE(Any(1).isNumber());
  EXPECT_TRUE(Any(false).isNumber());
}

TEST(Any, StringsParseAndNumbersPrint)
{
  EXPECT_EQ(Any("12").cast<int>(), 12);
  EXPECT_EQ(Any(0.1).cast<std::string>(), "0.1");
  EXPECT_EQ(Any(true).cast<std::string>(), "true");
  EXPECT_THROW(Any("x").cast<double>(), RuntimeError);
  EXPECT_THROW(Any().cast<int>(), RuntimeError);
}

TEST(Any, CopyIntoKeepsTheDestinationType)
{
  Any dst(5);
  Any(7.0).copyInto(dst);
  EXPECT_EQ(dst.kind(), Any::Kind::INT);
  EXPECT_EQ(dst.cast<int>(), 7);
  EXPECT_THROW(Any(7.5).copyInto(dst), RuntimeError);
  Any s("a");
  EXPECT_THROW(Any(1).copyInto(s), RuntimeError);
}

// 2^63 (INT64_MAX rounded to double) and 2^64 are out of range of int64 and uint64, though a
// "> max" test against the rounded maximum lets them through.
TEST(Any, DoublesJustBeyondTheIntegerRangeAreOutOfRange)
{
  EXPECT_THROW(Any(9223372036854775808.0).cast<int64_t>(), RuntimeError);
  EXPECT_THROW(Any(18446744073709551616.0).cast<uint64_t>(), RuntimeError);
  EXPECT_EQ(Any(-9223372036854775808.0).cast<int64_t>(), std::numeric_limits<int64_t>::min());
  EXPECT_EQ(Any(9223372036854774784.0).cast<int64_t>(), int64_t(9223372036854774784));
  EXPECT_THROW(Any(2147483648.0).cast<int32_t>(), RuntimeError);
  EXPECT_EQ(Any(2147483647.0).cast<int32_t>(), 2147483647);
}
