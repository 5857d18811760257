#include "tools/figures.hpp"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace rp::tools {

namespace {

constexpr int kScale = 4;  // output pixels per heightmap cell

// Colour-maps a row-major float grid (rows = +y) with NaN shown grey; +y points up in the image.
cv::Mat colour_grid(const float* v, int n, int scale, int colormap) {
  cv::Mat f(n, n, CV_32F);
  float lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < n * n; ++i) {
    if (std::isfinite(v[i])) {
      lo = std::fmin(lo, v[i]);
      hi = std::fmax(hi, v[i]);
    }
  }
  if (!(hi > lo)) hi = lo + 1.0f;
  cv::Mat u8(n, n, CV_8U);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const float x = v[ix + iy * n];
      u8.at<std::uint8_t>(n - 1 - iy, ix) =
          std::isfinite(x) ? static_cast<std::uint8_t>(255.0f * (x - lo) / (hi - lo)) : 0;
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

std::string save(const std::string& dir, const char* name, const cv::Mat& img) {
  const std::string path = dir + "/" + name;
  try {
    if (!cv::imwrite(path, img)) return "cannot write " + path;
  } catch (const cv::Exception& e) {
    return "cannot write " + path + ": " + e.what();
  }
  return "";
}

// The costmap resampled onto the heightmap's extent, so both figures share one frame.
std::vector<float> costmap_on_heightmap(const flight::Planner& p) {
  const flight::Heightmap& hm = p.heightmap();
  const int n = hm.size();
  std::vector<float> out(static_cast<std::size_t>(n) * n);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      out[ix + iy * n] = p.costmap().cost_at(hm.cell_x(ix), hm.cell_y(iy));
  return out;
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
                const flight::CycleResult& result, int top) {
  const int count = std::min(top, p.ranking().count());
  for (int r = count - 1; r >= 0; --r)
    draw_path(img, p, start, p.ranking().path(p.ranking().at(r).index), cv::Scalar(255, 200, 0), 1);
  if (result.selected_rank >= 0)
    draw_path(img, p, start, result.path, cv::Scalar(255, 255, 255), 2);
  const flight::Heightmap& hm = p.heightmap();
  const double fx = (start.x - hm.min_x()) / hm.cell_m(), fy = (start.y - hm.min_y()) / hm.cell_m();
  cv::circle(img, cv::Point(int(fx * kScale), int((hm.size() - fy) * kScale)), 5,
             cv::Scalar(0, 0, 255), -1);
}

}  // namespace

std::string write_plan_figures(const std::string& dir, const flight::Planner& p,
                               const flight::Pose2& start, const flight::CycleResult& result,
                               int top_paths) {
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
  out("heightmap.png", colour_grid(hm.data(), n, kScale, cv::COLORMAP_VIRIDIS));
  out("gradient_map.png", colour_grid(layer.gsq().data(), n, kScale, cv::COLORMAP_INFERNO));
  out("rover_kernel.png", colour_grid(kernel.data(), kw, 8, cv::COLORMAP_BONE));
  out("gradient_costmap.png", colour_grid(gc.data(), n, kScale, cv::COLORMAP_INFERNO));
  cv::Mat cost = colour_grid(costmap_on_heightmap(p).data(), n, kScale, cv::COLORMAP_TURBO);
  draw_paths(cost, p, start, result, top_paths);
  out("costmap_paths.png", cost);
  return err;
}

}  // namespace rp::tools
