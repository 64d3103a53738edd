// Client text in error messages is quoted, escaped and bounded.
#include "text/excerpt.h"

#include <gtest/gtest.h>

#include <string>

namespace swingplate {
namespace {

TEST(ExcerptTest, ShortTextIsQuotedWhole) { EXPECT_EQ(Excerpt("job-12"), "\"job-12\""); }

TEST(ExcerptTest, LongTextIsCutAndTheCutSaysHowLong) {
  const std::string huge(1 << 20, 'a');
  const std::string e = Excerpt(huge);
  EXPECT_EQ(e, "\"" + std::string(kExcerptBytes, 'a') + "\"... (1048576 bytes)");
  EXPECT_LT(e.size(), 100u);
}

TEST(ExcerptTest, ControlAndNonAsciiBytesAreEscaped) {
  EXPECT_EQ(Excerpt(std::string("a\nb\"c\\\xff", 7)), "\"a\\x0ab\\\"c\\\\\\xff\"");
  EXPECT_EQ(Excerpt(std::string("\0", 1)), "\"\\x00\"");
}

TEST(ExcerptTest, BoundHoldsForAnyInput) {
  // Every byte escaped: at most 4 characters per shown byte, plus the marker.
  const std::string worst(10000, '\x01');
  EXPECT_LE(Excerpt(worst).size(), 4 * kExcerptBytes + 32);
}

}  // namespace
}  // namespace swingplate
