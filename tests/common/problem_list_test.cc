// ProblemList: every problem of an input reported, in order, bounded.
#include "status/problem_list.h"

#include <gtest/gtest.h>

#include <string>

namespace swingplate {
namespace {

TEST(ProblemListTest, EmptyIsOk) {
  ProblemList list;
  list.Add(Status::Ok());
  EXPECT_TRUE(list.empty());
  EXPECT_TRUE(list.ToStatus().ok());
}

TEST(ProblemListTest, ReportsEveryProblemInOrder) {
  ProblemList list;
  list.Add("model.plate.mass_kg", "must be > 0");
  list.Add(Status::InvalidArgument("solver.step_s", "must be <= 0.1"));
  list.Add(Status::InvalidArguments({{"a", "r1"}, {"b", "r2"}}));
  const Status s = list.ToStatus();
  ASSERT_EQ(s.code(), StatusCode::kInvalidArgument);
  ASSERT_EQ(s.problems().size(), 4u);
  EXPECT_EQ(s.problems()[1].field, "solver.step_s");
  EXPECT_EQ(s.problems()[3].rule, "r2");
  EXPECT_EQ(s.field(), "model.plate.mass_kg");
  EXPECT_EQ(s.rule(), "must be > 0");
  EXPECT_EQ(s.message(), "model.plate.mass_kg: must be > 0 (and 3 more)");
}

TEST(ProblemListTest, ListsAtMostTheCapAndCountsTheRest) {
  ProblemList list;
  const size_t n = ProblemList::kMaxProblems + 7;
  for (size_t i = 0; i < n; ++i) list.Add("f" + std::to_string(i), "bad");
  EXPECT_EQ(list.count(), n);
  const Status s = list.ToStatus();
  ASSERT_EQ(s.problems().size(), ProblemList::kMaxProblems + 1);
  EXPECT_EQ(s.problems().back().field, "");
  EXPECT_NE(s.problems().back().rule.find("7 more problems not listed"), std::string::npos);
}

TEST(ProblemListTest, AnotherErrorWins) {
  ProblemList list;
  list.Add("a", "r");
  list.Add(Status::Internal("table is missing a field"));
  list.Add(Status::Internal("second"));
  const Status s = list.ToStatus();
  EXPECT_EQ(s.code(), StatusCode::kInternal);
  EXPECT_EQ(s.message(), "table is missing a field");
}

TEST(ProblemListTest, InvalidArgumentsNeedsAProblem) {
  EXPECT_EQ(Status::InvalidArguments({}).code(), StatusCode::kInternal);
  EXPECT_TRUE(Status::Internal("x").problems().empty());
  EXPECT_EQ(Status::Internal("x").field(), "");
}

}  // namespace
}  // namespace swingplate
