// ProgressBar: the final line is printed once (issue 11.8: it was printed
// twice, the redraw visible wherever \r does not return), in place on a
// terminal and as plain lines otherwise.
#include "progress_bar.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace swingplate::cli {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ProgressBar, TheFinalLineIsPrintedOnceOnATerminal) {
  std::ostringstream out;
  {
    ProgressBar bar(out, true, "sweep");
    bar.Update(3, 7);
    bar.Update(7, 7);
    bar.Finish();
  }
  EXPECT_EQ(Count(out.str(), "7/7"), 1u) << out.str();
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(ProgressBar, FinishDrawsTheLastStateWhenItWasNotShown) {
  std::ostringstream out;
  ProgressBar bar(out, true, "job");
  bar.Update(1, 4);
  bar.Update(2, 4);  // within 100 ms of the first draw: not drawn
  bar.Finish();
  EXPECT_EQ(Count(out.str(), "2/4"), 1u) << out.str();
}

TEST(ProgressBar, PlainOutputEndsWithOneFinalLine) {
  std::ostringstream out;
  ProgressBar bar(out, false, "sweep");
  bar.Update(10, 10);
  bar.Finish();
  EXPECT_EQ(Count(out.str(), "10/10"), 1u) << out.str();
}

}  // namespace
}  // namespace swingplate::cli
