// `roverpil terrain`: generate (or load) a terrain and write heights, hillshade and statistics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/terrain/cfa.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "tools/command.hpp"

namespace {

namespace fs = std::filesystem;
namespace rg = rp::ground;
using nlohmann::json;
using rp::tools::UsageError;

constexpr const char* kUsage =
    "usage: roverpil terrain (--cfa K --slope DEG --seed N [--aspect DEG] [--rough M] | --spec "
    "SPEC)\n"
    "                        [--size WxH] [--origin X,Y] [--res R] --out DIR\n"
    "  writes DIR/heights.tif (float32 metres), DIR/terrain.json (axes, origin, resolution),\n"
    "  DIR/hillshade.png and DIR/stats.json; see docs/terrain.md\n"
    "  -h,--help  print this help and exit\n";

// Diameters at which stats.json compares the measured CFA with F_k(D) [m].
const double kStatDiameters[] = {0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0};

struct Options {
  std::string spec;  // built from --cfa/--slope/--seed when --spec is absent
  std::string cfa, slope, seed, aspect, rough;
  std::string out;
  rg::TerrainExtent extent;
  bool sized = false, placed = false;
};

double parse_double(const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw UsageError{flag + " '" + v + "' is not a number"};
}

// "AxB" (sep 'x') or "A,B" (sep ',') into two numbers.
std::pair<double, double> parse_pair(const std::string& flag, const std::string& v, char sep) {
  const auto p = v.find(sep);
  if (p == std::string::npos) throw UsageError{flag + " '" + v + "' must look like A" + sep + "B"};
  return {parse_double(flag, v.substr(0, p)), parse_double(flag, v.substr(p + 1))};
}

void apply_flag(Options& o, const std::string& flag, const std::string& v) {
  if (flag == "--spec") {
    o.spec = v;
  } else if (flag == "--cfa") {
    o.cfa = v;
  } else if (flag == "--slope") {
    o.slope = v;
  } else if (flag == "--seed") {
    o.seed = v;
  } else if (flag == "--aspect") {
    o.aspect = v;
  } else if (flag == "--rough") {
    o.rough = v;
  } else if (flag == "--out") {
    o.out = v;
  } else if (flag == "--res") {
    o.extent.res_m = parse_double(flag, v);
  } else if (flag == "--size") {
    const auto [w, h] = parse_pair(flag, v, 'x');
    if (!(w > 0) || !(h > 0)) throw UsageError{"--size '" + v + "' must be positive"};
    o.extent.x_min_m = -0.5 * w, o.extent.x_max_m = 0.5 * w;
    o.extent.y_min_m = -0.5 * h, o.extent.y_max_m = 0.5 * h;
    o.sized = true;
  } else if (flag == "--origin") {
    const auto [x, y] = parse_pair(flag, v, ',');
    o.extent.x_max_m += x - o.extent.x_min_m, o.extent.x_min_m = x;
    o.extent.y_max_m += y - o.extent.y_min_m, o.extent.y_min_m = y;
    o.placed = true;
  } else {
    throw UsageError{"unknown option '" + flag + "'"};
  }
}

Options parse_args(int argc, char** argv) {
  Options o;
  std::vector<std::pair<std::string, std::string>> flags;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag.rfind("--", 0) != 0) throw UsageError{"unexpected argument '" + flag + "'"};
    if (i + 1 >= argc) throw UsageError{flag + " needs a value"};
    flags.emplace_back(flag, argv[++i]);
  }
  // --size before --origin, whatever the order given, so that --origin moves the sized extent.
  for (const auto& [f, v] : flags)
    if (f != "--origin") apply_flag(o, f, v);
  for (const auto& [f, v] : flags)
    if (f == "--origin") apply_flag(o, f, v);
  const bool random_flags = !o.cfa.empty() || !o.slope.empty() || !o.seed.empty();
  if (!o.spec.empty() && (random_flags || !o.aspect.empty() || !o.rough.empty())) {
    throw UsageError{"give either --spec or --cfa/--slope/--seed, not both"};
  }
  if (o.spec.empty()) {
    if (o.cfa.empty() || o.slope.empty() || o.seed.empty()) {
      throw UsageError{"need --cfa, --slope and --seed (or --spec SPEC)"};
    }
    o.spec = "random:cfa=" + o.cfa + ",slope=" + o.slope + ",seed=" + o.seed;
    if (!o.aspect.empty()) o.spec += ",aspect=" + o.aspect;
    if (!o.rough.empty()) o.spec += ",rough=" + o.rough;
  }
  if (o.out.empty()) throw UsageError{"need --out DIR"};
  return o;
}

json cfa_table(const rg::RandomTerrainParams& p, const std::vector<rg::Rock>& rocks, double area) {
  const rg::CfaModel m{p.cfa};
  json rows = json::array();
  for (double d : kStatDiameters) {
    rows.push_back(
        {{"d_m", d},
         {"measured", rg::measured_cfa(rocks, d, area)},
         {"model_fk", m.cfa_at(d)},
         {"model_truncated", m.truncated_cfa_at(d, p.d_min_m, p.d_max_m)},
         {"poisson_sigma", std::sqrt(m.measured_cfa_variance(d, p.d_min_m, p.d_max_m, area))}});
  }
  return {{"k", p.cfa},
          {"q", m.q()},
          {"d_min_m", p.d_min_m},
          {"d_max_m", p.d_max_m},
          {"expected_rock_count", m.rocks_per_m2(p.d_min_m, p.d_max_m) * area},
          {"cumulative_fractional_area", rows}};
}

json make_stats(const rg::TerrainSpec& spec, const rg::HeightGrid& g,
                const std::vector<rg::Rock>& rocks) {
  const rg::PlaneFit fit = rg::fit_plane(g);
  const double area = g.nx() * g.res_m() * g.ny() * g.res_m();
  float lo = g.data()[0], hi = lo;
  for (std::size_t i = 0; i < static_cast<std::size_t>(g.nx()) * g.ny(); ++i) {
    lo = std::min(lo, g.data()[i]), hi = std::max(hi, g.data()[i]);
  }
  json s = {{"spec", spec.text},
            {"class", rg::to_string(spec.terrain_class())},
            {"area_m2", area},
            {"rock_count", rocks.size()},
            {"slope",
             {{"nominal_deg", spec.slope_deg()},
              {"measured_deg", fit.slope_deg},
              {"measured_aspect_deg", fit.aspect_deg},
              {"residual_rms_m", fit.residual_rms_m}}},
            {"height_m", {{"min", lo}, {"max", hi}}}};
  if (spec.kind == rg::TerrainSpec::Kind::kRandom) s["cfa"] = cfa_table(spec.random, rocks, area);
  return s;
}

void write_json(const json& j, const fs::path& path) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw rg::TerrainIoError("terrain file '" + path.string() + "': cannot be written");
}

// Everything is written under temporary names and renamed at the end: a failed run leaves no
// output that could pass for a result.
void write_outputs(const Options& o, const rg::TerrainSpec& spec, const rg::HeightGrid& g,
                   const std::vector<rg::Rock>& rocks) {
  const fs::path dir(o.out);
  fs::create_directories(dir);
  const std::vector<std::string> names = {"heights.tif", "terrain.json", "hillshade.png",
                                          "stats.json"};
  auto tmp = [&](const std::string& n) { return dir / (".partial-" + n); };
  rg::save_heights(g, tmp("heights.tif").string(), tmp("terrain.json").string(), spec.text);
  rg::save_png(rg::hillshade(g), tmp("hillshade.png").string());
  write_json(make_stats(spec, g, rocks), tmp("stats.json"));
  // The sidecar names the TIFF by its final name.
  json side;
  std::ifstream(tmp("terrain.json")) >> side;
  side["heights_file"] = "heights.tif";
  side["class"] = rg::to_string(spec.terrain_class());
  write_json(side, tmp("terrain.json"));
  for (const auto& n : names) fs::rename(tmp(n), dir / n);
}

int run(const Options& o) {
  const rg::TerrainSpec spec = rg::parse_terrain_spec(o.spec);
  const auto t0 = std::chrono::steady_clock::now();
  rg::HeightGrid grid;
  std::vector<rg::Rock> rocks;
  if (spec.kind == rg::TerrainSpec::Kind::kRandom) {
    rg::RandomTerrain t = rg::make_random_terrain(spec.random, o.extent);
    grid = std::move(t.grid), rocks = std::move(t.rocks);
  } else {
    grid = rg::make_terrain(spec, o.extent);
    if (spec.kind == rg::TerrainSpec::Kind::kRock) rocks.push_back(spec.rock);
  }
  const double gen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Host time varies run to run: stderr only, so the files stay byte-identical.
  std::fprintf(stderr,
               "roverpil terrain: %s: %d x %d cells at %g m, %zu rocks, generated in %.3f s\n",
               spec.text.c_str(), grid.nx(), grid.ny(), grid.res_m(), rocks.size(), gen_s);
  try {
    write_outputs(o, spec, grid, rocks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "roverpil terrain: writing %s: %s\n", o.out.c_str(), e.what());
    return rp::tools::kInfrastructure;
  }
  std::printf("%s\n", o.out.c_str());
  return rp::tools::kOk;
}

}  // namespace

static int cmd_terrain(int argc, char** argv) {
  if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
    std::fputs(kUsage, stdout);
    return rp::tools::kOk;
  }
  try {
    return run(parse_args(argc, argv));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil terrain: %s\n%s", e.what.c_str(), kUsage);
  } catch (const rg::TerrainSpecError& e) {
    std::fprintf(stderr, "roverpil terrain: %s\n", e.what());
  } catch (const rg::TerrainIoError& e) {  // a DEM that cannot be loaded: the user's input
    std::fprintf(stderr, "roverpil terrain: %s\n", e.what());
  }
  return rp::tools::kBadInput;
}

RP_REGISTER_COMMAND("terrain",
                    "generate a terrain (or load a DEM): heights TIFF, hillshade, CFA stats",
                    cmd_terrain);
