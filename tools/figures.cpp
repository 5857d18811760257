#include "tools/figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "ground/ops/figure_axes.hpp"
#include "tools/dataset.hpp"

namespace rp::tools {

namespace {

constexpr int kScale = 4;  // output pixels per heightmap cell

// Colour-maps a row-major float grid (rows = +y) over [lo, hi], NaN shown grey and infinities
// black; +y points up in the image.
cv::Mat colour_grid_in(const float* v, int n, int scale, int colormap, float lo, float hi) {
  cv::Mat u8(n, n, CV_8U);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const float x = v[ix + iy * n];
      u8.at<std::uint8_t>(n - 1 - iy, ix) =
          std::isfinite(x)
              ? static_cast<std::uint8_t>(255.0f * std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f))
              : 0;
    }
  cv::Mat rgb;
  cv::applyColorMap(u8, rgb, colormap);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const float x = v[ix + iy * n];
      if (std::isnan(x))
        rgb.at<cv::Vec3b>(n - 1 - iy, ix) = {90, 90, 90};
      else if (std::isinf(x))
        rgb.at<cv::Vec3b>(n - 1 - iy, ix) = {0, 0, 0};
    }
  cv::Mat big;
  cv::resize(rgb, big, cv::Size(n * scale, n * scale), 0, 0, cv::INTER_NEAREST);
  return big;
}

// The same over the grid's finite range, which lo/hi (optional) receive.
cv::Mat colour_grid(const float* v, int n, int scale, int colormap, float* lo_out = nullptr,
                    float* hi_out = nullptr) {
  float lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n * n; ++i) {
    if (std::isfinite(v[i])) {
      lo = std::fmin(lo, v[i]);
      hi = std::fmax(hi, v[i]);
    }
  }
  if (!(hi > lo)) hi = lo + 1.0f;
  if (lo_out) *lo_out = lo;
  if (hi_out) *hi_out = hi;
  return colour_grid_in(v, n, scale, colormap, lo, hi);
}

std::string save(const std::string& dir, const char* name, const cv::Mat& img) {
  const std::string path = dir + "/" + name;
  try {
    if (!cv::imwrite(path, img)) return "cannot write " + path;
  } catch (const cv::Exception& e) {
    return "cannot write " + path + ": " + e.what();
  }
  return "";
}

// The costmap resampled onto the heightmap's extent, so both figures share one frame. Cells not
// yet imaged are NaN (drawn grey): their finite planning cost would otherwise look like the
// cheapest ground.
std::vector<float> costmap_on_heightmap(const flight::Planner& p) {
  const flight::Heightmap& hm = p.heightmap();
  const flight::Costmap& cm = p.costmap();
  const int n = hm.size();
  std::vector<float> out(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const double x = hm.cell_x(ix), y = hm.cell_y(iy);
      const int cx = cm.index_x(x), cy = cm.index_y(y);
      const bool known = cm.inside(cx, cy) && cm.at(cx, cy).state != flight::CellState::kUnknown;
      out[ix + iy * n] = known ? cm.cost_at(x, y) : NAN;
    }
  return out;
}

// The colour scale of a cv::applyColorMap map, sampled for a colour bar.
std::vector<cv::Scalar> colormap_stops(int colormap) {
  cv::Mat ramp(1, 256, CV_8U), rgb;
  for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
  cv::applyColorMap(ramp, rgb, colormap);
  std::vector<cv::Scalar> stops;
  for (int i = 0; i < 256; i += 15) {
    const cv::Vec3b c = rgb.at<cv::Vec3b>(0, i);
    stops.emplace_back(c[0], c[1], c[2]);
  }
  return stops;
}

// A grid figure framed with axes in metres (the heightmap's extent), a title and a colour bar.
cv::Mat framed_grid(const flight::Planner& p, const cv::Mat& img, float lo, float hi, int colormap,
                    const std::string& title, const std::string& unit,
                    std::vector<ground::LegendEntry> swatches) {
  const flight::Heightmap& hm = p.heightmap();
  const double x0 = hm.min_x(), y0 = hm.min_y(), side = hm.size() * hm.cell_m();
  ground::ColourBar bar;
  bar.label = unit;
  bar.lo = lo;
  bar.hi = hi;
  bar.stops = colormap_stops(colormap);
  bar.swatches = std::move(swatches);
  return ground::framed(img, title, {x0, x0 + side, "x [m]"}, {y0, y0 + side, "y [m]"}, {}, &bar);
}

void draw_path(cv::Mat& img, const flight::Planner& p, const flight::Pose2& start,
               const flight::PathId& id, const cv::Scalar& colour, int thickness) {
  const flight::Heightmap& hm = p.heightmap();
  const int n = hm.size();
  auto pixel = [&](double x, double y) {
    const double fx = (x - hm.min_x()) / hm.cell_m(), fy = (y - hm.min_y()) / hm.cell_m();
    return cv::Point(static_cast<int>(fx * kScale), static_cast<int>((n - fy) * kScale));
  };
  flight::Pose2 poses[256];
  const int k = p.path_poses(id, start, poses, 256);
  cv::Point prev = pixel(start.x, start.y);
  for (int i = 0; i < k; ++i) {
    const cv::Point q = pixel(poses[i].x, poses[i].y);
    cv::line(img, prev, q, colour, thickness, cv::LINE_AA);
    prev = q;
  }
}

void draw_paths(cv::Mat& img, const flight::Planner& p, const flight::Pose2& start,
                const flight::Goal& g, const flight::CycleResult& result, int top) {
  const int count = std::min(top, p.ranking().count());
  for (int r = count - 1; r >= 0; --r)
    draw_path(img, p, start, p.ranking().path(p.ranking().at(r).index), cv::Scalar(255, 200, 0), 1);
  if (result.selected_rank >= 0)
    draw_path(img, p, start, result.path, cv::Scalar(255, 255, 255), 2);
  const flight::Heightmap& hm = p.heightmap();
  const double fx = (start.x - hm.min_x()) / hm.cell_m(), fy = (start.y - hm.min_y()) / hm.cell_m();
  cv::circle(img, cv::Point(int(fx * kScale), int((hm.size() - fy) * kScale)), 5,
             cv::Scalar(0, 0, 255), -1);
  const double gx = (g.x - hm.min_x()) / hm.cell_m(), gy = (g.y - hm.min_y()) / hm.cell_m();
  ground::draw_goal(img, {gx * kScale, (hm.size() - gy) * kScale},
                    g.tolerance_m / hm.cell_m() * kScale, g.x, g.y, cv::Scalar(255, 255, 255));
}

// Images joined side by side (top-aligned, padded white to the tallest) or, with `rows`, stacked
// (left-aligned, padded white to the widest).
cv::Mat joined(const std::vector<cv::Mat>& images, bool rows) {
  int extent = 0;
  for (const auto& m : images) extent = std::max(extent, rows ? m.cols : m.rows);
  std::vector<cv::Mat> padded;
  for (const auto& m : images) {
    cv::Mat p;
    cv::copyMakeBorder(m, p, 0, rows ? 0 : extent - m.rows, 0, rows ? extent - m.cols : 0,
                       cv::BORDER_CONSTANT, cv::Scalar::all(255));
    padded.push_back(p);
  }
  cv::Mat out;
  if (rows)
    cv::vconcat(padded, out);
  else
    cv::hconcat(padded, out);
  return out;
}

// The 8 heading channels of the learned layer beside ACE's own verdict at the same label cells
// and headings on this cycle's map (the dataset's labeller, so the figure shows the network
// against what it was trained to predict). Unknown-terrain verdicts are masked grey in both rows,
// and so is what lies outside the network's window of a larger map.
cv::Mat learned_channels(const flight::Planner& p) {
  DatasetSample truth;
  label_cycle(p, truth);
  const flight::LearnedLayer& l = p.learned();
  const int g = l.grid();
  const auto unknown = static_cast<std::uint8_t>(flight::AceVerdict::kUnknownTerrain);
  const flight::Heightmap& hm = p.heightmap();
  const double x0 = hm.min_x(), y0 = hm.min_y(), side = hm.size() * hm.cell_m();
  ground::ColourBar net_bar;
  net_bar.label = "P(infeasible)";
  net_bar.stops = colormap_stops(cv::COLORMAP_INFERNO);
  net_bar.swatches = {{"unknown terrain (masked)", cv::Scalar(90, 90, 90)}};
  ground::ColourBar ace_bar = net_bar;
  ace_bar.label = "1 infeasible, 0 safe";
  // The labeller covers the whole map; the network its central window (label cell offset w).
  const int m = hm.size() / 2, w = p.learned().window_first_cell() / 2;
  const std::size_t plane = static_cast<std::size_t>(g) * g, map_plane = std::size_t(m) * m;
  std::vector<cv::Mat> ace_row, net_row;
  std::vector<float> ace(map_plane), net(map_plane);
  for (int k = 0; k < flight::kLearnedHeadings; ++k) {
    for (int jy = 0; jy < m; ++jy)
      for (int jx = 0; jx < m; ++jx) {
        const std::size_t i = std::size_t(jy) * m + jx;
        const std::uint8_t v = truth.verdicts[k * map_plane + i];
        const int nx = jx - w, ny = jy - w;
        const bool in_window = nx >= 0 && ny >= 0 && nx < g && ny < g;
        ace[i] = v == unknown ? NAN : (v == 0 ? 0.0f : 1.0f);
        net[i] = v == unknown || !in_window ? NAN : l.probabilities()[k * plane + ny * g + nx];
      }
    const std::string heading = std::to_string(45 * k) + " deg";
    const bool last = k + 1 == flight::kLearnedHeadings;
    ace_row.push_back(ground::framed(colour_grid_in(ace.data(), m, 3, cv::COLORMAP_INFERNO, 0, 1),
                                     "ACE, heading " + heading, {x0, x0 + side, "x [m]"},
                                     {y0, y0 + side, "y [m]"}, {}, last ? &ace_bar : nullptr));
    net_row.push_back(ground::framed(colour_grid_in(net.data(), m, 3, cv::COLORMAP_INFERNO, 0, 1),
                                     "network, heading " + heading, {x0, x0 + side, "x [m]"},
                                     {y0, y0 + side, "y [m]"}, {}, last ? &net_bar : nullptr));
  }
  return joined({joined(ace_row, false), joined(net_row, false)}, true);
}

}  // namespace

std::string write_plan_figures(const std::string& dir, const flight::Planner& p,
                               const flight::Pose2& start, const flight::Goal& goal,
                               const flight::CycleResult& result, int top_paths) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create " + dir + ": " + ec.message();
  const flight::Heightmap& hm = p.heightmap();
  const int n = hm.size();

  // The gradient layer is computed here even when the cycle ran without it: the figure shows
  // what the heuristic would see.
  flight::GradientParams gp = p.params().gradient;
  flight::GradientLayer layer(gp, p.params().rover, p.params().map);
  layer.compute_gsq(hm);
  std::vector<float> gc(static_cast<std::size_t>(n) * n);
  layer.compute_cost_map(gc.data());

  const int kr = layer.kernel_radius_cells(), kw = 2 * kr + 1;
  std::vector<float> kernel(static_cast<std::size_t>(kw) * kw);
  const auto dense = layer.dense_kernel();
  for (std::size_t i = 0; i < dense.size(); ++i) kernel[i] = dense[i];

  std::string err;
  auto out = [&](const char* name, const cv::Mat& img) {
    if (err.empty()) err = save(dir, name, img);
  };
  const ground::LegendEntry unmapped{"no data", cv::Scalar(90, 90, 90)};
  float lo = 0, hi = 1;
  cv::Mat img = colour_grid(hm.data(), n, kScale, cv::COLORMAP_VIRIDIS, &lo, &hi);
  out("heightmap.png",
      framed_grid(p, img, lo, hi, cv::COLORMAP_VIRIDIS, "heightmap: mean height per 0.1 m cell",
                  "height [m]", {unmapped}));
  img = colour_grid(layer.gsq().data(), n, kScale, cv::COLORMAP_INFERNO, &lo, &hi);
  out("gradient_map.png", framed_grid(p, img, lo, hi, cv::COLORMAP_INFERNO,
                                      "squared height gradient (Sobel)", "|grad z|^2", {unmapped}));
  {
    // The kernel in metres about the rover's centre, on the heightmap's cells.
    float klo = 0, khi = 1;
    const cv::Mat k = colour_grid(kernel.data(), kw, 16, cv::COLORMAP_BONE, &klo, &khi);
    const double half = (kr + 0.5) * hm.cell_m();
    ground::ColourBar bar;
    bar.label = "weight";
    bar.lo = klo;
    bar.hi = khi;
    bar.stops = colormap_stops(cv::COLORMAP_BONE);
    out("rover_kernel.png",
        ground::framed(k, "rover kernel (gradient convolution)", {-half, half, "x [m]"},
                       {-half, half, "y [m]"}, {}, &bar));
  }
  img = colour_grid(gc.data(), n, kScale, cv::COLORMAP_INFERNO, &lo, &hi);
  out("gradient_costmap.png",
      framed_grid(p, img, lo, hi, cv::COLORMAP_INFERNO, "gradient-convolution cost layer",
                  "cost [s/m]", {unmapped}));
  cv::Mat cost =
      colour_grid(costmap_on_heightmap(p).data(), n, kScale, cv::COLORMAP_TURBO, &lo, &hi);
  draw_paths(cost, p, start, goal, result, top_paths);
  out("costmap_paths.png",
      framed_grid(
          p, cost, lo, hi, cv::COLORMAP_TURBO,
          "costmap, the top ranked paths (cyan), the selected one and the goal (white)",
          "cost [s/m]",
          {{"not imaged (unknown)", cv::Scalar(90, 90, 90)},
           {"lethal", cv::Scalar(0, 0, 0)},
           {"rover", cv::Scalar(0, 0, 255), ground::LegendEntry::Mark::kCircle},
           {"goal and tolerance", cv::Scalar(255, 255, 255), ground::LegendEntry::Mark::kCircle}}));
  if (p.params().learned.enabled && p.learned().loaded()) {
    // The learned layer as ranking saw it: P(ACE infeasible), mean of the 8 headings, on the
    // heightmap's cells (each 0.2 m label cell covers 2 x 2), grey where the cell is unmapped.
    const flight::LearnedLayer& l = p.learned();
    const int g = l.grid(), first = l.window_first_cell();
    std::vector<float> mean(static_cast<std::size_t>(n) * n, NAN);
    for (int iy = first; iy < first + 2 * g; ++iy)
      for (int ix = first; ix < first + 2 * g; ++ix) {
        double sum = 0;
        const int jx = (ix - first) / 2, jy = (iy - first) / 2;
        for (int k = 0; k < flight::kLearnedHeadings; ++k)
          sum += l.probabilities()[(k * g + jy) * g + jx];
        if (hm.known(ix, iy))
          mean[ix + iy * n] = static_cast<float>(sum / flight::kLearnedHeadings);
      }
    img = colour_grid_in(mean.data(), n, kScale, cv::COLORMAP_INFERNO, 0, 1);
    draw_paths(img, p, start, goal, result, top_paths);
    out("learned_map.png",
        framed_grid(p, img, 0, 1, cv::COLORMAP_INFERNO,
                    "learned heuristic: P(ACE infeasible), mean of 8 headings, top paths",
                    "probability", {unmapped}));
    out("learned_channels.png", learned_channels(p));
  }
  return err;
}

}  // namespace rp::tools
