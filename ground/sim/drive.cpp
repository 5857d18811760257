#include "ground/sim/drive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "ground/terrain/terrain_io.hpp"

namespace rp::ground {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Pose after `len` metres of arc (curvature k) from p.
Pose2 along_arc(const Pose2& p, double k, double len) {
  const double h = p.heading_rad;
  if (k == 0) return {p.x_m + len * std::cos(h), p.y_m + len * std::sin(h), h};
  const double h1 = h + k * len;
  return {p.x_m + (std::sin(h1) - std::sin(h)) / k, p.y_m - (std::cos(h1) - std::cos(h)) / k, h1};
}

std::string csv_row(const DriveRow& r) {
  const TrajectorySample& s = r.sample;
  const SettledState& st = s.state;
  char b[512];
  std::snprintf(b, sizeof b,
                "%.3f,%d,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f,%.6f,%.4f,%.4f,%.4f,%.6f,%.6f,%.4f,"
                "%.5f,%.6f,%d\n",
                s.t_s, s.maneuver, s.pose.x_m, s.pose.y_m, s.settled ? st.z_m : NAN,
                s.pose.heading_rad / kDeg, s.settled ? st.roll_rad / kDeg : NAN,
                s.settled ? st.pitch_rad / kDeg : NAN, s.settled ? st.tilt_rad / kDeg : NAN,
                s.settled ? st.belly_clearance_m : NAN, s.settled ? st.rocker_diff_rad / kDeg : NAN,
                s.settled ? st.bogie_left_rad / kDeg : NAN,
                s.settled ? st.bogie_right_rad / kDeg : NAN,
                s.settled ? r.measure.wheel_drop_m : NAN, s.speed_mps, s.yaw_rate_dps, s.slip,
                s.distance_m, s.settled ? 1 : 0);
  return b;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("'" + path.string() + "': cannot be written");
}

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json violation_json(const Violation& v) {
  return {{"t_s", v.t_s},
          {"x_m", v.x_m},
          {"y_m", v.y_m},
          {"maneuver", v.maneuver},
          {"limit", v.limit},
          {"value", v.value},
          {"threshold", v.threshold},
          {"why", v.why}};
}

json safety_json(const std::vector<SequenceCommand>& steps, const DriveConfig& c,
                 const DriveResult& r, const DriveProvenance& p) {
  const SafetySummary& s = r.safety;
  json list = json::array();
  for (const Violation& v : s.violations) list.push_back(violation_json(v));
  json commands = json::array();
  for (const SequenceCommand& st : steps)
    commands.push_back({{"line", st.line}, {"command", st.text}});
  const TrajectorySample& end = r.rows.back().sample;
  return {
      {"outcome", r.outcome},
      {"success", r.outcome == "sequence_complete"},
      {"complete", true},
      {"seed", p.seed},
      {"terrain", p.terrain},
      {"sequence", p.sequence},
      {"commands", commands},
      {"commands_executed", r.commands_executed},
      {"duration_s", end.t_s},
      {"path_length_m", end.distance_m},
      {"end_pose",
       {{"x_m", end.pose.x_m},
        {"y_m", end.pose.y_m},
        {"heading_deg", end.pose.heading_rad / kDeg}}},
      {"samples", s.samples},
      {"min_clearance_m", finite_or_null(s.min_clearance_m)},
      {"max_tilt_deg", s.max_tilt_deg},
      {"max_wheel_drop_m", s.max_wheel_drop_m},
      {"max_rocker_deg", s.max_rocker_deg},
      {"max_bogie_deg", s.max_bogie_deg},
      {"violations", s.violations.size()},
      {"violation_list", list},
      {"slip",
       {{"uphill_per_deg", c.slip.uphill_per_deg},
        {"downhill_per_deg", c.slip.downhill_per_deg},
        {"turn_per_deg", c.slip.turn_per_deg},
        {"sigma", c.slip.sigma},
        {"sigma_per_deg", c.slip.sigma_per_deg},
        {"correlation_m", c.slip.correlation_m}}},
      {"limits",
       {{"min_clearance_m", c.limits.min_clearance_m},
        {"max_tilt_deg", c.limits.max_tilt_deg},
        {"max_wheel_drop_m", c.limits.max_wheel_drop_m},
        {"max_rocker_deg", c.limits.max_rocker_deg},
        {"max_bogie_deg", c.limits.max_bogie_deg}}},
  };
}

// The driven path on the shaded terrain around it (map orientation: +x right, +y up).

}  // namespace

// The overlay's cells blended at 40 % over the shading, then the zone outlines (keep-out magenta,
// keep-in cyan) and the waypoints' tolerance circles (white). `px` maps a world point to an image
// pixel.
template <class ToPixel>
void draw_overlay(cv::Mat& img, const PathOverlay& o, const ToPixel& px) {
  cv::Mat layer = img.clone();
  for (const auto& c : o.cells) {
    const cv::Point a = px(c.x0_m, c.y0_m + c.size_m), b = px(c.x0_m + c.size_m, c.y0_m);
    cv::rectangle(layer, a, b, c.bgr, cv::FILLED);
  }
  cv::addWeighted(layer, 0.4, img, 0.6, 0.0, img);
  auto outline = [&](const std::vector<std::pair<double, double>>& zone, const cv::Scalar& bgr) {
    std::vector<cv::Point> pts;
    for (const auto& [x, y] : zone) pts.push_back(px(x, y));
    cv::polylines(img, pts, true, bgr, 2, cv::LINE_AA);
  };
  for (const auto& z : o.keep_out) outline(z, cv::Scalar(255, 0, 255));
  for (const auto& z : o.keep_in) outline(z, cv::Scalar(255, 255, 0));
  for (const auto& w : o.waypoints) {
    const cv::Point c = px(w.x_m, w.y_m);
    const int radius = std::max(2, px(w.x_m + w.tolerance_m, w.y_m).x - c.x);
    cv::circle(img, c, radius, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    cv::drawMarker(img, c, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 10, 2);
  }
}

cv::Mat path_image(const HeightGrid& g, const RoverGeometry& geometry, const DriveResult& r,
                   const PathOverlay* overlay, PathFrame* frame) {
  double x0 = r.rows.front().sample.pose.x_m, x1 = x0;
  double y0 = r.rows.front().sample.pose.y_m, y1 = y0;
  for (const DriveRow& row : r.rows) {
    x0 = std::min(x0, row.sample.pose.x_m), x1 = std::max(x1, row.sample.pose.x_m);
    y0 = std::min(y0, row.sample.pose.y_m), y1 = std::max(y1, row.sample.pose.y_m);
  }
  if (overlay)  // the goals belong in the picture even where the rover never got near them
    for (const auto& w : overlay->waypoints) {
      x0 = std::min(x0, w.x_m - w.tolerance_m), x1 = std::max(x1, w.x_m + w.tolerance_m);
      y0 = std::min(y0, w.y_m - w.tolerance_m), y1 = std::max(y1, w.y_m + w.tolerance_m);
    }
  const double margin = 4.0, res = g.res_m();
  auto col = [&](double x) { return static_cast<int>(std::lround((x - g.x0_m()) / res)); };
  auto row = [&](double y) {
    return g.ny() - 1 - static_cast<int>(std::lround((y - g.y0_m()) / res));
  };
  const int c0 = std::clamp(col(x0 - margin), 0, g.nx() - 1),
            c1 = std::clamp(col(x1 + margin), 0, g.nx() - 1);
  const int r0 = std::clamp(row(y1 + margin), 0, g.ny() - 1),
            r1 = std::clamp(row(y0 - margin), 0, g.ny() - 1);
  const cv::Rect crop(c0, r0, c1 - c0 + 1, r1 - r0 + 1);
  if (frame)
    *frame = {g.x0_m() + (c0 - 0.5) * res, g.x0_m() + (c1 + 0.5) * res,
              g.y0_m() + (g.ny() - 1 - r1 - 0.5) * res, g.y0_m() + (g.ny() - 1 - r0 + 0.5) * res};
  cv::Mat shade = hillshade(g)(crop).clone(), img;
  cv::cvtColor(shade, img, cv::COLOR_GRAY2BGR);
  const int scale = std::max(1, 800 / std::max(img.cols, img.rows));
  if (scale > 1) cv::resize(img, img, cv::Size(), scale, scale, cv::INTER_NEAREST);
  auto px = [&](double x, double y) {
    return cv::Point(static_cast<int>((col(x) - c0 + 0.5) * scale),
                     static_cast<int>((row(y) - r0 + 0.5) * scale));
  };
  if (overlay) draw_overlay(img, *overlay, px);
  std::vector<cv::Point> line;
  for (const DriveRow& d : r.rows) line.push_back(px(d.sample.pose.x_m, d.sample.pose.y_m));
  cv::polylines(img, line, false, cv::Scalar(255, 160, 0), 2, cv::LINE_AA);
  cv::circle(img, line.front(), 6, cv::Scalar(0, 200, 0), 2, cv::LINE_AA);
  cv::circle(img, line.back(), 6, cv::Scalar(0, 220, 255), 2, cv::LINE_AA);
  for (const Violation& v : r.safety.violations)
    cv::circle(img, px(v.x_m, v.y_m), 9, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  // The rover where it ended: belly pan and wheel footprints, red if it ended on a violation.
  const TrajectorySample& end = r.rows.back().sample;
  const cv::Scalar colour =
      r.safety.violations.empty() ? cv::Scalar(0, 220, 255) : cv::Scalar(0, 0, 255);
  auto box = [&](double cx, double cy, double hx, double hy) {
    const double c = std::cos(end.pose.heading_rad), s = std::sin(end.pose.heading_rad);
    std::vector<cv::Point> corners;
    for (const auto& k : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const double bx = cx + k.first * hx, by = cy + k.second * hy;
      corners.push_back(px(end.pose.x_m + c * bx - s * by, end.pose.y_m + s * bx + c * by));
    }
    cv::polylines(img, corners, true, colour, 1, cv::LINE_AA);
  };
  box(geometry.belly_center_x_m, 0, 0.5 * geometry.belly_length_m, 0.5 * geometry.belly_width_m);
  for (int w = 0; w < kWheels; ++w) {
    const Vec3 a = geometry.axle_nominal_m(w);
    box(a.x, a.y, geometry.wheel_radius_m, 0.5 * geometry.wheel_width_m);
  }
  // 1 m scale bar, bottom left.
  const int bar = static_cast<int>(std::lround(scale / res));
  const cv::Point a(10, img.rows - 16), b(10 + bar, img.rows - 16);
  cv::line(img, a, b, cv::Scalar(255, 255, 255), 3);
  cv::putText(img, "1 m", cv::Point(16 + bar, img.rows - 11), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return img;
}

const char* trajectory_csv_header() {
  return "t_s,maneuver,x_m,y_m,z_m,heading_deg,roll_deg,pitch_deg,tilt_deg,clearance_m,"
         "rocker_deg,bogie_left_deg,bogie_right_deg,wheel_drop_m,speed_mps,yaw_rate_dps,slip,"
         "distance_m,settled\n";
}

std::vector<Pose2> nominal_waypoints(const Pose2& start,
                                     const std::vector<SequenceCommand>& steps) {
  std::vector<Pose2> out{start};
  Pose2 p = start;
  for (const SequenceCommand& s : steps) {
    const Maneuver& m = s.maneuver;
    if (m.kind == Maneuver::Kind::kTurn) {
      p.heading_rad += m.turn_rad;
      continue;
    }
    // Points every 0.5 m: an arc bulges beyond the box of its end points.
    const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(m.length_m) / 0.5)));
    const Pose2 from = p;
    for (int i = 1; i <= n; ++i) {
      p = along_arc(from, m.curvature_1pm, m.length_m * i / n);
      out.push_back(p);
    }
  }
  return out;
}

DriveResult run_drive(const HeightGrid& terrain, const std::vector<SequenceCommand>& steps,
                      const DriveConfig& config) {
  RoverSettler settler(config.motion.geometry, config.settle);
  SafetyReferee referee(terrain, config.motion.geometry, config.limits);
  RoverMotion motion(settle_on(settler, terrain), config.motion, config.slip, config.seed);
  DriveResult r;
  r.commands = static_cast<int>(steps.size());
  bool violated = false;
  auto observe = [&](const TrajectorySample& s) {
    violated = !referee.check(s).empty() || violated;
    r.rows.push_back({s, referee.last_measure()});
    return !(violated && config.stop_at_violation);
  };
  bool going = motion.reset(config.start, 0.0, observe);
  for (std::size_t i = 0; going && i < steps.size(); ++i) {
    going = motion.execute(steps[i].maneuver, observe);
    if (going) r.commands_executed = static_cast<int>(i + 1);
  }
  motion.stop();
  r.safety = referee.summary();
  r.outcome = violated ? "safety_violation" : "sequence_complete";
  r.cvode_steps = motion.cvode_steps();
  return r;
}

void remove_drive_outputs(const std::string& out_dir) {
  const fs::path dir(out_dir);
  std::error_code ignored;
  for (const char* n : {"trajectory.csv", "path.png", "safety.json"}) {
    fs::remove(dir / n, ignored);
    fs::remove(dir / (std::string(".partial-") + n), ignored);
  }
}

void write_drive_outputs(const std::string& out_dir, const HeightGrid& terrain,
                         const std::vector<SequenceCommand>& steps, const DriveConfig& config,
                         const DriveResult& result, const DriveProvenance& provenance) {
  if (result.rows.empty()) throw std::runtime_error("drive produced no trajectory");
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  auto tmp = [&](const char* n) { return dir / (std::string(".partial-") + n); };
  std::string csv = trajectory_csv_header();
  for (const DriveRow& r : result.rows) csv += csv_row(r);
  write_text(tmp("trajectory.csv"), csv);
  save_png(path_image(terrain, config.motion.geometry, result), tmp("path.png").string());
  write_text(tmp("safety.json"), safety_json(steps, config, result, provenance).dump(2) + "\n");
  for (const char* n : {"trajectory.csv", "path.png", "safety.json"}) fs::rename(tmp(n), dir / n);
}

}  // namespace rp::ground
