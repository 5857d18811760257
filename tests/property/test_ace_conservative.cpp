// ACE's guarantee (FACTS §2.7): never "safe" where the rover, settled on the true terrain, would
// violate a limit — given a correct map. The map here is the truth resampled to the flight's
// 0.10 m cells by per-cell maximum (so ACE's own logic is under test, not perception), the plane
// is the costmap's 2 m fit of that map (as the planner takes it), and the referee is the ground's
// KINSOL settling of the real rocker-bogie at the same pose, with the wheel drop measured from
// the truth's own 2 m plane (docs/rover-model.md).
//
// Besides false negatives (which must be 0), each audit prints for docs/validation.md:
//  - the false-positive rate (ACE unsafe, rover fine) by the check that rejected the pose;
//  - box coverage: of the settled states inside the articulation range the wheel boxes are sized
//    for, the share of axles outside their box (0 by construction), and how many settled states
//    lay outside that range.
// ROVERPIL_ACE_AUDIT=full runs the large sample (minutes; docs/validation.md records it).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "flight/ace/ace.hpp"
#include "flight/terrain/costmap.hpp"
#include "ground/rover/settle.hpp"
#include "ground/sensors/stereo.hpp"
#include "ground/terrain/terrain.hpp"
#include "tests/unit/flight/map_fixture.hpp"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

bool full_audit() {
  const char* e = std::getenv("ROVERPIL_ACE_AUDIT");
  return e && std::strcmp(e, "full") == 0;
}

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
  int axles_in_range = 0, axles_outside_box = 0, states_out_of_range = 0;
  double worst_box_excess_m = -1e9;  // max over in-range axles of (|d| - allowance)
  std::map<std::string, int> false_positive_by_check;  // which ACE check rejected a safe pose
};

// "wheel_drop 812, bogie 40, ...": where ACE's conservatism goes (docs/validation.md).
std::string breakdown(const std::map<std::string, int>& by, int of) {
  std::string out;
  for (const auto& [check, n] : by) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %d (%.1f %%)", out.empty() ? "" : ", ", check.c_str(), n,
                  of ? 100.0 * n / of : 0.0);
    out += b;
  }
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

// Box coverage at one settled state: each axle, in ACE's plane frame, against its box's travel
// allowance (articulation travel + the origin's shift along the slope; the execution margin is
// left out, the referee settles at the planned pose). Counted only where the settled state lies
// inside the articulation range the boxes are sized for.
void tally_coverage(const rp::flight::Ace& ace, const rp::flight::TerrainPlane& plane,
                    const rp::ground::SettledState& s, Tally& t) {
  const rp::flight::AceParams& p = ace.params();
  const rp::flight::PlaneFrame f(plane, {s.pose.x_m, s.pose.y_m, s.pose.heading_rad});
  // Body z in the world (REP 103, R = Rz Ry Rx): its angle to the plane normal is the relative
  // tilt.
  const double cr = std::cos(s.roll_rad), sr = std::sin(s.roll_rad);
  const double cp = std::cos(s.pitch_rad), sp = std::sin(s.pitch_rad);
  const double ch = std::cos(s.pose.heading_rad), sh = std::sin(s.pose.heading_rad);
  const Eigen::Vector3d bz(ch * sp * cr + sh * sr, sh * sp * cr - ch * sr, cp * cr);
  const Eigen::Vector3d n(f.n[0], f.n[1], f.n[2]), ex(f.ex[0], f.ex[1], f.ex[2]),
      ey(f.ey[0], f.ey[1], f.ey[2]);
  // Rotations off the plane, front end down positive as the ground reports them: the rockers are
  // the body pitch -/+ the differential, each bogie its rocker + its joint angle.
  const double rel_pitch = std::asin(std::clamp(bz.dot(ex), -1.0, 1.0));
  const double rel_roll = std::fabs(std::asin(std::clamp(bz.dot(ey), -1.0, 1.0)));
  const double rocker_l = rel_pitch + s.rocker_diff_rad, rocker_r = rel_pitch - s.rocker_diff_rad;
  const double rocker = std::max(std::fabs(rocker_l), std::fabs(rocker_r));
  const double bogie =
      std::max(std::fabs(rocker_l + s.bogie_left_rad), std::fabs(rocker_r + s.bogie_right_rad));
  const double offset = s.z_m - plane.z_m;  // body origin above the plane point under it
  // The narrowest range holding the state: its boxes must hold the axles.
  int level = -1;
  for (int k = rp::flight::Ace::kTravelLevels - 1; k >= 0; --k) {
    const rp::flight::WheelTravel& tr = ace.travel(k);
    if (rocker <= tr.max_rocker_rad && bogie <= tr.max_bogie_rad &&
        rel_roll <= tr.lateral_tilt_rad && std::fabs(offset) <= p.max_origin_offset_m)
      level = k;
  }
  if (level < 0) {
    ++t.states_out_of_range;
    return;
  }
  const rp::flight::WheelTravel& travel = ace.travel(level);
  const rp::flight::RoverGeometry g;
  const double wx[3] = {g.front_x_m, g.middle_x_m, g.rear_x_m};
  const double wy[3] = {g.front_rear_y_m, g.middle_y_m, g.front_rear_y_m};
  const double shift_u = p.max_origin_offset_m * std::fabs(f.ex[2]);
  const double shift_v = p.max_origin_offset_m * std::fabs(f.ey[2]);
  for (int k = 0; k < rp::ground::kWheels; ++k) {
    // ground wheel order: left front, middle, rear, then right (geometry.hpp)
    const int w = k % 3;
    const double side = k < 3 ? 1.0 : -1.0;
    const Eigen::Vector3d d(s.axle_m[k].x - f.ox, s.axle_m[k].y - f.oy, s.axle_m[k].z - f.oz);
    const double du = std::fabs(d.dot(ex) - wx[w]), dv = std::fabs(d.dot(ey) - side * wy[w]);
    const double excess =
        std::max(du - (travel.along_m[w] + shift_u), dv - (travel.across_m[w] + shift_v));
    ++t.axles_in_range;
    t.axles_outside_box += excess > 0;
    t.worst_box_excess_m = std::max(t.worst_box_excess_m, excess);
  }
}

// The referee's verdict at a pose: "" when safe, else which limit ("no settled state" included).
std::string referee(rp::ground::RoverSettler& settler, const rp::ground::HeightGrid& truth,
                    double x, double y, double h, const rp::flight::AceParams& p,
                    rp::ground::SettledState* out) {
  try {
    *out = settler.settle(truth, {x, y, h});
    return truth_violation(*out, p);
  } catch (const rp::ground::SettleError&) {
    return "no settled state";
  }
}

struct AuditSet {
  const char* name;
  std::vector<std::string> terrains;
  int poses_per_terrain;
};

// Terrains of a class drawn as the campaign draws them: CFA and slope uniform in their ranges,
// aspect uniform, the pair rejected until it belongs to the class predicate.
std::vector<std::string> drawn_terrains(int n, double cfa_lo, double cfa_hi, double slope_lo,
                                        double slope_hi, bool complex_only, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<std::string> out;
  while (static_cast<int>(out.size()) < n) {
    const double cfa = uniform(cfa_lo, cfa_hi), slope = uniform(slope_lo, slope_hi);
    if (complex_only && !(cfa > 0.07 || slope > 15.0)) continue;
    char b[128];
    std::snprintf(b, sizeof b, "random:cfa=%.3f,slope=%.1f,aspect=%.0f,seed=%d", cfa, slope,
                  uniform(0, 360), int(seed * 1000 + out.size()));
    out.push_back(b);
  }
  return out;
}

Tally audit(const AuditSet& set, std::uint64_t seed) {
  rp::ground::TerrainExtent extent;
  extent.x_min_m = -10;
  extent.x_max_m = 10;
  extent.y_min_m = -10;
  extent.y_max_m = 10;
  const rp::flight::AceParams ace_params;
  const rp::flight::Ace ace(ace_params, rp::flight::RoverGeometry{});
  rp::ground::RoverSettler settler;
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * double(rng() >> 11) * 0x1.0p-53;
  };
  Tally t;
  for (const std::string& spec : set.terrains) {
    const auto truth = rp::ground::make_terrain(spec, extent);
    const auto map = max_resampled(truth, 0.0, 0.0);
    const auto costmap = rp::flight::test::costmap_of(map, 0.0, 0.0);
    for (int i = 0; i < set.poses_per_terrain; ++i) {
      const double x = uniform(-5, 5), y = uniform(-5, 5), h = uniform(-3.14159, 3.14159);
      const rp::flight::TerrainPlane plane = costmap.plane_at(x, y);
      const rp::flight::AceResult a = ace.evaluate(map, plane, {x, y, h});
      rp::ground::SettledState settled;
      const std::string why = referee(settler, truth, x, y, h, ace_params, &settled);
      t.no_settle += why == "no settled state";
      if (why != "no settled state") tally_coverage(ace, plane, settled, t);
      ++t.poses;
      t.ace_safe += a.feasible();
      t.truth_unsafe += !why.empty();
      if (a.feasible() && !why.empty()) {
        ++t.false_negative;
        ADD_FAILURE() << set.name << ": " << spec << " pose (" << x << ", " << y << ", " << h / kDeg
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
      "ACE audit '%s': %d poses on %zu terrains, %d unsafe by the referee (%d without a settled "
      "state), %d false negatives, %d false positives (%.1f %% of the %d safe poses: %s); box "
      "coverage: %d of %d in-range axles outside their box (worst excess %.4f m), %d settled "
      "states outside the articulation range\n",
      set.name, t.poses, set.terrains.size(), t.truth_unsafe, t.no_settle, t.false_negative,
      t.false_positive, truth_safe ? 100.0 * t.false_positive / truth_safe : 0.0, truth_safe,
      breakdown(t.false_positive_by_check, truth_safe).c_str(), t.axles_outside_box,
      t.axles_in_range, t.worst_box_excess_m, t.states_out_of_range);
  return t;
}

void expect_sound(const Tally& t, int min_poses) {
  EXPECT_GE(t.poses, min_poses);
  EXPECT_EQ(t.false_negative, 0);
  EXPECT_GT(t.truth_unsafe, 0)
      << "the terrains must contain unsafe poses for the check to mean anything";
  EXPECT_GT(t.axles_in_range, 0);
  EXPECT_EQ(t.axles_outside_box, 0) << "worst excess " << t.worst_box_excess_m << " m";
}

}  // namespace

// The original 2100-pose audit (6 hand-picked terrains), kept for comparison across changes.
TEST(AceConservative, NoFalseNegativesAgainstTheSettledRover) {
  const AuditSet set{
      "2100-pose",
      {"random:cfa=0.10,slope=5,seed=101", "random:cfa=0.15,slope=10,seed=102",
       "random:cfa=0.20,slope=3,seed=103", "random:cfa=0.12,slope=15,aspect=45,seed=104",
       "random:cfa=0.20,slope=12,seed=105", "random:cfa=0.08,slope=20,aspect=120,seed=106"},
      350};
  expect_sound(audit(set, 7), 2000);
}

// The complex class as the paper defines it (CFA > 7 % or slope > 15 deg; up to CFA 20 %, slope
// 25 deg), terrains drawn at random: 2400 poses in CI, 8000 with ROVERPIL_ACE_AUDIT=full.
TEST(AceConservative, ComplexClassNoFalseNegatives) {
  const bool full = full_audit();
  const AuditSet set{"complex", drawn_terrains(full ? 40 : 12, 0.0, 0.20, 0.0, 25.0, true, 31),
                     200};
  const Tally t = audit(set, 17);
  expect_sound(t, full ? 7000 : 2000);
  const int safe = t.poses - t.truth_unsafe;
  // Issue 9's bound, on the default terrain (rocks 0.25-0.5 D tall): measured 23.6 % in CI's
  // sample; with every rock 0.5 D tall it is 35.8 % (docs/validation.md).
  EXPECT_LE(t.false_positive, 0.25 * safe) << "false-positive rate above 25 %";
}

// A harsh set: CFA 15-25 %, slope 15-25 deg. 1200 poses in CI, 3000 with the full audit.
TEST(AceConservative, HarshSetNoFalseNegatives) {
  const bool full = full_audit();
  const AuditSet set{"harsh", drawn_terrains(full ? 15 : 6, 0.15, 0.25, 15.0, 25.0, false, 47),
                     200};
  expect_sound(audit(set, 23), full ? 3000 : 1200);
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
    const auto stereo_costmap = rp::flight::test::costmap_of(stereo, 4.0, 0.0);
    const auto exact = max_resampled(truth, 4.0, 0.0);
    const auto exact_costmap = rp::flight::test::costmap_of(exact, 4.0, 0.0);
    for (int i = 0; i < kPosesPerTerrain; ++i) {
      // Poses inside the imaged wedge, 3-8 m ahead.
      const double x = uniform(3.0, 8.0), y = uniform(-0.5, 0.5) * x,
                   h = uniform(-3.14159, 3.14159);
      const rp::flight::AceResult a =
          ace.evaluate(stereo, stereo_costmap.plane_at(x, y), {x, y, h});
      rp::ground::SettledState settled;
      const std::string why = referee(settler, truth, x, y, h, ace_params, &settled);
      ++poses;
      unknown += a.verdict == rp::flight::AceVerdict::kUnknownTerrain;
      truth_unsafe += !why.empty();
      if (a.feasible() && !why.empty()) {
        ++fn;
        ++fn_by_limit[why.substr(0, why.find(' '))];
        if (ace.evaluate(exact, exact_costmap.plane_at(x, y), {x, y, h}).feasible()) {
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
