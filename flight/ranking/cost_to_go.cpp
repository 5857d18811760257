#include "flight/ranking/cost_to_go.hpp"

#include <cmath>
#include <limits>

namespace rp::flight {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CostToGo::CostToGo(int size_cells)
    : n_(size_cells),
      value_(static_cast<std::size_t>(n_) * n_, kInf),
      heap_(value_.size()),
      pos_(value_.size(), -1),
      seed_cells_(value_.size()),
      seed_costs_(value_.size()) {}

void CostToGo::sift_up(int i) {
  while (i > 0) {
    const int parent = (i - 1) / 2;
    if (!less(heap_[i], heap_[parent])) break;
    std::swap(heap_[i], heap_[parent]);
    pos_[heap_[i]] = i;
    pos_[heap_[parent]] = parent;
    i = parent;
  }
}

void CostToGo::sift_down(int i) {
  for (;;) {
    const int l = 2 * i + 1, r = l + 1;
    int best = i;
    if (l < heap_size_ && less(heap_[l], heap_[best])) best = l;
    if (r < heap_size_ && less(heap_[r], heap_[best])) best = r;
    if (best == i) return;
    std::swap(heap_[i], heap_[best]);
    pos_[heap_[i]] = i;
    pos_[heap_[best]] = best;
    i = best;
  }
}

void CostToGo::push_or_decrease(std::int32_t cell, double key) {
  value_[cell] = key;
  if (pos_[cell] < 0) {
    heap_[heap_size_] = cell;
    pos_[cell] = heap_size_;
    ++heap_size_;
  }
  sift_up(pos_[cell]);
}

std::int32_t CostToGo::pop() {
  const std::int32_t top = heap_[0];
  --heap_size_;
  heap_[0] = heap_[heap_size_];
  pos_[heap_[0]] = 0;
  pos_[top] = -2;  // settled
  if (heap_size_ > 0) sift_down(0);
  return top;
}

int CostToGo::compute_grid(const float* cost, int n, double cell_m, double base,
                           const std::int32_t* seeds, const double* seed_costs, int seed_count) {
  const int cells = n * n;
  for (int i = 0; i < cells; ++i) {
    value_[i] = kInf;
    pos_[i] = -1;
  }
  heap_size_ = 0;
  for (int i = 0; i < seed_count; ++i) {
    const std::int32_t c = seeds[i];
    if (std::isinf(cost[c]) || !(seed_costs[i] < value_[c])) continue;
    push_or_decrease(c, seed_costs[i]);
  }
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const double diag = std::sqrt(2.0) * cell_m;
  int expanded = 0;
  while (heap_size_ > 0) {
    const std::int32_t c = pop();
    ++expanded;
    const int cx = c % n, cy = c / n;
    for (int k = 0; k < 8; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      if (x < 0 || y < 0 || x >= n || y >= n) continue;
      const std::int32_t nb = x + y * n;
      if (pos_[nb] == -2 || std::isinf(cost[nb])) continue;
      const double len = k < 4 ? cell_m : diag;
      const double key = value_[c] + len * (base + 0.5 * (double(cost[c]) + cost[nb]));
      if (key < value_[nb]) push_or_decrease(nb, key);
    }
  }
  return expanded;
}

int CostToGo::compute(const Costmap& cm, const Goal& goal, double base) {
  const int n = cm.size();
  const int gx = cm.index_x(goal.x), gy = cm.index_y(goal.y);
  int seeds = 0;
  if (cm.inside(gx, gy)) {
    const double dx = cm.cell_x(gx) - goal.x, dy = cm.cell_y(gy) - goal.y;
    seed_cells_[0] = gx + gy * n;
    seed_costs_[0] = std::sqrt(dx * dx + dy * dy) * base;
    seeds = 1;
  } else {
    for (int iy = 0; iy < n; ++iy) {
      for (int ix = 0; ix < n; ++ix) {
        if (ix != 0 && iy != 0 && ix != n - 1 && iy != n - 1) continue;
        const double dx = cm.cell_x(ix) - goal.x, dy = cm.cell_y(iy) - goal.y;
        seed_cells_[seeds] = ix + iy * n;
        seed_costs_[seeds] = std::sqrt(dx * dx + dy * dy) * base;
        ++seeds;
      }
    }
  }
  return compute_grid(cm.cost_plane(), n, cm.cell_m(), base, seed_cells_.data(), seed_costs_.data(),
                      seeds);
}

double CostToGo::estimate(const Costmap& cm, double x, double y, double base) const {
  const double h = cm.cell_m();
  const int ix = cm.index_x(x - 0.5 * h), iy = cm.index_y(y - 0.5 * h);
  double best = kInf;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      const int cx = ix + i, cy = iy + j;
      if (!cm.inside(cx, cy)) continue;
      const double v = at(cx, cy);
      if (std::isinf(v)) continue;
      const double dx = cm.cell_x(cx) - x, dy = cm.cell_y(cy) - y;
      best = std::fmin(best, v + std::sqrt(dx * dx + dy * dy) * base);
    }
  }
  return best;
}

}  // namespace rp::flight
