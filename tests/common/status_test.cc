// Status and Result<T>: misuse fails loudly (an error value is never read as a
// value, an OK status never poses as a missing value).
#include "status/status.h"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace swingplate {
namespace {

TEST(StatusTest, InvalidArgumentNamesFieldAndRule) {
  const Status s = Status::InvalidArgument("model.link2.length_m", "must be > 0");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(s.field(), "model.link2.length_m");
  EXPECT_EQ(s.rule(), "must be > 0");
  EXPECT_EQ(s.message(), "model.link2.length_m: must be > 0");
  EXPECT_EQ(Status::Ok().ToString(), "OK");
}

TEST(StatusTest, CodesAreTheCanonicalNumbers) {
  // The service maps a Status to gRPC by number (grpc::StatusCode uses the same).
  EXPECT_EQ(static_cast<int>(StatusCode::kInvalidArgument), 3);
  EXPECT_EQ(static_cast<int>(StatusCode::kResourceExhausted), 8);
  EXPECT_EQ(static_cast<int>(StatusCode::kUnavailable), 14);
  EXPECT_EQ(static_cast<int>(StatusCode::kUnauthenticated), 16);
}

TEST(StatusTest, FromCodeRefusesOk) {
  EXPECT_EQ(Status::FromCode(StatusCode::kNotFound, "x").code(), StatusCode::kNotFound);
  const Status s = Status::FromCode(StatusCode::kOk, "x");
  EXPECT_EQ(s.code(), StatusCode::kInternal);
}

TEST(ResultTest, HoldsValueOrError) {
  Result<int> v = 42;
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v, 42);
  EXPECT_EQ(v.value(), 42);
  Result<std::string> e = Status::NotFound("no job");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.status().code(), StatusCode::kNotFound);
}

TEST(ResultTest, OkStatusBecomesInternalError) {
  Result<int> r = Status::Ok();
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
}

TEST(ResultTest, MovesOutTheValue) {
  Result<std::string> r = std::string(100, 'x');
  std::string s = std::move(r).value();
  EXPECT_EQ(s.size(), 100u);
}

using ResultDeathTest = ::testing::Test;

TEST_F(ResultDeathTest, ValueOfAnErrorAborts) {
  Result<int> r = Status::Internal("disk on fire");
  EXPECT_DEATH((void)r.value(), "value\\(\\) on an error: disk on fire");
  EXPECT_DEATH((void)*r, "disk on fire");
  const Result<std::string> c = Status::Cancelled("stopped");
  EXPECT_DEATH((void)c->size(), "stopped");
}

// [[nodiscard]] on both types (a dropped error is a compiler warning); the
// attribute is not observable at run time, so this pins the types' shape.
static_assert(std::is_default_constructible_v<Status>);
static_assert(!std::is_default_constructible_v<Result<int>>);

}  // namespace
}  // namespace swingplate
