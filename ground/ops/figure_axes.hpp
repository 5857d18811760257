#pragma once
// Axes, ticks, titles, legends and colour bars around OpenCV-drawn plots, so that every figure a
// run or a planning cycle writes reads in metres or seconds (issue 13). Plain OpenCV drawing: no
// plotting framework in the loop.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rp::ground {

struct Axis {
  double lo = 0, hi = 1;  // data values at the plot's left/bottom and right/top edges
  std::string label;      // with its unit, e.g. "x [m]"
};

struct LegendEntry {
  std::string text;
  cv::Scalar bgr;
  enum class Mark { kLine, kCircle, kBox } mark = Mark::kBox;
};

// A colour bar: `stops` colours from lo to hi, then named swatches (e.g. "lethal").
struct ColourBar {
  std::string label;  // e.g. "cost [s/m]"
  double lo = 0, hi = 1;
  std::vector<cv::Scalar> stops;      // at least two, from lo to hi
  std::vector<LegendEntry> swatches;  // drawn below the bar
};

// `plot` framed: title above, x axis below, y axis on the left, ticks at 1-2-5 steps, and on the
// right an optional colour bar and legend. The plot's pixels are kept as they are.
cv::Mat framed(const cv::Mat& plot, const std::string& title, const Axis& x, const Axis& y,
               const std::vector<LegendEntry>& legend = {}, const ColourBar* bar = nullptr);

// A goal at pixel `at` of `plot` (fractional pixels, y down): its tolerance circle
// (`radius_px`) where it lies inside the plot; where it does not, an arrow at the border pointing
// towards it, labelled "goal (x, y) m" from the world coordinates given.
void draw_goal(cv::Mat& plot, cv::Point2d at, double radius_px, double x_m, double y_m,
               const cv::Scalar& bgr);

// Tick values between lo and hi at a 1, 2 or 5 x 10^k step giving about `target` ticks.
std::vector<double> ticks(double lo, double hi, int target = 6);

}  // namespace rp::ground
