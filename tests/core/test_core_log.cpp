#include <gtest/gtest.h>

#include <sstream>

#include "pemo/core/log.hpp"

namespace {

std::string emitAll(pemo::Verbosity verbosity) {
  std::ostringstream out;
  pemo::Log log(verbosity, out);
  log.info("I");
  log.detail("D");
  log.warn("W");
  log.progress("P");
  log.error("E");
  return out.str();
}

TEST(CoreLog, QuietShowsOnlyErrors) {
  EXPECT_EQ(emitAll(pemo::Verbosity::Quiet), "error: E\n");
}

TEST(CoreLog, NormalHidesDetail) {
  EXPECT_EQ(emitAll(pemo::Verbosity::Normal), "I\nwarning: W\nP\nerror: E\n");
}

TEST(CoreLog, VerboseShowsEverything) {
  EXPECT_EQ(emitAll(pemo::Verbosity::Verbose), "I\nD\nwarning: W\nP\nerror: E\n");
}

// Messages quote user input; a key or file name with a line break must not split the line.
TEST(CoreLog, ErrorsAndWarningsStayOnOneLine) {
  std::ostringstream out;
  pemo::Log log(pemo::Verbosity::Normal, out);
  log.error("key 'a\nb\r' \x1b[31mred\x7f\tend");
  log.warn("line\nbreak");
  EXPECT_EQ(out.str(), "error: key 'a\\nb\\r' \\x1b[31mred\\x7f\tend\nwarning: line\\nbreak\n");
}

// Bytes of a binary file quoted in a message must not make stderr invalid UTF-8; valid
// multi-byte characters (names, the degree sign) pass unchanged.
TEST(CoreLog, InvalidUtf8IsEscapedAndValidUtf8Kept) {
  std::ostringstream out;
  pemo::Log log(pemo::Verbosity::Quiet, out);
  log.error("\xff \xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96 \xc0\xaf \xed\xa0\x80 \xe2\x82");
  EXPECT_EQ(out.str(),
            "error: \\xff \xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96 \\xc0\\xaf "
            "\\xed\\xa0\\x80 \\xe2\\x82\n");
}

TEST(CoreLog, InfoKeepsItsLineBreaks) {
  std::ostringstream out;
  pemo::Log log(pemo::Verbosity::Normal, out);
  log.info("summary\n  details");
  EXPECT_EQ(out.str(), "summary\n  details\n");
}

}  // namespace
