// The contract every constraint kind of the point-to-point NLP keeps (tasks/src/nlp/), so that a
// new kind is one file plus its registration: the composition merges the kinds' rows by place
// and lays out their Jacobian blocks row by row, matches rows of two problems by key, and adds
// the exact second derivatives a kind declares.

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "nlp/constraint_sets.hpp"
#include "nlp/spline_variables.hpp"
#include "task_fixtures.hpp"

namespace {

using pemo::tasks::LimitKind;
using pemo::tasks::RefinementRow;

struct Case {
  std::vector<std::string> overrides;
  std::string label;
};

class TasksNlpPieces : public ::testing::TestWithParam<Case> {};

TEST_P(TasksNlpPieces, EverySetKeepsTheContract) {
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml", GetParam().overrides);
  const std::vector<RefinementRow> refinement{{0.123, LimitKind::Torque, 0},
                                              {0.5005, LimitKind::Velocity, 1},
                                              {0.5005, LimitKind::Position, 2}};
  const pemo::tasks::detail::SplineVariables variables(task.spec, refinement);
  const auto sets =
      pemo::tasks::detail::makeConstraintSets({variables, task.spec, refinement, task.model});
  const int S = variables.numSamples();
  const int n = variables.size();
  int rows = 0;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const auto& set = *sets[s];
    SCOPED_TRACE("set " + std::to_string(s));
    rows += set.numRows();
    std::set<std::pair<int, double>> keys;
    std::vector<int> entriesPerRow(static_cast<std::size_t>(set.numRows()), 0);
    int previousRow = 0;
    for (const auto& e : set.structure()) {
      // Each row's entries together and in local row order: the Jacobian is laid out row by row.
      ASSERT_GE(e.row, previousRow);
      ASSERT_LT(e.row, set.numRows());
      ASSERT_GE(e.col, 0);
      ASSERT_LT(e.col, n);
      previousRow = e.row;
      ++entriesPerRow[static_cast<std::size_t>(e.row)];
    }
    for (int row = 0; row < set.numRows(); ++row) {
      EXPECT_GT(entriesPerRow[static_cast<std::size_t>(row)], 0) << "constant row " << row;
      EXPECT_GE(set.place(row), 0);
      EXPECT_LE(set.place(row), S);
      if (row > 0) {
        EXPECT_GE(set.place(row), set.place(row - 1)) << row;
      }
      EXPECT_LE(set.lower(row), set.upper(row));
      const int k = set.elementSample(row);
      EXPECT_TRUE(k == -1 || k == set.place(row)) << "an element row sits at its sample";
      // Multipliers carry over by key: two rows of one set must not share one.
      const auto key = set.key(row);
      EXPECT_TRUE(keys.insert({key.joint, key.where}).second) << row;
    }
    for (const auto& e : set.hessianEntries()) {
      EXPECT_GE(e.row, e.col);
      EXPECT_LT(e.row, n);
      EXPECT_GE(e.col, 0);
    }
  }
  EXPECT_GT(rows, 0);
}

// The refinement rows are extra samples of the kind they name, and only that kind's set has them.
TEST(TasksNlpPieces, RefinementRowsBelongToTheirKind) {
  auto task = pemo::test::exampleTask("humanoid_arm/time_optimal.yaml",
                                      {"constraints.position=true", "constraints.velocity=true",
                                       "constraints.velocity_hull=false"});
  const std::vector<RefinementRow> refinement{{0.123, LimitKind::Torque, 0}};
  const pemo::tasks::detail::SplineVariables variables(task.spec, refinement);
  const auto sets =
      pemo::tasks::detail::makeConstraintSets({variables, task.spec, refinement, task.model});
  const double uniform = variables.samples().taus[5];
  ASSERT_TRUE(variables.uniformSample(5));
  int torque = 0;
  for (const auto& set : sets) {
    EXPECT_FALSE(set->constrains(0.123, LimitKind::Position, 0));
    EXPECT_FALSE(set->constrains(0.123, LimitKind::Torque, 1));
    torque += set->constrains(0.123, LimitKind::Torque, 0) ? 1 : 0;
    // A uniform sample has every joint of every sampled kind.
    for (const LimitKind kind : {LimitKind::Position, LimitKind::Velocity, LimitKind::Torque})
      if (set->samplesLimit(kind, 1)) {
        EXPECT_TRUE(set->constrains(uniform, kind, 1));
      }
  }
  EXPECT_EQ(torque, 1);
}

INSTANTIATE_TEST_SUITE_P(
    PaperArm, TasksNlpPieces,
    ::testing::Values(Case{{}, "defaults_free_tf"},
                      Case{{"trajectory.final_time=1.5", "constraints.velocity_hull=true"},
                           "hull_fixed_tf"},
                      Case{{"constraints.position=true", "constraints.velocity=true",
                            "constraints.velocity_hull=true", "limits.elbow.acceleration=80",
                            "limits.shoulder_flexion.jerk=900"},
                           "every_kind_free_tf"}),
    [](const auto& info) { return info.param.label; });

}  // namespace
