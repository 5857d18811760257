#include "flight/terrain/costmap.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "flight/math/fmath.hpp"

namespace rp::flight {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

CostCell unknown_cell(const TerrainParams& p) {
  CostCell c;
  c.cost = static_cast<float>(p.unknown_cost);
  c.state = CellState::kUnknown;
  return c;
}
}  // namespace

Costmap::Costmap(const TerrainParams& params)
    : RollingGrid(params.cell_m, params.size_cells, unknown_cell(params)),
      params_(params),
      unknown_cell_(unknown_cell(params)),
      cost_plane_(static_cast<std::size_t>(size()) * size()) {}

CostCell Costmap::analyse(const Heightmap& map, double cx, double cy) const {
  const double r = params_.fit_radius_m, r2 = r * r, hc = map.cell_m();
  const int x0 = map.index_x(cx - r), x1 = map.index_x(cx + r);
  const int y0 = map.index_y(cy - r), y1 = map.index_y(cy + r);
  // Normal equations of z = a + b·dx + c·dy, in coordinates local to the cell centre.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  int in_disc = 0, known = 0;
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = map.cell_y(iy) - cy;
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = map.cell_x(ix) - cx;
      if (dx * dx + dy * dy > r2) continue;
      ++in_disc;
      const float z = map.height(ix, iy);
      if (std::isnan(z)) continue;
      ++known;
      const Eigen::Vector3d row(1.0, dx, dy);
      ata += row * row.transpose();
      atz += row * double(z);
    }
  }
  CostCell cell = unknown_cell_;
  if (known == 0 || known < params_.min_known_fraction * in_disc) return cell;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  const double min_pivot = ldlt.vectorD().cwiseAbs().minCoeff();
  if (ldlt.info() != Eigen::Success || !(min_pivot > 1e-9 * known * hc * hc)) {
    cell.cost = kInf;
    cell.state = CellState::kLethalFit;
    return cell;
  }
  const Eigen::Vector3d abc = ldlt.solve(atz);
  double sq = 0.0;
  for (int iy = y0; iy <= y1; ++iy) {
    const double dy = map.cell_y(iy) - cy;
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = map.cell_x(ix) - cx;
      const float z = map.height(ix, iy);
      if (dx * dx + dy * dy > r2 || std::isnan(z)) continue;
      const double e = double(z) - (abc[0] + abc[1] * dx + abc[2] * dy);
      sq += e * e;
    }
  }
  cell.state = CellState::kKnown;
  cell.plane_z_m = static_cast<float>(abc[0]);
  cell.slope_x = static_cast<float>(abc[1]);
  cell.slope_y = static_cast<float>(abc[2]);
  cell.tilt_deg =
      static_cast<float>(fm::rad2deg(fm::atan(std::sqrt(abc[1] * abc[1] + abc[2] * abc[2]))));
  cell.roughness_m2 = static_cast<float>(sq / known);
  cell.cost = static_cast<float>(params_.tilt_cost * cell.tilt_deg +
                                 params_.roughness_cost * cell.roughness_m2);
  if (cell.tilt_deg > params_.max_tilt_deg) {
    cell.cost = kInf;
    cell.state = CellState::kLethalTilt;
  }
  return cell;
}

namespace {

bool vertex_in_cell(const Polygon& p, double cx, double cy, double half) {
  for (int i = 0; i < p.n; ++i)
    if (std::fabs(p.x[i] - cx) <= half && std::fabs(p.y[i] - cy) <= half) return true;
  return false;
}

// A cell is kept out when its centre, a corner, or a zone vertex inside it is: a zone covering
// part of a cell keeps the whole cell out, so paths sampled anywhere in the cell stay clear of it
// (only a sliver of zone narrower than a cell can cross a cell unseen).
bool cell_kept_out(const KeepOutZones& z, double cx, double cy, double half) {
  if (z.excludes(cx, cy)) return true;
  for (double sx : {-half, half})
    for (double sy : {-half, half})
      if (z.excludes(cx + sx, cy + sy)) return true;
  for (int i = 0; i < z.n; ++i)
    if (vertex_in_cell(z.zone[i], cx, cy, half)) return true;
  return false;
}

}  // namespace

CostmapStats Costmap::update(const Heightmap& map, const GradientLayer* gradient,
                             const LearnedLayer* learned, const KeepOutZones& keep_out) {
  CostmapStats stats;
  const double lo_x = map.min_x(), lo_y = map.min_y();
  const double hi_x = lo_x + map.size() * map.cell_m(), hi_y = lo_y + map.size() * map.cell_m();
  const bool zones = keep_out.n > 0 || keep_out.keep_in.n >= 3;  // most cycles have none
  for (int iy = 0; iy < size(); ++iy) {
    const double cy = cell_y(iy);
    for (int ix = 0; ix < size(); ++ix) {
      const double cx = cell_x(ix);
      CostCell& out = at(ix, iy);
      if (zones && cell_kept_out(keep_out, cx, cy, 0.5 * params_.cell_m)) {
        out = unknown_cell_;
        out.cost = kInf;
        out.state = CellState::kKeepOut;
        ++stats.cells_lethal;
        continue;
      }
      if (cx < lo_x || cy < lo_y || cx >= hi_x || cy >= hi_y) continue;
      ++stats.cells_analysed;
      out = analyse(map, cx, cy);
      if (out.state == CellState::kKnown && gradient) {
        const double g = gradient->cost_at_cell(map.index_x(cx), map.index_y(cy));
        if (!std::isnan(g)) {
          out.gradient = static_cast<float>(g);
          out.cost += out.gradient;
        }
      }
      if (out.state == CellState::kKnown && learned) {
        // Paper, "Integration": the map's mean value enters the costmap, and so Dijkstra.
        const double h = 0.5 * params_.cell_m;
        const double m = learned->mean_probability(cx - h, cy - h, cx + h, cy + h);
        if (!std::isnan(m)) {
          out.learned = static_cast<float>(learned->params().costmap_cost_s_per_m * m);
          out.cost += out.learned;
        }
      }
      if (out.state == CellState::kKnown) ++stats.cells_known;
      if (std::isinf(out.cost)) ++stats.cells_lethal;
    }
  }
  for (std::size_t k = 0; k < cost_plane_.size(); ++k) cost_plane_[k] = data()[k].cost;
  return stats;
}

float Costmap::cost_at(double x_m, double y_m) const {
  const int ix = index_x(x_m), iy = index_y(y_m);
  return inside(ix, iy) ? at(ix, iy).cost : unknown_cell_.cost;
}

TerrainPlane Costmap::plane_at(double x_m, double y_m) const {
  const int ix = index_x(x_m), iy = index_y(y_m);
  if (!inside(ix, iy)) return {};
  const CostCell& c = at(ix, iy);
  return {c.plane_z_m + c.slope_x * (x_m - cell_x(ix)) + c.slope_y * (y_m - cell_y(iy)), c.slope_x,
          c.slope_y};
}

bool point_in_polygon(const Polygon& p, double x, double y) {
  bool in = false;
  for (int i = 0, j = p.n - 1; i < p.n; j = i++) {
    if ((p.y[i] > y) != (p.y[j] > y) &&
        x < (p.x[j] - p.x[i]) * (y - p.y[i]) / (p.y[j] - p.y[i]) + p.x[i])
      in = !in;
  }
  return in;
}

bool KeepOutZones::excludes(double x, double y) const {
  for (int z = 0; z < n; ++z)
    if (point_in_polygon(zone[z], x, y)) return true;
  return keep_in.n >= 3 && !point_in_polygon(keep_in, x, y);
}

}  // namespace rp::flight
