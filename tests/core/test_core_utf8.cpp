// The well-formed byte sequences of Unicode table 3-7, and the ill-formed ones next to them.
#include <gtest/gtest.h>

#include <string>

#include "pemo/core/utf8.hpp"

namespace {

using pemo::firstInvalidUtf8;
using pemo::utf8Problem;
constexpr auto kValid = std::string::npos;

TEST(CoreUtf8, WellFormedSequencesOfEveryLengthPass) {
  EXPECT_EQ(firstInvalidUtf8(""), kValid);
  EXPECT_EQ(firstInvalidUtf8("plain ascii\n\t~"), kValid);
  EXPECT_EQ(firstInvalidUtf8("\xC3\xA9"), kValid);          // U+00E9
  EXPECT_EQ(firstInvalidUtf8("\xE2\x82\xAC"), kValid);      // U+20AC
  EXPECT_EQ(firstInvalidUtf8("\xED\x9F\xBF"), kValid);      // U+D7FF, last before the surrogates
  EXPECT_EQ(firstInvalidUtf8("\xEE\x80\x80"), kValid);      // U+E000, first after them
  EXPECT_EQ(firstInvalidUtf8("\xF0\x9F\x98\x80"), kValid);  // U+1F600
  EXPECT_EQ(firstInvalidUtf8("\xF4\x8F\xBF\xBF"), kValid);  // U+10FFFF, the last code point
  EXPECT_EQ(firstInvalidUtf8(std::string("nul\0inside", 10)), kValid);
}

TEST(CoreUtf8, IllFormedSequencesAreFoundAtTheirFirstByte) {
  EXPECT_EQ(firstInvalidUtf8("ab\x80"), 2u);                // stray continuation byte
  EXPECT_EQ(firstInvalidUtf8("a\xFF"), 1u);                 // never in UTF-8
  EXPECT_EQ(firstInvalidUtf8("\xC0\xAF"), 0u);              // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xC1\xBF"), 0u);              // overlong
  EXPECT_EQ(firstInvalidUtf8("\xE0\x80\xAF"), 0u);          // overlong 3-byte '/'
  EXPECT_EQ(firstInvalidUtf8("\xF0\x80\x80\xAF"), 0u);      // overlong 4-byte '/'
  EXPECT_EQ(firstInvalidUtf8("x\xED\xA0\x80"), 1u);         // U+D800, a surrogate
  EXPECT_EQ(firstInvalidUtf8("\xF4\x90\x80\x80"), 0u);      // U+110000, past the last code point
  EXPECT_EQ(firstInvalidUtf8("\xF5\x80\x80\x80"), 0u);      // lead byte past F4
  EXPECT_EQ(firstInvalidUtf8("\xE2\x82"), 0u);              // cut off by the end
  EXPECT_EQ(firstInvalidUtf8("\xE2\x82z"), 0u);             // third byte not a continuation
  EXPECT_EQ(firstInvalidUtf8("\xC3\xA9\xF0\x9F\x98"), 2u);  // valid, then a truncated 4-byte
}

TEST(CoreUtf8, ProblemNamesTheLineAndTheByte) {
  EXPECT_EQ(utf8Problem("fine\n\xC3\xA9\n"), "");
  EXPECT_EQ(utf8Problem("one\ntwo\nth\xFFree"), "3: byte 0xFF is not valid UTF-8");
  EXPECT_EQ(utf8Problem("\x80"), "1: byte 0x80 is not valid UTF-8");
}

}  // namespace
