// Height grids on disk, hillshade, and plane fits (docs/terrain.md, "Files").
#include "ground/terrain/terrain_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

namespace rp::ground {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double kPi = 3.14159265358979323846;
constexpr const char* kFormat = "roverpil-heights-v1";

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw TerrainIoError("terrain file '" + path + "': " + what);
}

// The sidecar of a TIFF: same stem + ".json", else terrain.json beside it; "" if neither exists.
std::string find_sidecar(const std::string& tiff_path) {
  fs::path own = fs::path(tiff_path).replace_extension(".json");
  if (fs::is_regular_file(own)) return own.string();
  fs::path shared = fs::path(tiff_path).parent_path() / "terrain.json";
  if (fs::is_regular_file(shared)) return shared.string();
  return "";
}

json read_sidecar(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be opened");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    fail(path, std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(path, "must hold a JSON object");
  static const std::set<std::string> known = {
      "format",  "heights_file", "units", "res_m", "x_min_m", "y_min_m", "x_max_m",
      "y_max_m", "nx",           "ny",    "row0",  "spec",    "class"};
  for (const auto& item : j.items()) {
    if (!known.count(item.key())) fail(path, "unknown key '" + item.key() + "'");
  }
  return j;
}

double sidecar_number(const json& j, const std::string& path, const char* key, double fallback) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) fail(path, std::string("key '") + key + "' must be a number");
  return j[key].get<double>();
}

void check_sidecar_shape(const json& j, const std::string& path, const cv::Mat& img) {
  if (j.contains("row0") && j["row0"] != "y_max") fail(path, "key 'row0' must be \"y_max\"");
  if (j.contains("nx") && j["nx"] != img.cols) fail(path, "nx does not match the TIFF's width");
  if (j.contains("ny") && j["ny"] != img.rows) fail(path, "ny does not match the TIFF's height");
}

cv::Mat read_float_tiff(const std::string& path) {
  if (!fs::exists(path)) fail(path, "does not exist");
  if (!fs::is_regular_file(path)) fail(path, "is not a regular file");
  cv::Mat img;
  try {  // OpenCV throws for headers it refuses (e.g. 100000 x 100000 pixels)
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    fail(path, "cannot be read as an image (OpenCV: " + e.err + ")");
  }
  if (img.empty()) fail(path, "cannot be read as an image");
  if (img.channels() != 1)
    fail(path, "has " + std::to_string(img.channels()) + " channels, expected 1");
  if (img.depth() != CV_32F) fail(path, "is not 32-bit float (convert the DEM to float32 metres)");
  const int bad = img.rows * img.cols - cv::countNonZero(img == img);  // NaN != NaN
  if (bad > 0) fail(path, std::to_string(bad) + " cells are NaN (no-data); fill them first");
  double lo = 0, hi = 0;
  cv::minMaxLoc(img, &lo, &hi);
  if (!std::isfinite(lo) || !std::isfinite(hi)) fail(path, "holds infinite heights");
  return img;
}

}  // namespace

cv::Mat to_image(const HeightGrid& g) {
  cv::Mat img(g.ny(), g.nx(), CV_32FC1);
  for (int iy = 0; iy < g.ny(); ++iy) {
    std::copy(g.data() + static_cast<std::size_t>(iy) * g.nx(),
              g.data() + static_cast<std::size_t>(iy + 1) * g.nx(),
              img.ptr<float>(g.ny() - 1 - iy));
  }
  return img;
}

HeightGrid from_image(const cv::Mat& img, double x_min_m, double y_min_m, double res_m) {
  HeightGrid g(x_min_m, y_min_m, res_m, img.cols, img.rows);
  for (int iy = 0; iy < g.ny(); ++iy) {
    const float* row = img.ptr<float>(g.ny() - 1 - iy);
    std::copy(row, row + g.nx(), g.data() + static_cast<std::size_t>(iy) * g.nx());
  }
  return g;
}

HeightGrid load_dem(const std::string& path, const DemOptions& o) {
  const cv::Mat img = read_float_tiff(path);
  const std::string side = find_sidecar(path);
  json j = json::object();
  if (!side.empty()) {
    j = read_sidecar(side);
    check_sidecar_shape(j, side, img);
  }
  const double res = o.res_m > 0 ? o.res_m : sidecar_number(j, side, "res_m", 0.0);
  if (!(res > 0) || !std::isfinite(res)) {
    fail(path, side.empty() ? "no resolution: give one, or write res_m in a sidecar " +
                                  fs::path(path).replace_extension(".json").string()
                            : "sidecar '" + side + "' has no positive res_m");
  }
  const double x0 = std::isnan(o.x_min_m) ? sidecar_number(j, side, "x_min_m", 0.0) : o.x_min_m;
  const double y0 = std::isnan(o.y_min_m) ? sidecar_number(j, side, "y_min_m", 0.0) : o.y_min_m;
  if (img.cols < 2 || img.rows < 2) fail(path, "needs at least 2 x 2 cells");
  return from_image(img, x0, y0, res);
}

void save_heights(const HeightGrid& g, const std::string& tiff_path, const std::string& json_path,
                  const std::string& spec) {
  if (!cv::imwrite(tiff_path, to_image(g))) fail(tiff_path, "cannot be written");
  json j = {{"format", kFormat},      {"heights_file", fs::path(tiff_path).filename().string()},
            {"units", "m"},           {"res_m", g.res_m()},
            {"x_min_m", g.x0_m()},    {"y_min_m", g.y0_m()},
            {"x_max_m", g.x_max_m()}, {"y_max_m", g.y_max_m()},
            {"nx", g.nx()},           {"ny", g.ny()},
            {"row0", "y_max"}};
  if (!spec.empty()) j["spec"] = spec;
  std::ofstream out(json_path);
  out << j.dump(2) << "\n";
  if (!out) fail(json_path, "cannot be written");
}

cv::Mat hillshade(const HeightGrid& g, const HillshadeParams& p) {
  const double az = p.sun_azimuth_deg * kPi / 180.0, el = p.sun_elevation_deg * kPi / 180.0;
  const double lx = std::cos(el) * std::cos(az), ly = std::cos(el) * std::sin(az),
               lz = std::sin(el);
  const double k = p.exaggeration / g.res_m();
  cv::Mat img(g.ny(), g.nx(), CV_8UC1);
  for (int iy = 0; iy < g.ny(); ++iy) {
    const int ya = std::max(iy - 1, 0), yb = std::min(iy + 1, g.ny() - 1);
    for (int ix = 0; ix < g.nx(); ++ix) {
      const int xa = std::max(ix - 1, 0), xb = std::min(ix + 1, g.nx() - 1);
      // Central differences, one-sided at the edges.
      const double zx = k * (g.at(xb, iy) - g.at(xa, iy)) / std::max(1, xb - xa);
      const double zy = k * (g.at(ix, yb) - g.at(ix, ya)) / std::max(1, yb - ya);
      const double shade = (-zx * lx - zy * ly + lz) / std::sqrt(zx * zx + zy * zy + 1.0);
      img.at<std::uint8_t>(g.ny() - 1 - iy, ix) =
          static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(shade, 0.0, 1.0)));
    }
  }
  return img;
}

void save_png(const cv::Mat& image, const std::string& path) {
  if (!cv::imwrite(path, image)) fail(path, "cannot be written");
}

PlaneFit fit_plane(const HeightGrid& g) {
  // On a full regular grid, centred coordinates make the normal equations diagonal.
  const double cx = 0.5 * (g.x0_m() + g.x_max_m()), cy = 0.5 * (g.y0_m() + g.y_max_m());
  double sz = 0, sxz = 0, syz = 0, sxx = 0, syy = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    const double y = g.cell_y_m(iy) - cy;
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double x = g.cell_x_m(ix) - cx, z = g.at(ix, iy);
      sz += z, sxz += x * z, syz += y * z, sxx += x * x, syy += y * y;
    }
  }
  const double n = static_cast<double>(g.nx()) * g.ny();
  const double a = sz / n, b = sxx > 0 ? sxz / sxx : 0, c = syy > 0 ? syz / syy : 0;
  double ss = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      const double r = g.at(ix, iy) - (a + b * (g.cell_x_m(ix) - cx) + c * (g.cell_y_m(iy) - cy));
      ss += r * r;
    }
  }
  PlaneFit f;
  f.slope_deg = std::atan(std::hypot(b, c)) * 180.0 / kPi;
  f.aspect_deg = (b == 0 && c == 0) ? 0.0 : std::atan2(c, b) * 180.0 / kPi;
  f.residual_rms_m = std::sqrt(ss / n);
  return f;
}

}  // namespace rp::ground
