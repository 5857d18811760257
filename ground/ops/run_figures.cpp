#include "ground/ops/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "ground/ops/figure_axes.hpp"
#include "ground/terrain/terrain_io.hpp"

namespace rp::ground {

namespace {

constexpr double kFullRed_s_per_m = 20.0;  // the colour scale's top

const cv::Scalar kPathBlue(255, 160, 0), kStartGreen(0, 200, 0), kEndYellow(0, 220, 255),
    kGoalWhite(255, 255, 255), kViolationRed(0, 0, 255);

// The goals the frame could not hold (off the terrain): an arrow at the border towards each.
void point_to_outside_goals(cv::Mat& plot, const RunRecord& r, const PathFrame& f) {
  const double sx = plot.cols / (f.x_max_m - f.x_min_m), sy = plot.rows / (f.y_max_m - f.y_min_m);
  for (const auto& w : r.overlay.waypoints) {
    const cv::Point2d at((w.x_m - f.x_min_m) * sx, (f.y_max_m - w.y_m) * sy);
    if (at.x >= 0 && at.x < plot.cols && at.y >= 0 && at.y < plot.rows) continue;
    draw_goal(plot, at, 0, w.x_m, w.y_m, kGoalWhite);
  }
}

ColourBar costmap_bar() {
  ColourBar bar;
  bar.label = "flight costmap [s/m]";
  bar.lo = 0;
  bar.hi = kFullRed_s_per_m;
  bar.stops = {
      cell_colour(1),
      cell_colour(static_cast<std::uint8_t>(1 + 0.5 * kFullRed_s_per_m / msg::kCellCostStep)),
      cell_colour(msg::kCellMaxKnown)};
  bar.swatches = {{"lethal", cell_colour(msg::kCellLethal)},
                  {"keep-out", cell_colour(msg::kCellKeepOut)},
                  {"not imaged: relief only", cv::Scalar(170, 170, 170)}};
  return bar;
}

void save_atomically(const cv::Mat& img, const std::string& path) {
  save_png(img, path + ".partial.png");
  std::filesystem::rename(path + ".partial.png", path);
}

}  // namespace

cv::Scalar cell_colour(std::uint8_t code) {
  if (code == msg::kCellKeepOut) return {255, 0, 255};
  if (code == msg::kCellLethal) return {0, 0, 128};
  const double f = std::min(1.0, (code - 1) * msg::kCellCostStep / kFullRed_s_per_m);
  return {0, 255 * (1 - f), 255 * f};
}

cv::Mat path_figure(const RunRecord& r) {
  DriveResult dr;  // the whole traverse (the dynamics restart at every stop)
  for (const auto& t : r.trajectory) {
    TrajectorySample s;
    s.t_s = t.t;
    s.pose = {t.x, t.y, t.h};
    dr.rows.push_back({s, {}});
  }
  dr.safety = r.safety;
  PathFrame f;
  cv::Mat plot = path_image(r.terrain, RoverGeometry{}, dr, &r.overlay, &f);
  point_to_outside_goals(plot, r, f);
  const ColourBar bar = costmap_bar();
  using Mark = LegendEntry::Mark;
  std::vector<LegendEntry> legend = {{"driven path (truth)", kPathBlue, Mark::kLine},
                                     {"start", kStartGreen, Mark::kCircle},
                                     {"end, rover footprint", kEndYellow, Mark::kCircle},
                                     {"goal and tolerance", kGoalWhite, Mark::kCircle}};
  if (!r.overlay.keep_out.empty()) legend.push_back({"keep-out zone", {255, 0, 255}, Mark::kLine});
  if (!r.overlay.keep_in.empty()) legend.push_back({"keep-in zone", {255, 255, 0}, Mark::kLine});
  if (!r.safety.violations.empty())
    legend.push_back({"safety violation", kViolationRed, Mark::kCircle});
  const std::string title = "path.png: " + (r.sc.name.empty() ? std::string("run") : r.sc.name) +
                            ", outcome " + r.outcome;
  return framed(plot, title, {f.x_min_m, f.x_max_m, "x [m]"}, {f.y_min_m, f.y_max_m, "y [m]"},
                legend, &bar);
}

cv::Mat planning_figure(const RunRecord& r) {
  const int n = std::max<int>(1, static_cast<int>(r.cycles.size()));
  const int w = std::clamp(n * 24, 480, 1100), h = 320;
  cv::Mat plot(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double top = 1.0;
  for (const auto& c : r.cycles) top = std::max({top, c.planning, c.budget});
  top *= 1.08;  // headroom above the tallest bar
  const double bw = double(w) / n;
  auto y = [&](double v) {
    return static_cast<int>(std::lround((h - 1) * (1 - std::max(0.0, v) / top)));
  };
  for (int i = 0; i < static_cast<int>(r.cycles.size()); ++i) {
    const auto& c = r.cycles[i];
    const int x0 = static_cast<int>(i * bw), x1 = static_cast<int>((i + 1) * bw) - 1;
    const cv::Scalar colour =
        c.stopped > 0 && c.counted ? cv::Scalar(40, 40, 220) : cv::Scalar(200, 140, 40);
    cv::rectangle(plot, cv::Point(x0 + 1, y(c.planning)),
                  cv::Point(std::max(x0 + 1, x1 - 1), h - 1), colour, cv::FILLED);
    if (c.counted)  // the first cycle of a segment has no budget: the rover stood anyway
      cv::line(plot, cv::Point(x0, y(c.budget)), cv::Point(x1, y(c.budget)), cv::Scalar(0, 0, 0),
               2);
  }
  using Mark = LegendEntry::Mark;
  const bool emulated = r.sc.flight == "emulated";
  const std::vector<LegendEntry> legend = {
      {"planning time", {200, 140, 40}, Mark::kBox},
      {"planning time, rover stopped", {40, 40, 220}, Mark::kBox},
      {"budget (maneuver time)", {0, 0, 0}, Mark::kLine}};
  return framed(plot,
                std::string("planning_time.png: planning time per cycle (") +
                    (emulated ? "emulated RAD750 clock" : "ACE-count model") +
                    ") against the budget",
                {0.5, n + 0.5, "cycle"}, {0, top, "seconds"}, legend);
}

void write_run_figures(RunRecord& r, const std::string& out_dir) {
  for (const auto& [at, code] : r.costmap_cells)
    r.overlay.cells.push_back({at.first * r.costmap_cell_m, at.second * r.costmap_cell_m,
                               r.costmap_cell_m, cell_colour(code)});
  if (!r.trajectory.empty()) save_atomically(path_figure(r), out_dir + "/path.png");
  save_atomically(planning_figure(r), out_dir + "/planning_time.png");
}

}  // namespace rp::ground
