// The learned heuristic in the flight: the shipped model against PyTorch's golden logits, the
// weight file's refusals, the tiled convolution against plain loops, and the layer's sampling.
// Built for the host and the PowerPC 750 (qemu-ppc): both must meet the same golden file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "flight/math/fmath.hpp"
#include "flight/planner/planner.hpp"
#include "learned_golden.hpp"

namespace rp::flight {
namespace {

const std::string kModel = std::string(ROVERPIL_SOURCE_DIR) + "/flight/learned/model/unet3.rplh";
const std::string kGolden = std::string(ROVERPIL_SOURCE_DIR) + "/flight/learned/model/unet3.golden";

std::vector<std::uint8_t> model_bytes() {
  std::vector<std::uint8_t> b;
  EXPECT_TRUE(read_file(kModel.c_str(), b)) << kModel;
  return b;
}

void fix_crc(std::vector<std::uint8_t>& b) {
  const std::uint32_t crc = msg::crc32(b.data(), b.size() - 4);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
}

TEST(Learned, ShippedModelMatchesPyTorchOnTheGoldenHeightmap) {
  golden::Golden g;
  golden::Comparison c;
  std::string error;
  ASSERT_TRUE(golden::read_golden(kGolden, g, error)) << error;
  ASSERT_TRUE(golden::compare(kModel, g, 1e-4, c, error)) << error;
  EXPECT_EQ(c.compared, 80u * 80u * 8u);
  EXPECT_EQ(c.outside, 0u) << "max |dlogit| / (1 + |logit|) = " << c.max_excess;
}

TEST(Learned, PlannerLoadsTheShippedModel) {
  PlannerParams p;
  Planner planner(p);
  const auto b = model_bytes();
  std::string error;
  EXPECT_TRUE(planner.load_model(b.data(), b.size(), error)) << error;
  EXPECT_TRUE(planner.learned().loaded());
}

TEST(Learned, RefusesADamagedModel) {
  PlannerParams p;
  Planner planner(p);
  auto b = model_bytes();
  b[b.size() / 2] ^= 0x40;
  std::string error;
  EXPECT_FALSE(planner.load_model(b.data(), b.size(), error));
  EXPECT_NE(error.find("CRC"), std::string::npos) << error;
  EXPECT_FALSE(planner.learned().loaded());
}

TEST(Learned, RefusesAnotherVersion) {
  PlannerParams p;
  Planner planner(p);
  auto b = model_bytes();
  b[5] = static_cast<std::uint8_t>(kModelVersion + 1);  // u16 version after the magic
  fix_crc(b);
  std::string error;
  EXPECT_FALSE(planner.load_model(b.data(), b.size(), error));
  EXPECT_NE(error.find("version"), std::string::npos) << error;
}

TEST(Learned, RefusesAModelTrainedForAnotherAce) {
  PlannerParams p;
  p.ace.max_tilt_deg = 25.0;  // other labels
  Planner planner(p);
  const auto b = model_bytes();
  std::string error;
  EXPECT_FALSE(planner.load_model(b.data(), b.size(), error));
  EXPECT_NE(error.find("ACE parameters"), std::string::npos) << error;
}

TEST(Learned, RefusesAModelTrainedOnAnotherAceRevision) {
  PlannerParams p;
  Planner planner(p);
  auto b = model_bytes();
  // magic 4, version 2, "unet3" 6, grid and widths 8, scale 4, cell 8, map cells 2, ACE hash 4:
  // the revision's low byte is byte 39.
  ASSERT_EQ(b[38] * 256 + b[39], kAceRevision);
  b[39] ^= 0x01;
  fix_crc(b);
  std::string error;
  EXPECT_FALSE(planner.load_model(b.data(), b.size(), error));
  EXPECT_NE(error.find("ACE revision"), std::string::npos) << error;
}

TEST(Learned, AceHashFollowsWhatTheLabelsDependOnOnly) {
  PlannerParams a, b, c;
  b.ranking.steer_time_s = 3.0;  // ranking: labels unchanged
  c.rover.wheel_radius_m += 0.01;
  EXPECT_EQ(ace_params_hash(a), ace_params_hash(b));
  EXPECT_NE(ace_params_hash(a), ace_params_hash(c));
}

TEST(Learned, LearnedHeuristicNeedsAModel) {
  PlannerParams p;
  Planner planner(p);
  OperatorSettings s;
  s.learned = true;
  ParamError e;
  EXPECT_FALSE(planner.configure(s, e));
  EXPECT_NE(std::string(e.message).find("no model"), std::string::npos) << e.message;
}

// The plain loops the tiled kernel replaces, summing in the same order.
void reference_conv3(const std::vector<float>& in, int cin, int n, const ConvTensor& t,
                     std::vector<float>& out) {
  out.assign(static_cast<std::size_t>(t.cout) * n * n, 0.f);
  for (int co = 0; co < t.cout; ++co)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        float a = t.bias[co];
        for (int ci = 0; ci < cin; ++ci)
          for (int ky = 0; ky < 3; ++ky)
            for (int kx = 0; kx < 3; ++kx) {
              const int yy = y + ky - 1, xx = x + kx - 1;
              const float v =
                  yy < 0 || xx < 0 || yy >= n || xx >= n ? 0.f : in[(ci * n + yy) * n + xx];
              a = std::fmaf(t.weight[((co * cin + ci) * 3 + ky) * 3 + kx], v, a);
            }
        out[(co * n + y) * n + x] = a > 0.f ? a : 0.f;
      }
}

TEST(Learned, TiledUnetIsBitIdenticalToPlainLoops) {
  // A small network (grid 16, widths 4-8-12) with random weights: the tiled forward pass against
  // plain loops summing in the same order, bit for bit, and run twice.
  UnetShape shape;
  shape.grid = 16;
  constexpr int w0 = 4, w1 = 8, w2 = 12;
  shape.widths[0] = w0;
  shape.widths[1] = w1;
  shape.widths[2] = w2;
  ConvSpec specs[kUnetConvs];
  unet_conv_specs(shape, specs);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::vector<std::vector<float>> store(2 * kUnetConvs);
  ConvTensor t[kUnetConvs];
  for (int i = 0; i < kUnetConvs; ++i) {
    store[2 * i].resize(std::size_t(specs[i].cout) * specs[i].cin * specs[i].k * specs[i].k);
    store[2 * i + 1].resize(specs[i].cout);
    for (auto& v : store[2 * i]) v = u(rng);
    for (auto& v : store[2 * i + 1]) v = u(rng);
    t[i] = {specs[i].cin, specs[i].cout, specs[i].k, store[2 * i].data(), store[2 * i + 1].data()};
  }
  constexpr int n = 16, h = n / 2, q = n / 4, px = n * n;
  std::vector<float> input(std::size_t(kLearnedInputChannels) * px);
  for (auto& v : input) v = u(rng);

  // The reference pass, piece by piece.
  std::vector<float> e1a, e1;
  reference_conv3(input, kLearnedInputChannels, n, t[0], e1a);
  reference_conv3(e1a, w0, n, t[1], e1);
  auto pool = [](const std::vector<float>& in, int ch, int n) {
    std::vector<float> out(std::size_t(ch) * (n / 2) * (n / 2));
    for (int c = 0; c < ch; ++c)
      for (int y = 0; y < n / 2; ++y)
        for (int x = 0; x < n / 2; ++x) {
          float m = in[(c * n + 2 * y) * n + 2 * x];
          for (int k : {1, n, n + 1}) m = std::max(m, in[(c * n + 2 * y) * n + 2 * x + k]);
          out[(c * (n / 2) + y) * (n / 2) + x] = m;
        }
    return out;
  };
  auto upcat = [](const std::vector<float>& low, int lch, const std::vector<float>& skip, int sch,
                  int n) {
    std::vector<float> out(std::size_t(lch + sch) * n * n);
    for (int c = 0; c < lch; ++c)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
          out[(c * n + y) * n + x] = low[(c * (n / 2) + y / 2) * (n / 2) + x / 2];
    std::copy(skip.begin(), skip.end(), out.begin() + std::size_t(lch) * n * n);
    return out;
  };
  std::vector<float> a, e2, m, d2, d1;
  reference_conv3(pool(e1, w0, n), w0, h, t[2], a);
  reference_conv3(a, w1, h, t[3], e2);
  reference_conv3(pool(e2, w1, h), w1, q, t[4], a);
  reference_conv3(a, w2, q, t[5], m);
  reference_conv3(upcat(m, w2, e2, w1, h), w2 + w1, h, t[6], a);
  reference_conv3(a, w1, h, t[7], d2);
  reference_conv3(upcat(d2, w1, e1, w0, n), w1 + w0, n, t[8], a);
  reference_conv3(a, w0, n, t[9], d1);
  std::vector<float> ref(std::size_t(kLearnedHeadings) * px);
  for (int co = 0; co < kLearnedHeadings; ++co)
    for (int i = 0; i < px; ++i) {
      float acc = t[10].bias[co];
      for (int ci = 0; ci < w0; ++ci)
        acc = std::fmaf(t[10].weight[co * w0 + ci], d1[ci * px + i], acc);
      ref[co * px + i] = acc;
    }
  Unet net;
  net.init(shape, t);
  std::vector<float> got(ref.size()), again(ref.size());
  net.forward(input.data(), got.data());
  net.forward(input.data(), again.data());
  EXPECT_EQ(std::memcmp(got.data(), ref.data(), ref.size() * sizeof(float)), 0);
  EXPECT_EQ(got, again);  // no state carried between passes
}

TEST(Learned, ProbabilityBlendsTheTwoNearestHeadings) {
  golden::Golden g;
  std::string error;
  ASSERT_TRUE(golden::read_golden(kGolden, g, error)) << error;
  PlannerParams p;
  Heightmap map(p.map);
  map.recentre(0.0, 0.0);
  std::memcpy(map.data(), g.heights.data(), g.heights.size() * sizeof(float));
  LearnedLayer layer(p.learned, p.map);
  LearnedModel model;
  const auto b = model_bytes();
  ASSERT_TRUE(parse_model(b.data(), b.size(), p, model, error)) << error;
  layer.load(std::move(model));
  layer.infer(map);
  // A label cell near the centre (mapped: the rover stands there).
  const int jx = 40, jy = 40, plane = 80 * 80;
  const double x = map.min_x() + (jx + 0.5) * 0.2, y = map.min_y() + (jy + 0.5) * 0.2;
  for (int k = 0; k < kLearnedHeadings; ++k) {
    const float l = layer.logits()[k * plane + jy * 80 + jx];
    EXPECT_NEAR(layer.probability(x, y, k * fm::kPi / 4), 1.0 / (1.0 + std::exp(-double(l))), 1e-6);
  }
  const float p0 = layer.probabilities()[jy * 80 + jx],
              p1 = layer.probabilities()[plane + jy * 80 + jx];
  EXPECT_NEAR(layer.probability(x, y, fm::kPi / 8), 0.5 * (p0 + p1), 1e-6);
  EXPECT_NEAR(layer.probability(x, y, -fm::kPi / 4 + 2 * fm::kPi),
              layer.probabilities()[7 * plane + jy * 80 + jx], 1e-6);
  EXPECT_EQ(layer.probability(map.min_x() - 1.0, y, 0.0), 0.f);  // off the grid
}

// A flight that maps more than the model was trained on (the deep tree's 24 m) runs the network
// on its central 16 m window: the same bits as a 16 m map holding that window, placed there, and
// nothing predicted outside it. A map smaller than the model's is refused.
TEST(Learned, ALargerMapRunsTheNetworkOnItsCentralWindow) {
  golden::Golden g;
  std::string error;
  ASSERT_TRUE(golden::read_golden(kGolden, g, error)) << error;
  PlannerParams small_p, large_p;
  large_p.map.size_cells = 240;
  Heightmap small(small_p.map), large(large_p.map);
  small.recentre(0.0, 0.0);
  large.recentre(0.0, 0.0);
  std::memcpy(small.data(), g.heights.data(), g.heights.size() * sizeof(float));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-2.f, 2.f);
  for (int iy = 0; iy < 240; ++iy)
    for (int ix = 0; ix < 240; ++ix) {
      const bool inside = ix >= 40 && ix < 200 && iy >= 40 && iy < 200;
      large.data()[iy * 240 + ix] = inside ? g.heights[(iy - 40) * 160 + ix - 40] : noise(rng);
    }
  const auto b = model_bytes();
  LearnedLayer small_layer(small_p.learned, small_p.map), large_layer(large_p.learned, large_p.map);
  LearnedModel m1, m2, m3;
  ASSERT_TRUE(parse_model(b.data(), b.size(), small_p, m1, error));
  ASSERT_TRUE(parse_model(b.data(), b.size(), large_p, m2, error)) << error;
  PlannerParams tiny_p;
  tiny_p.map.size_cells = 120;
  EXPECT_FALSE(parse_model(b.data(), b.size(), tiny_p, m3, error));
  EXPECT_NE(error.find("multiple of 4"), std::string::npos) << error;
  PlannerParams odd_p;
  odd_p.map.size_cells = 162;  // a one-cell margin: the label cells would fall between the map's
  EXPECT_FALSE(parse_model(b.data(), b.size(), odd_p, m3, error));
  small_layer.load(std::move(m1));
  large_layer.load(std::move(m2));
  small_layer.infer(small);
  large_layer.infer(large);
  ASSERT_EQ(large_layer.grid(), 80);
  EXPECT_EQ(large_layer.grid_min_x(), small.min_x());
  EXPECT_EQ(large_layer.grid_min_y(), small.min_y());
  EXPECT_EQ(std::memcmp(large_layer.logits(), small_layer.logits(), 80 * 80 * 8 * sizeof(float)),
            0);
  EXPECT_EQ(large_layer.probability(-9.0, 0.0, 0.0), 0.f);  // mapped, but outside the window
  EXPECT_EQ(large_layer.probability(0.1, 0.1, 0.0), small_layer.probability(0.1, 0.1, 0.0));
}

// The input takes the map's own plane out: on a tilted plane with a hole of unknown cells the fit
// returns the plane, and with a bump added the heights the network sees are the bump alone.
TEST(Learned, InputIsTheReliefOffTheMapsPlaneAndItsSlopes) {
  PlannerParams p;
  Heightmap map(p.map);
  map.recentre(0.0, 0.0);
  const int n = map.size();
  const double c = 0.5 * (n - 1), cell = map.cell_m();
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const double dx = (ix - c) * cell, dy = (iy - c) * cell;
      const bool hole = ix >= 100 && ix < 120 && iy >= 30 && iy < 50;
      map.data()[iy * n + ix] = hole ? NAN : static_cast<float>(3.0 + 0.25 * dx - 0.125 * dy);
    }
  const MapPlane fit = fit_map_plane(map);
  EXPECT_NEAR(fit.slope_x, 0.25, 1e-6);
  EXPECT_NEAR(fit.slope_y, -0.125, 1e-6);
  EXPECT_NEAR(fit.z_m, 3.0, 1e-5);
  map.data()[80 * n + 80] += 0.5f;  // a bump of 0.5 m in one cell
  LearnedLayer layer(p.learned, p.map);
  LearnedModel model;
  const auto b = model_bytes();
  std::string error;
  ASSERT_TRUE(parse_model(b.data(), b.size(), p, model, error)) << error;
  layer.load(std::move(model));
  std::vector<float> in(std::size_t(kLearnedInputChannels) * 80 * 80);
  layer.prepare_input(map, in.data());
  const std::size_t plane = 80 * 80;
  const float scale = layer.model().shape.height_scale_m;
  EXPECT_NEAR(in[40 * 80 + 40], 0.5 / scale, 1e-3);  // label cell (40, 40), sub-cell 0: the bump
  EXPECT_NEAR(in[plane + 20 * 80 + 20], 0.0, 1e-3);  // elsewhere flat
  EXPECT_EQ(in[4 * plane + 20 * 80 + 55], 0.f);      // in the hole: unknown, and 0
  EXPECT_EQ(in[20 * 80 + 55], 0.f);
  EXPECT_NEAR(in[8 * plane + 7], 0.25, 1e-4);  // the slopes, the same at every cell
  EXPECT_NEAR(in[9 * plane + 79 * 80 + 3], -0.125, 1e-4);
}

}  // namespace
}  // namespace rp::flight
