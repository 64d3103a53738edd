// The reproduction report's text table prints every text whole: a condition
// or quantity wider than its column widens the row instead of being cut
// (issue 11.8: the table cut the condition column without a marker).
#include "paper/reproduction_report.h"

#include <gtest/gtest.h>

#include <string>

namespace swingplate::paper {
namespace {

TEST(ReproductionReportText, LongTextsArePrintedWhole) {
  Reproduction r;
  FigureRow row;
  row.item = "4";
  row.quantity = "Delta phi1 at the stiffest point of curve 2 (Dl = +0.1 mm)";
  row.condition = "c = 6.5e8, Dl = +0.1 mm, Db = 0, D = 0.100, phi1(0) = -30 deg, RK4 h = 1 ms";
  row.paper = 1.0;
  row.tolerance = 0.1;
  r.rows.push_back(row);
  const std::string text = ToText(r);
  EXPECT_NE(text.find(row.quantity), std::string::npos) << text;
  EXPECT_NE(text.find(row.condition), std::string::npos) << text;
  // A short row keeps the fixed layout: the condition starts at column 52.
  row.quantity = "tau";
  row.condition = "c = 5e8";
  r.rows = {row};
  const std::string short_text = ToText(r);
  const size_t line = short_text.find('\n') + 1;
  EXPECT_EQ(short_text.substr(line + 52, 7), "c = 5e8") << short_text;
}

}  // namespace
}  // namespace swingplate::paper
