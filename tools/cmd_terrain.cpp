// `roverpil terrain`: generate (or load) a terrain and write heights, hillshade and statistics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ground/terrain/cfa.hpp"
#include "ground/terrain/terrain.hpp"
#include "ground/terrain/terrain_io.hpp"
#include "tools/cli.hpp"
#include "tools/command.hpp"

namespace {

namespace fs = std::filesystem;
namespace rg = rp::ground;
using nlohmann::json;
using rp::tools::UsageError;

// Diameters at which stats.json compares the measured CFA with F_k(D) [m].
const double kStatDiameters[] = {0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0};

struct Options {
  std::string spec;  // built from --cfa/--slope/--seed when --spec is absent
  std::string cfa, slope, seed, aspect, rough;
  std::string out;
  rg::TerrainExtent extent;
};

// The random-terrain flags are passed through as text into the SPEC, whose parser owns their
// ranges (docs/terrain.md), so that `--cfa K` and `random:cfa=K` accept exactly the same values.
std::string spec_from_flags(const Options& o) {
  if (o.cfa.empty() || o.slope.empty() || o.seed.empty())
    throw UsageError{"need --cfa, --slope and --seed (or --spec SPEC)"};
  std::string spec = "random:cfa=" + o.cfa + ",slope=" + o.slope + ",seed=" + o.seed;
  if (!o.aspect.empty()) spec += ",aspect=" + o.aspect;
  if (!o.rough.empty()) spec += ",rough=" + o.rough;
  return spec;
}

// --size centres the extent on the origin; --origin then moves its lower-left corner, whatever
// order the two were given in.
void place_extent(rg::TerrainExtent& e, const double size[2], const double origin[2], bool sized,
                  bool placed) {
  if (sized) {
    e.x_min_m = -0.5 * size[0], e.x_max_m = 0.5 * size[0];
    e.y_min_m = -0.5 * size[1], e.y_max_m = 0.5 * size[1];
  }
  if (placed) {
    e.x_max_m += origin[0] - e.x_min_m, e.x_min_m = origin[0];
    e.y_max_m += origin[1] - e.y_min_m, e.y_min_m = origin[1];
  }
}

// Returns -1 and fills `o` to go on, else the exit code (0 after --help, 2 on a mistake).
int parse_args(int argc, char** argv, Options& o) {
  rp::tools::Cli cli("terrain",
                     "Generate a terrain (or load a DEM) and write OUT/heights.tif (float32 "
                     "metres), OUT/terrain.json (axes, origin, resolution), OUT/hillshade.png and "
                     "OUT/stats.json (measured CFA against the model, slope, heights). Either "
                     "--spec SPEC, or --cfa/--slope/--seed for random:cfa=K,slope=DEG,seed=N "
                     "(docs/terrain.md).");
  auto& app = cli.app();
  auto* spec = app.add_option("--spec", o.spec, "terrain SPEC")->type_name("SPEC");
  auto* cfa = app.add_option("--cfa", o.cfa, "cumulative fractional area k")->type_name("K");
  auto* slope = app.add_option("--slope", o.slope, "mean slope [deg]")->type_name("DEG");
  auto* seed = app.add_option("--seed", o.seed, "terrain seed")->type_name("N");
  auto* aspect = app.add_option("--aspect", o.aspect, "downhill direction [deg]")->type_name("DEG");
  auto* rough = app.add_option("--rough", o.rough, "roughness amplitude [m]")->type_name("M");
  for (auto* f : {cfa, slope, seed, aspect, rough}) f->excludes(spec);
  double size[2] = {0, 0}, origin[2] = {0, 0};
  auto* sized =
      cli.pair("--size", size[0], size[1], 0.1, 1e4, "extent W x H [m]", 'x')->type_name("WxH");
  auto* placed = cli.pair("--origin", origin[0], origin[1], -1e5, 1e5, "lower-left corner [m]");
  cli.number("--res", o.extent.res_m, 0.005, 1.0, "truth resolution [m]");
  app.add_option("--out", o.out, "output folder")->type_name("DIR")->required();
  if (const int rc = cli.parse(argc, argv); rc >= 0) return rc;
  place_extent(o.extent, size, origin, sized->count() > 0, placed->count() > 0);
  if (o.spec.empty()) o.spec = spec_from_flags(o);
  return -1;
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
  Options o;
  try {
    if (const int rc = parse_args(argc, argv, o); rc >= 0) return rc;
    return run(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "roverpil terrain: %s\n(roverpil terrain --help lists the options)\n",
                 e.what.c_str());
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
