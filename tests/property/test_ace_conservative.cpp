// ACE's guarantee (FACTS §2.7): never "safe" where the rover, settled on the true terrain, would
// violate a limit — given a correct map. The map here is the truth resampled to the flight's
// 0.10 m cells by per-cell maximum (so ACE's own logic is under test, not perception), and the
// referee is the ground's KINSOL settling of the real rocker-bogie at the same pose.
// Prints the false-positive rate (ACE unsafe, rover fine) for docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "flight/ace/ace.hpp"
#include "ground/rover/settle.hpp"
#include "ground/sensors/stereo.hpp"
#include "ground/terrain/terrain.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The flight's heightmap from the truth: each 0.10 m cell takes the highest truth sample that
// touches it (the 3 × 3 truth cells around its four 0.05 m samples).
rp::flight::Heightmap max_resampled(const rp::ground::HeightGrid& truth, double cx, double cy) {
  rp::flight::Heightmap map(rp::flight::MapParams{});
  map.recentre(cx, cy);
  std::vector<rp::flight::Point3f> pts;
  const double h = map.cell_m(), r = truth.res_m();
  for (int iy = 0; iy < map.size(); ++iy) {
    for (int ix = 0; ix < map.size(); ++ix) {
      const double x0 = map.cell_x(ix) - 0.5 * h, y0 = map.cell_y(iy) - 0.5 * h;
      float best = -1e30f;
      for (double y = y0 - r; y <= y0 + h + 1e-9; y += r)
        for (double x = x0 - r; x <= x0 + h + 1e-9; x += r)
          if (truth.contains(x, y))
            best = std::max(best, truth.at(int(std::lround((x - truth.x0_m()) / r)),
                                           int(std::lround((y - truth.y0_m()) / r))));
      if (best > -1e29f)
        pts.push_back({float(map.cell_x(ix) - cx), float(map.cell_y(iy) - cy), best});
    }
  }
  map.fold(pts.data(), static_cast<int>(pts.size()), rp::flight::Pose2{cx, cy, 0.0});
  return map;
}

struct Tally {
  int poses = 0, ace_safe = 0, truth_unsafe = 0, false_negative = 0, false_positive = 0,
      no_settle = 0;
  std::map<std::string, int> false_positive_by_check;  // which ACE check rejected a safe pose
};

// "wheel_drop 812, bogie 40, ...": where ACE's conservatism goes (docs/validation.md).
std::string breakdown(const std::map<std::string, int>& by) {
  std::string out;
  for (const auto& [check, n] : by)
    out += (out.empty() ? "" : ", ") + check + " " + std::to_string(n);
  return out;
}

// The referee's verdict with the flight's limits (FACTS §2.6).
std::string truth_violation(const rp::ground::SettledState& s, const rp::flight::AceParams& p) {
  double drop = 0;
  for (double d : s.wheel_drop_m) drop = std::max(drop, d);
  if (s.tilt_rad > p.max_tilt_deg * kDeg) return "tilt";
  if (s.belly_clearance_m < p.min_clearance_m) return "clearance";
  if (drop > p.max_wheel_drop_m) return "wheel_drop " + std::to_string(drop);
  if (std::fabs(s.rocker_diff_rad) > p.max_rocker_deg * kDeg) return "rocker";
  if (std::max(std::fabs(s.bogie_left_rad), std::fabs(s.bogie_right_rad)) > p.max_bogie_deg * kDeg)
    return "bogie";
  return "";
}

// The referee's verdict at a pose: "" when safe, else which limit ("no settled state" included).
std::string referee(rp::ground::RoverSettler& settler, const rp::ground::HeightGrid& truth,
                    double x, double y, double h, const rp::flight::AceParams& p) {
  try {
    return truth_violation(settler.settle(truth, {x, y, h}), p);
  } catch (const rp::ground::SettleError&) {
    return "no settled state";
  }
}

}  // namespace

TEST(AceConservative, NoFalseNegativesAgainstTheSettledRover) {
  const char* terrains[] = {
      "random:cfa=0.10,slope=5,seed=101",  "random:cfa=0.15,slope=10,seed=102",
      "random:cfa=0.20,slope=3,seed=103",  "random:cfa=0.12,slope=15,aspect=45,seed=104",
      "random:cfa=0.20,slope=12,seed=105", "random:cfa=0.08,slope=20,aspect=120,seed=106"};
  const int kPosesPerTerrain = 350;
  rp::ground::TerrainExtent extent;
  extent.x_min_m = -10;
  extent.x_max_m = 10;
  extent.y_min_m = -10;
  extent.y_max_m = 10;
  const rp::flight::AceParams ace_params;
  const rp::flight::Ace ace(ace_params, rp::flight::RoverGeometry{});
  rp::ground::RoverSettler settler;
  std::mt19937_64 rng(7);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
  };
  Tally t;
  for (const char* spec : terrains) {
    const auto truth = rp::ground::make_terrain(spec, extent);
    const auto map = max_resampled(truth, 0.0, 0.0);
    for (int i = 0; i < kPosesPerTerrain; ++i) {
      const double x = uniform(-5, 5), y = uniform(-5, 5), h = uniform(-3.14159, 3.14159);
      const rp::flight::AceResult a = ace.evaluate(map, {x, y, h});
      const std::string why = referee(settler, truth, x, y, h, ace_params);
      t.no_settle += why == "no settled state";
      ++t.poses;
      t.ace_safe += a.feasible();
      t.truth_unsafe += !why.empty();
      if (a.feasible() && !why.empty()) {
        ++t.false_negative;
        ADD_FAILURE() << spec << " pose (" << x << ", " << y << ", " << h / kDeg
                      << " deg): ACE safe (tilt " << a.tilt_max_deg << ", clearance "
                      << a.clearance_min_m << ", wheel drop " << a.wheel_drop_max_m
                      << "), rover: " << why;
      }
      if (!a.feasible() && why.empty()) {
        ++t.false_positive;
        ++t.false_positive_by_check[rp::flight::to_string(a.verdict)];
      }
    }
  }
  const int truth_safe = t.poses - t.truth_unsafe;
  std::printf(
      "ACE vs settled rover: %d poses, %d unsafe by the referee (%d without a settled state), "
      "%d false negatives, %d false positives (%.1f %% of the %d safe poses: %s)\n",
      t.poses, t.truth_unsafe, t.no_settle, t.false_negative, t.false_positive,
      truth_safe ? 100.0 * t.false_positive / truth_safe : 0.0, truth_safe,
      breakdown(t.false_positive_by_check).c_str());
  EXPECT_GE(t.poses, 2000);
  EXPECT_EQ(t.false_negative, 0);
  EXPECT_GT(t.truth_unsafe, 0)
      << "the terrains must contain unsafe poses for the check to mean anything";
}

// The same referee, but ACE on the heightmap the flight builds from simulated NavCam stereo (per
// cell mean of noisy points, occluded cells unknown): this measures the risk perception adds.
// Every false negative here must come from perception: at the same pose, ACE on the truth map
// (per-cell maximum) must call it unsafe.
TEST(AceConservative, StereoMapFalseNegativesComeFromPerception) {
  const char* terrains[] = {
      "random:cfa=0.10,slope=5,seed=201", "random:cfa=0.15,slope=10,seed=202",
      "random:cfa=0.20,slope=3,seed=203", "random:cfa=0.12,slope=12,aspect=30,seed=204",
      "random:cfa=0.20,slope=8,seed=205", "random:cfa=0.08,slope=15,aspect=200,seed=206",
      "random:cfa=0.15,slope=6,seed=207", "random:cfa=0.10,slope=18,aspect=90,seed=208"};
  const int kPosesPerTerrain = 300;
  rp::ground::TerrainExtent extent;
  extent.x_min_m = -10;
  extent.x_max_m = 20;
  extent.y_min_m = -12;
  extent.y_max_m = 12;
  const rp::flight::AceParams ace_params;
  const rp::flight::Ace ace(ace_params, rp::flight::RoverGeometry{});
  rp::ground::RoverSettler settler;
  const rp::ground::StereoCamera camera(rp::ground::StereoParams{}, 9);
  std::mt19937_64 rng(11);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
  };
  int poses = 0, truth_unsafe = 0, fn = 0, fn_unattributed = 0, fp = 0, unknown = 0;
  std::map<std::string, int> fn_by_limit;
  for (const char* spec : terrains) {
    const auto truth = rp::ground::make_terrain(spec, extent);
    // One NavCam frame from the rover settled at the origin, heading +x, into the flight's map.
    const auto frame = camera.capture(truth, settler.settle(truth, {0.0, 0.0, 0.0}), 1);
    rp::flight::Heightmap stereo(rp::flight::MapParams{});
    stereo.recentre(4.0, 0.0);
    std::vector<rp::flight::Point3f> pts;
    for (const auto& p : frame.points) pts.push_back({p.x, p.y, p.z});
    stereo.fold(pts.data(), static_cast<int>(pts.size()), rp::flight::Pose2{});
    const auto exact = max_resampled(truth, 4.0, 0.0);
    for (int i = 0; i < kPosesPerTerrain; ++i) {
      // Poses inside the imaged wedge, 3-8 m ahead.
      const double x = uniform(3.0, 8.0), y = uniform(-0.5, 0.5) * x,
                   h = uniform(-3.14159, 3.14159);
      const rp::flight::AceResult a = ace.evaluate(stereo, {x, y, h});
      const std::string why = referee(settler, truth, x, y, h, ace_params);
      ++poses;
      unknown += a.verdict == rp::flight::AceVerdict::kUnknownTerrain;
      truth_unsafe += !why.empty();
      if (a.feasible() && !why.empty()) {
        ++fn;
        ++fn_by_limit[why.substr(0, why.find(' '))];
        if (ace.evaluate(exact, {x, y, h}).feasible()) {
          ++fn_unattributed;
          ADD_FAILURE() << spec << " (" << x << ", " << y << ", " << h / kDeg << " deg): " << why
                        << " missed on both the stereo and the exact map";
        }
      }
      if (!a.feasible() && why.empty()) ++fp;
    }
  }
  std::string breakdown;
  for (const auto& [k, n] : fn_by_limit) breakdown += " " + k + "=" + std::to_string(n);
  std::printf(
      "ACE on the stereo map vs settled rover: %d poses, %d unsafe, %d false negatives (%s ),"
      " %d false positives (%.1f %% of %d safe; %d of all poses unknown terrain)\n",
      poses, truth_unsafe, fn, breakdown.c_str(), fp, 100.0 * fp / (poses - truth_unsafe),
      poses - truth_unsafe, unknown);
  EXPECT_GE(poses, 2000);
  EXPECT_GT(truth_unsafe, 0);
  EXPECT_EQ(fn_unattributed, 0);
}
