// Axis ticks of the OpenCV figures (ground/ops/figure_axes.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "ground/ops/figure_axes.hpp"

namespace {

TEST(FigureAxes, TicksFallOnOneTwoFiveSteps) {
  const auto t = rp::ground::ticks(-8.0, 8.0, 4);
  // (8 - -8) / 4 = 4 per tick asked: the next 1-2-5 step up is 5, so -5, 0, 5.
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[0], -5.0);
  EXPECT_DOUBLE_EQ(t[2], 5.0);
}

TEST(FigureAxes, ARangeInsideOneStepStillGetsTwoTicks) {
  // A probability map's finite range: at step 0.5 only 0.5 falls inside, and a single tick's
  // label could not show its decimals (it printed "0").
  const auto t = rp::ground::ticks(0.003, 0.994, 4);
  ASSERT_GE(t.size(), 2u);
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_NEAR(t.front(), 0.2, 1e-12);
}

TEST(FigureAxes, NoTicksForAnEmptyOrInvalidRange) {
  EXPECT_TRUE(rp::ground::ticks(1.0, 1.0).empty());
  EXPECT_TRUE(rp::ground::ticks(0.0, NAN).empty());
}

}  // namespace
