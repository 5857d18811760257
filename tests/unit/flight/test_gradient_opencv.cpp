// The gradient-convolution layer against OpenCV (host only: OpenCV never enters the flight).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "flight/terrain/gradient.hpp"
#include "map_fixture.hpp"

namespace rp::flight {

namespace {
// A random, fully known heightmap, and the same data as an OpenCV matrix (row = iy).
cv::Mat random_map(Heightmap& map, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<float> z(map.size() * map.size());
  for (float& v : z) v = static_cast<float>(rng() % 1000) * 1e-3f;
  map.recentre(0, 0);
  std::vector<Point3f> pts;
  for (int iy = 0; iy < map.size(); ++iy)
    for (int ix = 0; ix < map.size(); ++ix)
      pts.push_back({float(map.cell_x(ix)), float(map.cell_y(iy)), z[ix + iy * map.size()]});
  map.fold(pts.data(), static_cast<int>(pts.size()), Pose2{});
  cv::Mat m(map.size(), map.size(), CV_64F);
  for (int iy = 0; iy < map.size(); ++iy)
    for (int ix = 0; ix < map.size(); ++ix) m.at<double>(iy, ix) = map.height(ix, iy);
  return m;
}
}  // namespace

TEST(GradientLayer, SobelMatchesOpenCvNormalisedByEightR) {
  MapParams mp;
  mp.size_cells = 64;
  Heightmap map(mp);
  const cv::Mat a = random_map(map, 7);
  GradientLayer layer(GradientParams{}, RoverGeometry{}, mp);
  layer.compute_gsq(map);
  cv::Mat gx, gy;
  cv::Sobel(a, gx, CV_64F, 1, 0, 3);  // x = columns = ix
  cv::Sobel(a, gy, CV_64F, 0, 1, 3);  // y = rows = iy
  const double norm = 1.0 / (8.0 * mp.cell_m);
  int checked = 0;
  for (int iy = 1; iy < mp.size_cells - 1; ++iy)
    for (int ix = 1; ix < mp.size_cells - 1; ++ix) {
      const int k = ix + iy * mp.size_cells;
      const double ex = gx.at<double>(iy, ix) * norm, ey = gy.at<double>(iy, ix) * norm;
      ASSERT_NEAR(layer.gx()[k], ex, 1e-5 * (1 + std::fabs(ex)));
      ASSERT_NEAR(layer.gy()[k], ey, 1e-5 * (1 + std::fabs(ey)));
      ASSERT_NEAR(layer.gsq()[k], ex * ex + ey * ey, 1e-4 * (1 + ex * ex + ey * ey));
      ++checked;
    }
  EXPECT_EQ(checked, 62 * 62);
}

TEST(GradientLayer, AnnulusConvolutionMatchesFilter2D) {
  MapParams mp;
  mp.size_cells = 96;
  Heightmap map(mp);
  random_map(map, 11);
  GradientParams gp;
  gp.cost_factor = 3.5;
  GradientLayer layer(gp, RoverGeometry{}, mp);
  layer.compute_gsq(map);
  const int n = mp.size_cells, kr = layer.kernel_radius_cells(), kw = 2 * kr + 1;
  cv::Mat gsq(n, n, CV_64F);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      // The 1-cell border has no Sobel value (NaN). filter2D convolves large kernels through the
      // DFT, which would smear a NaN everywhere; the compared cells never reach the border anyway.
      const float v = layer.gsq()[ix + iy * n];
      gsq.at<double>(iy, ix) = std::isnan(v) ? 0.0 : v;
    }
  const auto dense = layer.dense_kernel();
  cv::Mat kernel(kw, kw, CV_64F);
  double sum = 0;
  for (int i = 0; i < kw * kw; ++i) {
    kernel.at<double>(i / kw, i % kw) = dense[i];
    sum += dense[i];
  }
  EXPECT_EQ(sum, layer.kernel_count());
  cv::Mat conv;
  cv::filter2D(gsq, conv, CV_64F, kernel * (gp.cost_factor / sum));
  // Compare where the whole kernel covers defined G_sq cells (inside the 1-cell Sobel border).
  int checked = 0;
  for (int iy = kr + 1; iy < n - kr - 1; ++iy)
    for (int ix = kr + 1; ix < n - kr - 1; ++ix) {
      const double want = conv.at<double>(iy, ix);
      ASSERT_NEAR(layer.cost_at_cell(ix, iy), want, 1e-4 * (1 + std::fabs(want)));
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}

TEST(GradientLayer, AnnulusComesFromTheWheelGeometry) {
  const Annulus a = rover_annulus(RoverGeometry{});
  // Outer: front wheel's outer corner (1.185 + 0.2625, 1.0625 + 0.165). Inner: the middle
  // wheel's inner face (0, 1.1845 - 0.165).
  EXPECT_NEAR(a.outer_m, std::hypot(1.4475, 1.2275), 1e-12);
  EXPECT_NEAR(a.inner_m, 1.0195, 1e-12);
}

}  // namespace rp::flight
