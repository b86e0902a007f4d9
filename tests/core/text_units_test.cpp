// The shared text helpers, units and enum name tables.
#include <gtest/gtest.h>

#include "kecra/core/enum_names.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"

namespace kecra {
namespace {

enum class Colour { kRed, kGreen, kBlue };
constexpr EnumName<Colour> kColourNames[] = {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}};
static_assert(IsCompleteTable(kColourNames));
constexpr EnumName<Colour> kOutOfOrder[] = {{Colour::kGreen, "green"}, {Colour::kRed, "red"}};
static_assert(!IsCompleteTable(kOutOfOrder));
constexpr EnumName<Colour> kTwice[] = {{Colour::kRed, "red"}, {Colour::kGreen, "red"}};
static_assert(!IsCompleteTable(kTwice));

TEST(EnumNamesTest, BothDirectionsAndTheListForMessages) {
  EXPECT_STREQ(NameOf(kColourNames, Colour::kBlue), "blue");
  EXPECT_EQ(ValueOf(kColourNames, "green"), Colour::kGreen);
  EXPECT_FALSE(ValueOf(kColourNames, "Green"));  // exact spelling
  EXPECT_FALSE(ValueOf(kColourNames, ""));
  EXPECT_STREQ(NameOf(kOutOfOrder, Colour::kBlue), "?");
  EXPECT_EQ(NameList(kColourNames), "red, green or blue");
  EXPECT_EQ(NameList(kColourNames, ", "), "red, green, blue");
}

TEST(TextTest, WordsTrimLowerJoin) {
  EXPECT_EQ(Words("Put the RED cube on top-of the blue_cube, 5 cm!"),
            (std::vector<std::string>{"put", "the", "red", "cube", "on", "top", "of", "the", "blue", "cube", "5", "cm"}));
  EXPECT_TRUE(Words(" \t,;").empty());
  EXPECT_EQ(Words("caf\xc3\xa9 au lait"), (std::vector<std::string>{"caf", "au", "lait"}));  // non-ASCII separates
  EXPECT_EQ(Trim("  \t approve \r\n"), "approve");
  EXPECT_EQ(Trim(" \n "), "");
  EXPECT_EQ(Lower("Blue CUBE 3"), "blue cube 3");
  EXPECT_EQ(Join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(Join({}, "; "), "");
}

TEST(TextTest, FirstInvalidUtf8FindsTheFirstBadByte) {
  EXPECT_EQ(FirstInvalidUtf8("plain ascii\n"), std::nullopt);
  EXPECT_EQ(FirstInvalidUtf8("caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x98\x80"), std::nullopt);  // é, an em dash, an emoji
  EXPECT_EQ(FirstInvalidUtf8("ab\xFF" "cd"), 2u);
  EXPECT_EQ(FirstInvalidUtf8("\x80"), 0u);                // a stray continuation byte
  EXPECT_EQ(FirstInvalidUtf8("x\xC0\xAF"), 1u);          // an overlong '/'
  EXPECT_EQ(FirstInvalidUtf8("\xED\xA0\x80"), 0u);      // a surrogate
  EXPECT_EQ(FirstInvalidUtf8("ok\xE2\x80"), 2u);         // truncated at the end
  EXPECT_EQ(FirstInvalidUtf8("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
}

TEST(TextTest, ValidUtf8ReplacesBadBytesAndAbbreviatedNeverSplitsACharacter) {
  EXPECT_EQ(ValidUtf8("plain"), "plain");
  EXPECT_EQ(ValidUtf8("a\xff" "b\xc3"), "a\xEF\xBF\xBD" "b\xEF\xBF\xBD");
  EXPECT_EQ(ValidUtf8("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_FALSE(FirstInvalidUtf8(ValidUtf8("\xed\xa0\x80 \xc0\xaf")).has_value());
  const std::string accents = "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9";  // 4 characters, 8 bytes
  const std::string cut = Abbreviated(accents, 3);
  EXPECT_EQ(cut, "\xc3\xa9... (8 characters)");
  EXPECT_FALSE(FirstInvalidUtf8(cut).has_value());
}

TEST(UnitsTest, CentimetresAndDegreesForPeople) {
  EXPECT_EQ(Cm(0.0312), "3.1");
  EXPECT_EQ(Cm(-0.005), "-0.5");
  EXPECT_EQ(Deg(kPi / 4), "45.0");
  EXPECT_EQ(Deg(kPi, 0), "180");
  EXPECT_DOUBLE_EQ(Radians(Degrees(1.25)), 1.25);
}

}  // namespace
}  // namespace kecra
