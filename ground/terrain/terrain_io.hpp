#pragma once
// Height grids on disk (32-bit float TIFF + JSON sidecar), hillshade images, and measured terrain
// statistics. File layout and axes: docs/terrain.md.
#include <cmath>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "ground/terrain/height_grid.hpp"

namespace rp::ground {

// A file that cannot be read or written, or whose content is unusable; what() names the file.
class TerrainIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a DEM lies and how big its cells are. NaN / <= 0 means "take it from the sidecar".
struct DemOptions {
  double res_m = 0.0;    // cell size [m]; > 0 overrides the sidecar
  double x_min_m = NAN;  // x of column 0's centre [m]; sidecar, else 0
  double y_min_m = NAN;  // y of the bottom row's centre [m]; sidecar, else 0
};

// Loads a single-channel 32-bit float TIFF (row 0 = largest y, column 0 = smallest x, heights in
// metres). Resolution and origin come from `options`, else from the sidecar PATH-without-extension
// + ".json", else from "terrain.json" in the same folder; no resolution anywhere is an error.
HeightGrid load_dem(const std::string& path, const DemOptions& options = {});

// The grid as a CV_32FC1 image in map orientation (row 0 = largest y), and back.
cv::Mat to_image(const HeightGrid& grid);
HeightGrid from_image(const cv::Mat& image, double x_min_m, double y_min_m, double res_m);

// Writes the heights TIFF and its sidecar (`json_path`, keys documented in docs/terrain.md);
// `spec` is recorded for provenance (may be empty).
void save_heights(const HeightGrid& grid, const std::string& tiff_path,
                  const std::string& json_path, const std::string& spec);

// Shaded relief, CV_8UC1, map orientation; sun from azimuth (deg, counter-clockwise from +x) and
// elevation above the horizon. Exaggeration multiplies heights (1 = true relief).
struct HillshadeParams {
  double sun_azimuth_deg = 135.0;  // from the upper left of the image, as cartographers do
  double sun_elevation_deg = 45.0;
  double exaggeration = 1.0;
};
cv::Mat hillshade(const HeightGrid& grid, const HillshadeParams& params = {});
void save_png(const cv::Mat& image, const std::string& path);  // throws TerrainIoError

// Least-squares plane z = a + b x + c y over every cell.
struct PlaneFit {
  double slope_deg = 0;
  double aspect_deg = 0;  // uphill direction, counter-clockwise from +x
  double residual_rms_m = 0;
};
PlaneFit fit_plane(const HeightGrid& grid);

}  // namespace rp::ground
