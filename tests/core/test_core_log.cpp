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

}  // namespace
