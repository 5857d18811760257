#include "ground/ops/figure_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace rp::ground {

namespace {

constexpr int kLeft = 70, kBottom = 50, kTop = 36, kGap = 16;
constexpr double kFont = 0.45;
const cv::Scalar kInk(30, 30, 30);

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = kFont) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, 1, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = kFont) {
  int base = 0;
  return cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base).width;
}

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

double step_of(const std::vector<double>& t) {
  return t.size() > 1 ? t[1] - t[0] : 1.0;
}

// The right-hand panel: legend entries, then the colour bar with its ticks and swatches.
int panel_width(const std::vector<LegendEntry>& legend, const ColourBar* bar) {
  int w = 0;
  for (const auto& e : legend) w = std::max(w, 34 + text_width(e.text));
  if (bar) {
    w = std::max(w, 34 + text_width(bar->label));
    for (const auto& s : bar->swatches) w = std::max(w, 34 + text_width(s.text));
    w = std::max(w, 70);
  }
  return w ? w + 2 * kGap : kGap;
}

void draw_mark(cv::Mat& img, const LegendEntry& e, cv::Point at) {
  // A light mark (white, yellow) would vanish on the white page: give it a grey backdrop.
  if (e.bgr[0] + e.bgr[1] + e.bgr[2] > 450)
    cv::rectangle(img, at + cv::Point(-2, -13), at + cv::Point(24, 5), cv::Scalar(120, 120, 120),
                  cv::FILLED);
  if (e.mark == LegendEntry::Mark::kLine)
    cv::line(img, at + cv::Point(0, -4), at + cv::Point(22, -4), e.bgr, 2, cv::LINE_AA);
  else if (e.mark == LegendEntry::Mark::kCircle)
    cv::circle(img, at + cv::Point(11, -4), 6, e.bgr, 2, cv::LINE_AA);
  else
    cv::rectangle(img, at + cv::Point(4, -11), at + cv::Point(18, 3), e.bgr, cv::FILLED);
}

void draw_panel(cv::Mat& img, int x, int top, int height, const std::vector<LegendEntry>& legend,
                const ColourBar* bar) {
  int y = top + 14;
  for (const auto& e : legend) {
    draw_mark(img, e, {x, y});
    text(img, e.text, {x + 30, y});
    y += 20;
  }
  if (!bar) return;
  y += 10;
  text(img, bar->label, {x, y});
  y += 8;
  const int bar_h =
      std::max(60, std::min(200, height - (y - top) - 24 * int(bar->swatches.size()) - 10));
  const int n = static_cast<int>(bar->stops.size());
  for (int i = 0; i < bar_h; ++i) {  // top = hi
    const double f = 1.0 - double(i) / (bar_h - 1), k = f * (n - 1);
    const int a = std::min(n - 2, static_cast<int>(k));
    const double w = k - a;
    const cv::Scalar c = bar->stops[a] * (1 - w) + bar->stops[a + 1] * w;
    cv::line(img, {x, y + i}, {x + 20, y + i}, c);
  }
  cv::rectangle(img, {x, y}, {x + 20, y + bar_h - 1}, kInk);
  const auto t = ticks(bar->lo, bar->hi, 4);
  for (double v : t) {
    const int py =
        y + static_cast<int>(std::lround((bar->hi - v) / (bar->hi - bar->lo) * (bar_h - 1)));
    cv::line(img, {x + 20, py}, {x + 25, py}, kInk);
    text(img, tick_text(v, step_of(t)), {x + 28, py + 5});
  }
  y += bar_h + 20;
  for (const auto& s : bar->swatches) {
    draw_mark(img, s, {x - 4, y});
    text(img, s.text, {x + 26, y});
    y += 20;
  }
}

}  // namespace

std::vector<double> ticks(double lo, double hi, int target) {
  std::vector<double> out;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double raw = (hi - lo) / std::max(1, target),
               mag = std::pow(10.0, std::floor(std::log10(raw)));
  // The smallest 1-2-5 step not below `raw`, made finer while fewer than two ticks fall inside
  // (a range such as 0.01-0.99 holds only 0.5 at step 0.5, and one tick cannot say its step).
  const double steps[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};
  int i = 3;
  while (i < 6 && steps[i] * mag < raw) ++i;
  for (; i >= 0; --i) {
    const double step = steps[i] * mag;
    out.clear();
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
      out.push_back(v);
    if (out.size() >= 2) break;
  }
  return out;
}

cv::Mat framed(const cv::Mat& plot, const std::string& title, const Axis& x, const Axis& y,
               const std::vector<LegendEntry>& legend, const ColourBar* bar) {
  const int right = panel_width(legend, bar);
  const int w = kLeft + plot.cols + right, h = kTop + plot.rows + kBottom;
  // Tall enough for the panel: legend lines, then the bar (at least 60 px) and its swatches.
  const int panel_h = 30 + 20 * static_cast<int>(legend.size()) +
                      (bar ? 120 + 20 * static_cast<int>(bar->swatches.size()) : 0);
  cv::Mat img(std::max(h, kTop + panel_h), w, CV_8UC3, cv::Scalar(255, 255, 255));
  plot.copyTo(img(cv::Rect(kLeft, kTop, plot.cols, plot.rows)));
  cv::rectangle(img, {kLeft - 1, kTop - 1}, {kLeft + plot.cols, kTop + plot.rows}, kInk);
  text(img, title, {kLeft, kTop - 14}, 0.55);
  const int y_axis = kTop + plot.rows;
  const auto xt = ticks(x.lo, x.hi, std::max(2, plot.cols / 90));
  for (double v : xt) {
    const int px =
        kLeft + static_cast<int>(std::lround((v - x.lo) / (x.hi - x.lo) * (plot.cols - 1)));
    cv::line(img, {px, y_axis}, {px, y_axis + 5}, kInk);
    const std::string s = tick_text(v, step_of(xt));
    text(img, s, {px - text_width(s) / 2, y_axis + 20});
  }
  text(img, x.label, {kLeft + plot.cols / 2 - text_width(x.label) / 2, y_axis + 42});
  const auto yt = ticks(y.lo, y.hi, std::max(2, plot.rows / 60));
  for (double v : yt) {
    const int py =
        y_axis - 1 - static_cast<int>(std::lround((v - y.lo) / (y.hi - y.lo) * (plot.rows - 1)));
    cv::line(img, {kLeft - 6, py}, {kLeft - 1, py}, kInk);
    const std::string s = tick_text(v, step_of(yt));
    text(img, s, {kLeft - 9 - text_width(s), py + 5});
  }
  // The y label, written upright along the axis.
  cv::Mat label(22, text_width(y.label) + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  text(label, y.label, {2, 16});
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int ly = std::max(0, kTop + plot.rows / 2 - label.rows / 2);
  if (ly + label.rows <= img.rows) label.copyTo(img(cv::Rect(2, ly, label.cols, label.rows)));
  draw_panel(img, kLeft + plot.cols + kGap, kTop, plot.rows, legend, bar);
  return img;
}

void draw_goal(cv::Mat& plot, cv::Point2d at, double radius_px, double x_m, double y_m,
               const cv::Scalar& bgr) {
  if (at.x >= 0 && at.x < plot.cols && at.y >= 0 && at.y < plot.rows) {
    cv::circle(plot, at, std::max(3, static_cast<int>(radius_px)), bgr, 2, cv::LINE_AA);
    return;
  }
  const cv::Point2d centre(plot.cols / 2.0, plot.rows / 2.0);
  const cv::Point2d d = at - centre;
  const double k = std::min(std::fabs((plot.cols / 2.0 - 12) / (d.x ? d.x : 1e-9)),
                            std::fabs((plot.rows / 2.0 - 12) / (d.y ? d.y : 1e-9)));
  const cv::Point tip(centre + d * k), tail(centre + d * k * 0.85);
  cv::arrowedLine(plot, tail, tip, bgr, 2, cv::LINE_AA, 0, 0.3);
  char label[64];
  std::snprintf(label, sizeof label, "goal (%.0f, %.0f) m", x_m, y_m);
  cv::putText(plot, label, tail + cv::Point(tip.x > centre.x ? -120 : 6, 16),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, bgr, 1, cv::LINE_AA);
}

}  // namespace rp::ground
