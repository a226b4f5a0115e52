#include "cfplan/core/number_text.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_utilities/expect.h"

namespace cfplan {
namespace {

TEST(ParseReal, ReadsDecimalAndScientificForms) {
  EXPECT_EQ(ParseReal("12", "x"), 12.0);
  EXPECT_EQ(ParseReal("-0.5", "x"), -0.5);
  EXPECT_EQ(ParseReal(".5", "x"), 0.5);
  EXPECT_EQ(ParseReal("5.", "x"), 5.0);
  EXPECT_EQ(ParseReal("+2E+3", "x"), 2000.0);
  EXPECT_EQ(ParseReal(" \t7 ", "x"), 7.0);
  EXPECT_EQ(ParseReal("0.1", "x"), 0.1);  // correctly rounded
  EXPECT_EQ(ParseReal("1.7976931348623157e308", "x"), std::numeric_limits<double>::max());
}

TEST(ParseReal, AcceptsSubnormalsAndRoundsUnderflowToZero) {
  EXPECT_EQ(ParseReal("1e-320", "x"), 1e-320);
  EXPECT_GT(ParseReal("1e-320", "x"), 0.0);
  EXPECT_EQ(ParseReal("4.9e-324", "x"), std::numeric_limits<double>::denorm_min());
  const double zero = ParseReal("1e-400", "x");
  EXPECT_EQ(zero, 0.0);
  EXPECT_FALSE(std::signbit(zero));
  EXPECT_TRUE(std::signbit(ParseReal("-1e-400", "x")));
}

TEST(ParseReal, RejectsNonFiniteOverflowAndJunkNamingTheValue) {
  for (const char* text : {"nan", "NaN", "inf", "-inf", "infinity", ".inf", "-.Inf", ".nan"}) {
    CFPLAN_EXPECT_THROWS_MESSAGE(ParseReal(text, "--k"),
                                 std::string("--k: '") + text + "' is not a finite number");
  }
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseReal("1e400", "--k"), "--k: '1e400' is out of range");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseReal("-1e400", "--k"), "the largest number is 1.79769e+308");
  for (const char* text : {"", " ", "abc", "1,5", "0x10", "1e", "1e+", "--1", "+-1", "1 2", ".",
                           "e5", "1.2.3", "5f", "١"}) {
    CFPLAN_EXPECT_THROWS_MESSAGE(ParseReal(text, "key"), "is not a number");
  }
}

TEST(ParseReal, LongTextIsShortenedInTheMessage) {
  const std::string text(1000, '9');
  try {
    ParseReal(text + "x", "--pose");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 100u) << e.what();
  }
}

TEST(ParseInteger, ReadsDigitsWithinTheRange) {
  EXPECT_EQ(ParseInteger("42", "-n", 0, 100), 42);
  EXPECT_EQ(ParseInteger("+7", "-n", 0, 100), 7);
  EXPECT_EQ(ParseInteger("-3", "-n", -5, 5), -3);
  EXPECT_EQ(ParseInteger("9223372036854775807", "-n", 0, std::numeric_limits<std::int64_t>::max()),
            std::numeric_limits<std::int64_t>::max());
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseInteger("101", "-n", 0, 100),
                               "-n: 101 is out of range [0, 100]");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseInteger("-1", "-n", 0, 100), "out of range [0, 100]");
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseInteger("99999999999999999999", "-n", 0, 100), "out of range");
  for (const char* text : {"", "1e3", "1.0", "+-1", "-", "+", "0x1", "1 2", "nan"}) {
    CFPLAN_EXPECT_THROWS_MESSAGE(ParseInteger(text, "-n", 0, 100), "is not an integer");
  }
}

TEST(ParseUnsigned, ReadsTheWhole64BitRangeAndRefusesSigns) {
  EXPECT_EQ(ParseUnsigned("0", "--seed"), 0u);
  EXPECT_EQ(ParseUnsigned("18446744073709551615", "--seed"),
            std::numeric_limits<std::uint64_t>::max());
  CFPLAN_EXPECT_THROWS_MESSAGE(ParseUnsigned("18446744073709551616", "--seed"),
                               "--seed: 18446744073709551616 is out of range");
  for (const char* text : {"-1", "+1", "", "1e3", "one", "0x10"}) {
    CFPLAN_EXPECT_THROWS_MESSAGE(ParseUnsigned(text, "--seed"), "is not an unsigned integer");
  }
}

TEST(CompactNumber, PrintsSixSignificantDigits) {
  EXPECT_EQ(CompactNumber(std::numeric_limits<double>::max()), "1.79769e+308");
  EXPECT_EQ(CompactNumber(0.001), "0.001");
  EXPECT_EQ(CompactNumber(10000), "10000");
  EXPECT_EQ(CompactNumber(0.1 + 0.2), "0.3");
}

}  // namespace
}  // namespace cfplan
