#include <gtest/gtest.h>

#include <stdexcept>

#include "pemo/core/error.hpp"
#include "pemo/core/exit_status.hpp"

namespace {

TEST(CoreErrors, EachSubclassCarriesItsCategoryAndMessage) {
  const pemo::ModelError model("arm.urdf: link 'a': mass is 0");
  const pemo::InputError input("p.yaml: key 'x'");
  const pemo::PluginError plugin("foo.so: no entry point");
  const pemo::SolverError solver("ipopt: crashed");
  EXPECT_EQ(model.category(), pemo::ErrorCategory::Model);
  EXPECT_EQ(input.category(), pemo::ErrorCategory::Input);
  EXPECT_EQ(plugin.category(), pemo::ErrorCategory::Plugin);
  EXPECT_EQ(solver.category(), pemo::ErrorCategory::Solver);
  EXPECT_STREQ(model.what(), "arm.urdf: link 'a': mass is 0");
  EXPECT_STREQ(pemo::toString(pemo::ErrorCategory::Plugin), "plugin");
}

TEST(CoreErrors, UserFixableProblemsExitTwoAndBugsExitThree) {
  EXPECT_EQ(pemo::exitStatusFor(pemo::ModelError("m")), pemo::ExitStatus::InvalidInput);
  EXPECT_EQ(pemo::exitStatusFor(pemo::InputError("i")), pemo::ExitStatus::InvalidInput);
  EXPECT_EQ(pemo::exitStatusFor(pemo::PluginError("p")), pemo::ExitStatus::InvalidInput);
  EXPECT_EQ(pemo::exitStatusFor(pemo::SolverError("s")), pemo::ExitStatus::Internal);
  EXPECT_EQ(pemo::exitStatusFor(pemo::IoError("disk full")), pemo::ExitStatus::OutputError);
  EXPECT_EQ(static_cast<int>(pemo::ExitStatus::OutputError), 4);
  EXPECT_EQ(pemo::exitStatusFor(std::logic_error("bug")), pemo::ExitStatus::Internal);
  EXPECT_EQ(static_cast<int>(pemo::ExitStatus::NotSolved), 1);
}

}  // namespace
