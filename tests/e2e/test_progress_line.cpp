// The progress line's rate (app/progress_line.hpp): three significant figures at any rate,
// so that a slow run (a large --k: a few hundred points a second) does not show "0k points/s".
#include "../app/progress_line.hpp"

#include <gtest/gtest.h>

using sharplines::app::format_rate;

TEST(ProgressLine, RatesKeepThreeSignificantFiguresAtAnySize) {
  EXPECT_EQ(format_rate(0.5), "0.50 points/s");
  EXPECT_EQ(format_rate(7.25), "7.25 points/s");
  EXPECT_EQ(format_rate(42.0), "42.0 points/s");
  EXPECT_EQ(format_rate(950.0), "950 points/s");
  EXPECT_EQ(format_rate(1234.0), "1.23k points/s");
  EXPECT_EQ(format_rate(12345.0), "12.3k points/s");
  EXPECT_EQ(format_rate(812345.0), "812k points/s");
  EXPECT_EQ(format_rate(4.56e6), "4.56M points/s");
  EXPECT_EQ(format_rate(0.0), "0.00 points/s");
}
