// Generators pinned to hand-computed numbers: exact plane slope, step height, rock size;
// determinism; the TIFF + sidecar round trip and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "ground/terrain/cfa.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"

namespace rg = rp::ground;
namespace {

constexpr double kPi = 3.14159265358979323846;

rg::TerrainExtent small_extent() {
  rg::TerrainExtent e;
  e.x_min_m = -5, e.x_max_m = 5, e.y_min_m = -4, e.y_max_m = 4, e.res_m = 0.05;
  return e;
}

bool identical(const rg::HeightGrid& a, const rg::HeightGrid& b) {
  return a.nx() == b.nx() && a.ny() == b.ny() && a.x0_m() == b.x0_m() && a.y0_m() == b.y0_m() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * a.nx() * a.ny()) == 0;
}

}  // namespace

TEST(TerrainGrid, ExtentGivesCellCentresOnBothBounds) {
  const rg::HeightGrid g = rg::make_terrain("flat", small_extent());
  EXPECT_EQ(g.nx(), 201);
  EXPECT_EQ(g.ny(), 161);
  EXPECT_DOUBLE_EQ(g.x0_m(), -5.0);
  EXPECT_NEAR(g.x_max_m(), 5.0, 1e-12);
  for (int i = 0; i < g.nx() * g.ny(); ++i) ASSERT_EQ(g.data()[i], 0.0f);
}

TEST(TerrainGrid, BadExtentIsAnError) {
  rg::TerrainExtent e = small_extent();
  e.res_m = 0;
  EXPECT_THROW(rg::make_terrain("flat", e), rg::TerrainSpecError);
  e = small_extent();
  e.x_max_m = e.x_min_m;
  EXPECT_THROW(rg::make_terrain("flat", e), rg::TerrainSpecError);
}

TEST(TerrainPlane, HasTheExactSlopeAndZeroAtOrigin) {
  const rg::HeightGrid g = rg::make_terrain("plane:10", small_extent());
  const double t = std::tan(10.0 * kPi / 180.0);
  EXPECT_EQ(g.height_m(0, 0), 0.0);
  for (int iy = 0; iy < g.ny(); iy += 7) {
    for (int ix = 0; ix < g.nx(); ix += 7) {
      ASSERT_NEAR(g.at(ix, iy), t * g.cell_x_m(ix), 1e-6);  // float storage
    }
  }
  const rg::PlaneFit f = rg::fit_plane(g);
  EXPECT_NEAR(f.slope_deg, 10.0, 1e-5);
  EXPECT_NEAR(f.aspect_deg, 0.0, 1e-5);
  EXPECT_LT(f.residual_rms_m, 1e-6);
}

TEST(TerrainPlane, AspectTurnsTheUphillDirection) {
  const rg::PlaneFit f = rg::fit_plane(rg::make_terrain("plane:20,aspect=90", small_extent()));
  EXPECT_NEAR(f.slope_deg, 20.0, 1e-5);
  EXPECT_NEAR(f.aspect_deg, 90.0, 1e-5);
  const rg::HeightGrid g = rg::make_terrain("plane:20,aspect=135", small_extent());
  EXPECT_NEAR(rg::fit_plane(g).aspect_deg, 135.0, 1e-5);
  EXPECT_GT(g.height_m(-2, 2), 0.0);  // uphill toward -x, +y
}

TEST(TerrainStep, JumpsSharplyAtX) {
  const rg::HeightGrid g = rg::make_terrain("step:0.3@1.0", small_extent());
  for (int ix = 0; ix < g.nx(); ++ix) {
    const float want = g.cell_x_m(ix) >= 1.0 - 1e-9 ? 0.3f : 0.0f;
    ASSERT_EQ(g.at(ix, 17), want) << "x = " << g.cell_x_m(ix);
  }
}

TEST(TerrainRock, HeightAndDiameter) {
  const rg::HeightGrid g = rg::make_terrain("rock:0.8@1,-0.5", small_extent());
  float top = 0;
  double reach = 0;
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (g.at(ix, iy) <= 0) continue;
      top = std::max(top, g.at(ix, iy));
      reach = std::max(reach, std::hypot(g.cell_x_m(ix) - 1, g.cell_y_m(iy) + 0.5));
    }
  }
  EXPECT_FLOAT_EQ(top, 0.4f);                 // 0.5 D, the centre is a cell centre
  EXPECT_NEAR(reach, 0.4, g.res_m() + 1e-9);  // footprint radius D/2, to within a cell
  EXPECT_LT(reach, 0.4);
  EXPECT_FLOAT_EQ(rg::make_terrain("rock:0.8@1,-0.5,height=0.25", small_extent()).height_m(1, -0.5),
                  0.25f);
}

TEST(TerrainRock, BuriedProfileKeepsFootprintAndExposedHeight) {
  rg::Rock r;
  r.diameter_m = 1.0, r.height_m = 0.5, r.bury = 0.4;
  EXPECT_NEAR(r.profile_m(0), 0.5, 1e-12);
  EXPECT_NEAR(r.profile_m(0.5 - 1e-9), 0.0, 1e-6);
  EXPECT_EQ(r.profile_m(0.5), 0.0);
  r.bury = 0;  // hemi-ellipsoid: z = h sqrt(1 - (2r/D)^2)
  EXPECT_NEAR(r.profile_m(0.3), 0.5 * std::sqrt(1 - 0.36), 1e-12);
}

TEST(TerrainRandom, DeterministicAndSeedDependent) {
  const char* spec = "random:cfa=0.15,slope=8,seed=11,aspect=30";
  const rg::HeightGrid a = rg::make_terrain(spec, small_extent());
  const rg::HeightGrid b = rg::make_terrain(spec, small_extent());
  EXPECT_TRUE(identical(a, b));
  EXPECT_FALSE(
      identical(a, rg::make_terrain("random:cfa=0.15,slope=8,seed=12,aspect=30", small_extent())));
}

TEST(TerrainRandom, SameWorldWhateverTheExtent) {
  const char* spec = "random:cfa=0.2,slope=5,seed=3";
  rg::TerrainExtent big = small_extent();
  big.x_min_m = -20, big.x_max_m = 20;
  const rg::HeightGrid a = rg::make_terrain(spec, small_extent());
  const rg::HeightGrid b = rg::make_terrain(spec, big);
  for (int iy = 0; iy < a.ny(); iy += 3) {
    for (int ix = 0; ix < a.nx(); ix += 3) {
      ASSERT_NEAR(a.at(ix, iy), b.at(ix + 300, iy), 1e-5);
    }
  }
}

TEST(TerrainRandom, SlopeAndRoughnessAsAsked) {
  rg::TerrainExtent e;
  e.x_min_m = 0, e.x_max_m = 100, e.y_min_m = 0, e.y_max_m = 100, e.res_m = 0.1;
  // A CFA so low that no rock appears: slope plane + roughness only.
  const rg::HeightGrid g = rg::make_terrain("random:cfa=0.001,slope=12,seed=5,rough=0.05", e);
  const rg::PlaneFit f = rg::fit_plane(g);
  EXPECT_NEAR(f.slope_deg, 12.0, 0.1);
  EXPECT_NEAR(f.residual_rms_m, 0.05, 0.25 * 0.05);  // long octaves make the RMS fluctuate
}

TEST(TerrainRandom, ClearRadiusKeepsRocksAway) {
  rg::RandomTerrainParams p;
  p.cfa = 0.2, p.clear_radius_m = 3.0;
  for (const rg::Rock& r : rg::place_rocks(p, -10, 10, -10, 10)) {
    ASSERT_GE(std::hypot(r.x_m, r.y_m) - 0.5 * r.diameter_m, 3.0);
  }
}

TEST(TerrainIo, TiffRoundTripIsExact) {
  const auto dir = std::filesystem::temp_directory_path() / "rp_terrain_io_test";
  std::filesystem::create_directories(dir);
  const rg::HeightGrid g = rg::make_terrain("random:cfa=0.1,slope=5,seed=2", small_extent());
  rg::save_heights(g, (dir / "heights.tif").string(), (dir / "heights.json").string(), "x");
  const rg::HeightGrid back = rg::load_dem((dir / "heights.tif").string());
  EXPECT_TRUE(identical(g, back));
  EXPECT_DOUBLE_EQ(back.res_m(), 0.05);
  // Map orientation: the TIFF's first row is the largest y.
  EXPECT_EQ(rg::to_image(g).at<float>(0, 0), g.at(0, g.ny() - 1));
  std::filesystem::remove_all(dir);
}

TEST(TerrainIo, ErrorsNameTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "rp_terrain_io_err";
  std::filesystem::create_directories(dir);
  const std::string tif = (dir / "dem.tif").string();
  auto expect_error = [](const std::string& path, const std::string& part) {
    try {
      rg::load_dem(path);
      FAIL() << "no error";
    } catch (const rg::TerrainIoError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error((dir / "missing.tif").string(), "missing.tif': does not exist");
  rg::save_heights(rg::make_terrain("flat", small_extent()), tif, (dir / "other.json").string(),
                   "");
  expect_error(tif, "no resolution");
  std::ofstream(dir / "dem.json") << "{\"res_m\": 0.1, \"colour\": 3}";
  expect_error(tif, "unknown key 'colour'");
  std::ofstream(dir / "dem.json") << "{\"res_m\": 0.1, \"x_min_m\": -2}";
  const rg::HeightGrid g = rg::load_dem(tif);
  EXPECT_DOUBLE_EQ(g.res_m(), 0.1);
  EXPECT_DOUBLE_EQ(g.x0_m(), -2.0);
  EXPECT_DOUBLE_EQ(rg::load_dem(tif, {0.2, 1.0, 2.0}).res_m(), 0.2);
  std::filesystem::remove_all(dir);
}

TEST(TerrainIo, HillshadeOfFlatIsUniform) {
  const cv::Mat img = rg::hillshade(rg::make_terrain("flat", small_extent()));
  const int want = static_cast<int>(std::lround(255 * std::sin(45 * kPi / 180)));
  EXPECT_EQ(img.at<std::uint8_t>(3, 3), want);
  EXPECT_EQ(img.at<std::uint8_t>(100, 150), want);
}
