// The terrain SPEC language and the deterministic generators behind it (docs/terrain.md).
#include "ground/terrain/terrain.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "ground/terrain/cfa.hpp"
#include "ground/terrain/terrain_io.hpp"

namespace rp::ground {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxSlopeDeg = 60.0;
constexpr double kMaxCells = 200e6;  // 800 MB of floats: beyond that an extent is surely a typo
constexpr double kMaxRocks = 50e6;   // ~2 GB of Rock records

// Formats numbers in messages without trailing noise ("60", "0.5").
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Reports errors against one SPEC so that every message names it.
class SpecParser {
 public:
  explicit SpecParser(std::string_view spec) : spec_(spec) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TerrainSpecError("terrain spec '" + std::string(spec_) + "': " + what);
  }

  double number(std::string_view tok, const char* what) const {
    double v = 0;
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (!tok.empty() && *b == '+') ++b;  // from_chars rejects a leading '+'
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (tok.empty() || ec != std::errc() || ptr != e || !std::isfinite(v)) {
      fail(std::string(what) + " '" + std::string(tok) + "' is not a number");
    }
    return v;
  }

  std::uint64_t unsigned_integer(std::string_view tok, const char* what) const {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (tok.empty() || ec != std::errc() || ptr != tok.data() + tok.size()) {
      fail(std::string(what) + " '" + std::string(tok) + "' is not a non-negative integer");
    }
    return v;
  }

  // lo <= v < hi (hi_open) or lo <= v <= hi; lo_open excludes lo.
  void range(double v, const char* what, double lo, double hi, bool lo_open, bool hi_open) const {
    const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (!ok) {
      fail(std::string(what) + " " + num(v) + " is out of range " + (lo_open ? "(" : "[") +
           num(lo) + ", " + num(hi) + (hi_open ? ")" : "]"));
    }
  }

  // Splits "a=1,b=2" into key/value pairs, rejecting empty items and duplicates.
  std::vector<std::pair<std::string_view, std::string_view>> key_values(std::string_view s) const {
    std::vector<std::pair<std::string_view, std::string_view>> out;
    std::set<std::string_view> seen;
    for (std::string_view item : split(s, ',')) {
      const auto eq = item.find('=');
      if (eq == std::string_view::npos) fail("'" + std::string(item) + "' is not KEY=VALUE");
      const std::string_view key = item.substr(0, eq);
      if (!seen.insert(key).second) fail("key '" + std::string(key) + "' given twice");
      out.emplace_back(key, item.substr(eq + 1));
    }
    return out;
  }

  std::vector<std::string_view> split(std::string_view s, char sep) const {
    std::vector<std::string_view> out;
    for (;;) {
      const auto p = s.find(sep);
      std::string_view item = s.substr(0, p);
      if (item.empty()) fail("empty item in '" + std::string(s) + "'");
      out.push_back(item);
      if (p == std::string_view::npos) return out;
      s.remove_prefix(p + 1);
    }
  }

 private:
  std::string_view spec_;
};

void check_slope(const SpecParser& ps, double slope_deg, const char* what) {
  ps.range(slope_deg, what, 0.0, kMaxSlopeDeg, false, true);
}

PlaneParams parse_plane(const SpecParser& ps, std::string_view args) {
  PlaneParams p;
  const auto items = ps.split(args, ',');
  p.slope_deg = ps.number(items[0], "SLOPE_DEG");
  check_slope(ps, p.slope_deg, "SLOPE_DEG");
  for (std::size_t i = 1; i < items.size(); ++i) {
    const auto kv = ps.key_values(items[i]);
    if (kv[0].first != "aspect")
      ps.fail("unknown key '" + std::string(kv[0].first) + "' (expected aspect)");
    p.aspect_deg = ps.number(kv[0].second, "aspect");
  }
  if (items.size() > 2) ps.fail("too many parameters (expected SLOPE_DEG[,aspect=DEG])");
  return p;
}

// "A@B" with A and B present.
std::pair<std::string_view, std::string_view> split_at(const SpecParser& ps, std::string_view args,
                                                       const char* form) {
  const auto at = args.find('@');
  if (at == std::string_view::npos || at == 0 || at + 1 == args.size()) {
    ps.fail(std::string("expected ") + form);
  }
  return {args.substr(0, at), args.substr(at + 1)};
}

StepParams parse_step(const SpecParser& ps, std::string_view args) {
  const auto [h, x] = split_at(ps, args, "step:HEIGHT_M@X_M");
  StepParams p;
  p.height_m = ps.number(h, "HEIGHT_M");
  p.x_m = ps.number(x, "X_M");
  ps.range(std::fabs(p.height_m), "|HEIGHT_M|", 0.0, 100.0, false, false);
  return p;
}

Rock parse_rock(const SpecParser& ps, std::string_view args) {
  const auto [d, where] = split_at(ps, args, "rock:DIAMETER_M@X,Y[,height=H]");
  Rock r;
  r.diameter_m = ps.number(d, "DIAMETER_M");
  ps.range(r.diameter_m, "DIAMETER_M", 0.0, 20.0, true, false);
  const auto items = ps.split(where, ',');
  if (items.size() < 2 || items.size() > 3) ps.fail("expected rock:DIAMETER_M@X,Y[,height=H]");
  r.x_m = ps.number(items[0], "X");
  r.y_m = ps.number(items[1], "Y");
  r.height_m = 0.5 * r.diameter_m;  // FACTS §5: height ~ 0.5 D
  if (items.size() == 3) {
    const auto kv = ps.key_values(items[2]);
    if (kv[0].first != "height")
      ps.fail("unknown key '" + std::string(kv[0].first) + "' (expected height)");
    r.height_m = ps.number(kv[0].second, "height");
    ps.range(r.height_m, "height", 0.0, 20.0, true, false);
  }
  return r;
}

// VALUE or LOW-HIGH (both in [lo, hi], LOW <= HIGH): a per-rock range.
void value_range(const SpecParser& ps, std::string_view val, const char* what, double lo, double hi,
                 bool lo_open, double* out_min, double* out_max) {
  const std::size_t dash = val.find('-', 1);
  *out_min = ps.number(val.substr(0, dash), what);
  *out_max = dash == std::string_view::npos ? *out_min : ps.number(val.substr(dash + 1), what);
  ps.range(*out_min, what, lo, hi, lo_open, false);
  ps.range(*out_max, what, lo, hi, lo_open, false);
  if (*out_min > *out_max)
    ps.fail(std::string(what) + " range " + std::string(val) + " runs backwards");
}

void set_random_key(const SpecParser& ps, RandomTerrainParams& p, std::string_view key,
                    std::string_view val) {
  if (key == "cfa") {
    p.cfa = ps.number(val, "cfa");
    ps.range(p.cfa, "cfa", 0.0, 0.5, true, false);
  } else if (key == "slope") {
    p.slope_deg = ps.number(val, "slope");
    check_slope(ps, p.slope_deg, "slope");
  } else if (key == "seed") {
    p.seed = ps.unsigned_integer(val, "seed");
  } else if (key == "aspect") {
    p.aspect_deg = ps.number(val, "aspect");
  } else if (key == "rough") {
    p.rough_rms_m = ps.number(val, "rough");
    ps.range(p.rough_rms_m, "rough", 0.0, 1.0, false, false);
  } else if (key == "dmin") {
    p.d_min_m = ps.number(val, "dmin");
    // Below 1 cm the count explodes as 1/dmin and such rocks are far below any grid's cell.
    ps.range(p.d_min_m, "dmin", 0.01, 10.0, false, false);
  } else if (key == "dmax") {
    p.d_max_m = ps.number(val, "dmax");
    ps.range(p.d_max_m, "dmax", 0.0, 10.0, true, false);
  } else if (key == "bury") {
    value_range(ps, val, "bury", 0.0, 0.95, false, &p.bury_min, &p.bury_max);
  } else if (key == "hratio") {
    value_range(ps, val, "hratio", 0.0, 2.0, true, &p.height_ratio_min, &p.height_ratio_max);
  } else if (key == "clear") {
    p.clear_radius_m = ps.number(val, "clear");
    ps.range(p.clear_radius_m, "clear", 0.0, 1000.0, false, false);
  } else {
    ps.fail("unknown key '" + std::string(key) +
            "' (expected cfa, slope, seed, aspect, rough, dmin, dmax, bury, hratio, clear)");
  }
}

RandomTerrainParams parse_random(const SpecParser& ps, std::string_view args) {
  RandomTerrainParams p;
  std::set<std::string_view> given;
  for (const auto& [key, val] : ps.key_values(args)) {
    set_random_key(ps, p, key, val);
    given.insert(key);
  }
  for (const char* req : {"cfa", "slope", "seed"}) {
    if (!given.count(req))
      ps.fail(std::string("missing ") + req + "= (expected random:cfa=K,slope=DEG,seed=N[,...])");
  }
  if (p.d_max_m <= p.d_min_m)
    ps.fail("dmax " + num(p.d_max_m) + " must exceed dmin " + num(p.d_min_m));
  return p;
}

void fill_plane(HeightGrid& g, double slope_deg, double aspect_deg) {
  const double t = std::tan(slope_deg * kPi / 180.0);
  const double cx = t * std::cos(aspect_deg * kPi / 180.0);
  const double cy = t * std::sin(aspect_deg * kPi / 180.0);
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      g.at(ix, iy) = static_cast<float>(cx * g.cell_x_m(ix) + cy * g.cell_y_m(iy));
    }
  }
}

void fill_step(HeightGrid& g, const StepParams& s) {
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) {
      if (g.cell_x_m(ix) >= s.x_m) g.at(ix, iy) = static_cast<float>(s.height_m);
    }
  }
}

}  // namespace

const char* to_string(TerrainClass c) {
  return c == TerrainClass::kBenign ? "benign" : "complex";
}

TerrainClass classify_terrain(double cfa, double slope_deg) {
  // FACTS §1: benign = CFA <= 7% and slope <= 15 deg.
  return (cfa <= 0.07 && slope_deg <= 15.0) ? TerrainClass::kBenign : TerrainClass::kComplex;
}

double TerrainSpec::slope_deg() const {
  if (kind == Kind::kPlane) return plane.slope_deg;
  if (kind == Kind::kRandom) return random.slope_deg;
  return 0.0;
}

double TerrainSpec::cfa() const {
  return kind == Kind::kRandom ? random.cfa : 0.0;
}

TerrainSpec parse_terrain_spec(std::string_view text) {
  SpecParser ps(text);
  TerrainSpec s;
  s.text = std::string(text);
  if (text.empty()) ps.fail("empty (expected flat, plane:, step:, rock:, random: or dem:)");
  const auto colon = text.find(':');
  const std::string_view kind = text.substr(0, colon);
  const std::string_view args =
      colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  if (kind == "flat") {
    if (colon != std::string_view::npos) ps.fail("flat takes no parameters");
    s.kind = TerrainSpec::Kind::kFlat;
    return s;
  }
  if (kind != "plane" && kind != "step" && kind != "rock" && kind != "random" && kind != "dem") {
    ps.fail("unknown kind '" + std::string(kind) +
            "' (expected flat, plane, step, rock, random, dem)");
  }
  if (args.empty())
    ps.fail(std::string(kind) + " needs parameters after ':' (see docs/terrain.md)");
  if (kind == "plane") {
    s.kind = TerrainSpec::Kind::kPlane;
    s.plane = parse_plane(ps, args);
  } else if (kind == "step") {
    s.kind = TerrainSpec::Kind::kStep;
    s.step = parse_step(ps, args);
  } else if (kind == "rock") {
    s.kind = TerrainSpec::Kind::kRock;
    s.rock = parse_rock(ps, args);
  } else if (kind == "random") {
    s.kind = TerrainSpec::Kind::kRandom;
    s.random = parse_random(ps, args);
  } else {
    s.kind = TerrainSpec::Kind::kDem;
    s.dem_path = std::string(args);
  }
  return s;
}

HeightGrid make_grid(const TerrainExtent& e) {
  auto fail = [](const std::string& what) { throw TerrainSpecError("terrain extent: " + what); };
  if (!(e.res_m > 0) || !std::isfinite(e.res_m)) fail("res_m " + num(e.res_m) + " must be > 0");
  for (double v : {e.x_min_m, e.x_max_m, e.y_min_m, e.y_max_m}) {
    if (!std::isfinite(v)) fail("bounds must be finite");
  }
  if (!(e.x_max_m > e.x_min_m) || !(e.y_max_m > e.y_min_m)) {
    fail("x [" + num(e.x_min_m) + ", " + num(e.x_max_m) + "] or y [" + num(e.y_min_m) + ", " +
         num(e.y_max_m) + "] is empty");
  }
  const double nx = std::round((e.x_max_m - e.x_min_m) / e.res_m) + 1;
  const double ny = std::round((e.y_max_m - e.y_min_m) / e.res_m) + 1;
  if (nx * ny > kMaxCells)
    fail(num(nx) + " x " + num(ny) + " cells is more than " + num(kMaxCells));
  return HeightGrid(e.x_min_m, e.y_min_m, e.res_m, static_cast<int>(nx), static_cast<int>(ny));
}

RandomTerrain make_random_terrain(const RandomTerrainParams& p, const TerrainExtent& extent) {
  RandomTerrain t{make_grid(extent), {}};
  HeightGrid& g = t.grid;
  // Rocks centred up to dmax/2 outside the grid still reach into it.
  const double half = 0.5 * g.res_m(), margin = 0.5 * p.d_max_m;
  const double x0 = g.x0_m() - half, x1 = g.x_max_m() + half;
  const double y0 = g.y0_m() - half, y1 = g.y_max_m() + half;
  const double expected = CfaModel{p.cfa}.rocks_per_m2(p.d_min_m, p.d_max_m) *
                          (x1 - x0 + 2 * margin) * (y1 - y0 + 2 * margin);
  if (expected > kMaxRocks) {
    throw TerrainSpecError("terrain extent: cfa " + num(p.cfa) + " with dmin " + num(p.d_min_m) +
                           " m would draw about " + num(expected) + " rocks here, more than " +
                           num(kMaxRocks) + " (raise dmin or shrink the extent)");
  }
  fill_plane(g, p.slope_deg, p.aspect_deg);
  add_roughness(p, g);
  const HeightGrid base = g;
  for (const Rock& r : place_rocks(p, x0 - margin, x1 + margin, y0 - margin, y1 + margin)) {
    stamp_rock(r, base, g);
    if (r.x_m >= x0 && r.x_m < x1 && r.y_m >= y0 && r.y_m < y1) t.rocks.push_back(r);
  }
  return t;
}

HeightGrid make_terrain(const TerrainSpec& s, const TerrainExtent& extent) {
  using K = TerrainSpec::Kind;
  if (s.kind == K::kDem) return load_dem(s.dem_path);
  if (s.kind == K::kRandom) return make_random_terrain(s.random, extent).grid;
  HeightGrid g = make_grid(extent);
  if (s.kind == K::kPlane) fill_plane(g, s.plane.slope_deg, s.plane.aspect_deg);
  if (s.kind == K::kStep) fill_step(g, s.step);
  if (s.kind == K::kRock) stamp_rock(s.rock, HeightGrid(g), g);
  return g;
}

HeightGrid make_terrain(std::string_view spec, const TerrainExtent& extent) {
  return make_terrain(parse_terrain_spec(spec), extent);
}

}  // namespace rp::ground
